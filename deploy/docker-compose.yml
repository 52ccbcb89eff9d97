# One learner and N actors (docker-compose up --scale actor=4). Containers do not share
# IPC, so Fast DDS runs over UDP only (transport.kind=UDP_ONLY); on one bridge network
# simple discovery (multicast) finds every peer. For actors on other hosts run the same
# actor service there with `network_mode: host`, or name a discovery server in
# transport.discovery_server where multicast does not pass.
version: "3.8"

x-lsnav: &lsnav
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  image: lsnav:latest
  environment:
    FASTRTPS_DEFAULT_PROFILES_FILE: /lsnav/deploy/fastdds_udp_only.xml
  networks: [lsnav]

services:
  learner:
    <<: *lsnav
    command: >
      lsnav-learner --config configs/paper.textproto --out /runs/latest --minutes 60
      --set transport.kind=UDP_ONLY --set experiment_id=${LSNAV_EXPERIMENT:-compose}
    volumes:
      - runs:/runs
    stop_signal: SIGINT
    stop_grace_period: 2m

  actor:
    <<: *lsnav
    # Every replica takes the same id here; give each its own ladder rung by running
    # `docker-compose run actor ... --actor-id I --num-actors N` for fine control.
    command: >
      lsnav-actor --config configs/paper.textproto --actor-id 0 --num-actors 1
      --set transport.kind=UDP_ONLY --set experiment_id=${LSNAV_EXPERIMENT:-compose}
    depends_on: [learner]
    stop_signal: SIGTERM

networks:
  lsnav: {}

volumes:
  runs: {}
