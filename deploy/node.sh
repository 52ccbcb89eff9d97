#!/usr/bin/env bash
# The command line of every lsnav node, for the compose files and the multi-host test:
#   deploy/node.sh discovery|learner|actor [extra flags for that executable...]
# from the environment: deploy/lsnav.env, plus
#   LSNAV_LEARNER_HOST  the learner's host, where the discovery server runs too (unset:
#                       simple discovery over multicast, one LAN);
#   LSNAV_SECURITY      off (default) or on: DDS Security with the keys in
#                       LSNAV_KEYS_DIR (default deploy/security/keys, made by
#                       deploy/security/make-keys.sh). Fast DDS 2.9 cannot secure a
#                       discovery server, so with security on the nodes announce
#                       themselves to LSNAV_LEARNER_HOST (an IPv4 address) directly and
#                       the discovery role exits at once;
#   LSNAV_INTERFACE     optionally, the one IPv4 address UDP may use.
# Actors take no --actor-id: each derives its own (actors/actor/auto_actor_id.h) and a
# hashed exploration rung.
set -euo pipefail
role=${1:?usage: deploy/node.sh discovery|learner|actor [flags...]}
shift
case $role in
  discovery | learner | actor) ;;
  *) echo "deploy/node.sh: unknown role '$role' (discovery, learner or actor)" >&2; exit 2 ;;
esac
for v in LSNAV_CONFIG LSNAV_EXPERIMENT LSNAV_DOMAIN LSNAV_DISCOVERY_PORT LSNAV_MINUTES LSNAV_RUN_DIR; do
  [ -n "${!v:-}" ] || { echo "deploy/node.sh: $v is not set (see deploy/lsnav.env)" >&2; exit 2; }
done
host=${LSNAV_LEARNER_HOST:-}
common=(--config "$LSNAV_CONFIG" --set transport.kind=UDP_ONLY --set "transport.domain_id=$LSNAV_DOMAIN"
        --set "experiment_id=$LSNAV_EXPERIMENT")
[ -z "${LSNAV_INTERFACE:-}" ] || common+=(--set "transport.udp_interfaces=$LSNAV_INTERFACE")
case ${LSNAV_SECURITY:-off} in
  off) [ -z "$host" ] || common+=(--set "transport.discovery_server=$host:$LSNAV_DISCOVERY_PORT") ;;
  on)
    if [ "$role" = discovery ]; then
      echo "deploy/node.sh: LSNAV_SECURITY=on: no discovery server (actors announce themselves to the learner)" >&2
      exit 0
    fi
    keys=${LSNAV_KEYS_DIR:-deploy/security/keys}
    for f in ca.pem "$role.pem" "$role.key" governance.p7s permissions.p7s; do
      [ -r "$keys/$f" ] || { echo "deploy/node.sh: LSNAV_SECURITY=on but $keys/$f is missing (deploy/security/make-keys.sh)" >&2; exit 2; }
    done
    common+=(--set "transport.security.identity_ca=$keys/ca.pem" --set "transport.security.certificate=$keys/$role.pem"
             --set "transport.security.private_key=$keys/$role.key" --set "transport.security.governance=$keys/governance.p7s"
             --set "transport.security.permissions=$keys/permissions.p7s")
    # The learner lists its own host too: that keeps its participant id among the ports
    # the actors announce themselves to (idl/config.proto, initial_peers).
    [ -z "$host" ] || common+=(--set "transport.initial_peers=$host")
    ;;
  *) echo "deploy/node.sh: LSNAV_SECURITY must be on or off, got '$LSNAV_SECURITY'" >&2; exit 2 ;;
esac
case $role in
  # fastdds-tools' `fastdds discovery -i 0 -l IP -p PORT` runs this binary in a child
  # process that a stop signal to the wrapper would not reach; exec it directly.
  discovery) exec fast-discovery-server -i 0 -l "${LSNAV_DISCOVERY_LISTEN:-0.0.0.0}" -p "$LSNAV_DISCOVERY_PORT" "$@" ;;
  learner) exec lsnav-learner "${common[@]}" --out "$LSNAV_RUN_DIR" --minutes "$LSNAV_MINUTES" "$@" ;;
  actor) exec lsnav-actor "${common[@]}" "$@" ;;
esac
