#!/usr/bin/env bash
# The command line of every lsnav node, for the compose files and the multi-host test:
#   deploy/node.sh discovery|learner|actor [extra flags for that executable...]
# from the environment: deploy/lsnav.env, plus LSNAV_DISCOVERY_HOST (the discovery
# server's address, on LSNAV_DISCOVERY_PORT; unset: simple discovery over multicast) and,
# optionally, LSNAV_INTERFACE (the one IPv4 address UDP may use). Actors take no --actor-id: each
# derives its own (actors/actor/auto_actor_id.h) and a hashed exploration rung.
set -euo pipefail
role=${1:?usage: deploy/node.sh discovery|learner|actor [flags...]}
shift
for v in LSNAV_CONFIG LSNAV_EXPERIMENT LSNAV_DOMAIN LSNAV_DISCOVERY_PORT LSNAV_MINUTES LSNAV_RUN_DIR; do
  [ -n "${!v:-}" ] || { echo "deploy/node.sh: $v is not set (see deploy/lsnav.env)" >&2; exit 2; }
done
common=(--config "$LSNAV_CONFIG" --set transport.kind=UDP_ONLY --set "transport.domain_id=$LSNAV_DOMAIN"
        --set "experiment_id=$LSNAV_EXPERIMENT")
[ -z "${LSNAV_DISCOVERY_HOST:-}" ] ||
  common+=(--set "transport.discovery_server=$LSNAV_DISCOVERY_HOST:$LSNAV_DISCOVERY_PORT")
[ -z "${LSNAV_INTERFACE:-}" ] || common+=(--set "transport.udp_interfaces=$LSNAV_INTERFACE")
case $role in
  # fastdds-tools' `fastdds discovery -i 0 -l IP -p PORT` runs this binary in a child
  # process that a stop signal to the wrapper would not reach; exec it directly.
  discovery) exec fast-discovery-server -i 0 -l "${LSNAV_DISCOVERY_LISTEN:-0.0.0.0}" -p "$LSNAV_DISCOVERY_PORT" "$@" ;;
  learner) exec lsnav-learner "${common[@]}" --out "$LSNAV_RUN_DIR" --minutes "$LSNAV_MINUTES" "$@" ;;
  actor) exec lsnav-actor "${common[@]}" "$@" ;;
  *) echo "deploy/node.sh: unknown role '$role' (discovery, learner or actor)" >&2; exit 2 ;;
esac
