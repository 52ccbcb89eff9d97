# The learner's host: a Fast DDS discovery server, the learner and any number of actors
#   docker-compose -f deploy/docker-compose.yml up --scale actor=4
# Actors on other hosts join with deploy/docker-compose.actors.yml. Every node is
# deploy/node.sh with deploy/lsnav.env (tests/multihost_test.sh runs the same).
# Host networking: peers announce their own addresses through the discovery server, and
# an actor on another host must reach the learner at them, which a compose bridge
# network's addresses are not. Fast DDS runs over UDP only (containers share no IPC).
# LSNAV_SECURITY=on (keys from deploy/security/make-keys.sh, mounted read-only) turns on
# DDS Security; the discovery server then exits, as Fast DDS 2.9 cannot secure it.
version: "3.8"

x-lsnav: &lsnav
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  image: lsnav:latest
  env_file: lsnav.env
  network_mode: host
  volumes:
    - ./security/keys:/lsnav/deploy/security/keys:ro

services:
  discovery:
    <<: *lsnav
    command: ["discovery"]
    environment:
      LSNAV_SECURITY: ${LSNAV_SECURITY:-off}

  learner:
    <<: *lsnav
    command: ["learner"]
    environment:
      LSNAV_LEARNER_HOST: 127.0.0.1
      LSNAV_SECURITY: ${LSNAV_SECURITY:-off}
    volumes:
      - ./security/keys:/lsnav/deploy/security/keys:ro
      - runs:/runs
    depends_on: [discovery]
    stop_signal: SIGINT
    stop_grace_period: 2m

  actor:
    <<: *lsnav
    command: ["actor"]
    environment:
      LSNAV_LEARNER_HOST: 127.0.0.1
      LSNAV_SECURITY: ${LSNAV_SECURITY:-off}
      LSNAV_CACHE_DIR: /cache
    # A map's localisable field, computed by the first actor, read by every later start.
    volumes:
      - ./security/keys:/lsnav/deploy/security/keys:ro
      - cache:/cache
    depends_on: [learner]
    stop_signal: SIGTERM

volumes:
  runs: {}
  cache: {}
