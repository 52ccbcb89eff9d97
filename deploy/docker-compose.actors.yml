# An actors-only host, pointed at the learner's host (deploy/docker-compose.yml) by one
# variable:
#   LSNAV_LEARNER_HOST=10.0.0.5 docker-compose -f deploy/docker-compose.actors.yml up --scale actor=4
# Each actor derives its own id and exploration rung; nothing is numbered by hand.
# LSNAV_SECURITY=on, with this host's copy of the keys (ca.pem, actor.pem, actor.key and
# the two .p7s) in deploy/security/keys, joins a secured learner.
version: "3.8"

services:
  actor:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    image: lsnav:latest
    env_file: lsnav.env
    network_mode: host
    command: ["actor"]
    # A map's localisable field, computed by the first actor, read by every later start.
    volumes:
      - ./security/keys:/lsnav/deploy/security/keys:ro
      - cache:/cache
    environment:
      LSNAV_LEARNER_HOST: ${LSNAV_LEARNER_HOST:?set LSNAV_LEARNER_HOST to the learner host's address}
      LSNAV_SECURITY: ${LSNAV_SECURITY:-off}
      LSNAV_CACHE_DIR: /cache
    stop_signal: SIGTERM

volumes:
  cache: {}
