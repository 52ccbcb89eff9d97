# The learner's host: a Fast DDS discovery server, the learner and any number of actors
#   docker-compose -f deploy/docker-compose.yml up --scale actor=4
# Actors on other hosts join with deploy/docker-compose.actors.yml. Every node is
# deploy/node.sh with deploy/lsnav.env (tests/multihost_test.sh runs the same).
# Host networking: peers announce their own addresses through the discovery server, and
# an actor on another host must reach the learner at them, which a compose bridge
# network's addresses are not. Fast DDS runs over UDP only (containers share no IPC).
version: "3.8"

x-lsnav: &lsnav
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  image: lsnav:latest
  env_file: lsnav.env
  network_mode: host

services:
  discovery:
    <<: *lsnav
    command: ["discovery"]

  learner:
    <<: *lsnav
    command: ["learner"]
    environment:
      LSNAV_DISCOVERY_HOST: 127.0.0.1
    volumes:
      - runs:/runs
    depends_on: [discovery]
    stop_signal: SIGINT
    stop_grace_period: 2m

  actor:
    <<: *lsnav
    command: ["actor"]
    environment:
      LSNAV_DISCOVERY_HOST: 127.0.0.1
    depends_on: [learner]
    stop_signal: SIGTERM

volumes:
  runs: {}
