# An actors-only host, pointed at the learner's host (deploy/docker-compose.yml) by one
# variable:
#   LSNAV_LEARNER_HOST=10.0.0.5 docker-compose -f deploy/docker-compose.actors.yml up --scale actor=4
# Each actor derives its own id and exploration rung; nothing is numbered by hand.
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
    environment:
      LSNAV_DISCOVERY_HOST: ${LSNAV_LEARNER_HOST:?set LSNAV_LEARNER_HOST to the learner host's address}
    stop_signal: SIGTERM
