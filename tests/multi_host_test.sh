#!/usr/bin/env bash
# Two "hosts" as network namespaces joined by a veth pair: a learner in one, an actor in
# the other, over UDP only (as between machines; shared memory cannot cross them). Passes
# when the actor acts with the learner's weights and the learner takes its sequences.
# Usage: multi_host_test.sh BIN_DIR (needs root for ip netns).
set -euo pipefail
bin=$1
id=$$
learner_ns=lsnav_l$id
actor_ns=lsnav_a$id
net=10.$((id % 200 + 20)).$((id / 200 % 250)).
dir=$(mktemp -d)
cleanup() {
  ip netns pids "$learner_ns" 2>/dev/null | xargs -r kill -9 || true
  ip netns pids "$actor_ns" 2>/dev/null | xargs -r kill -9 || true
  ip netns del "$learner_ns" 2>/dev/null || true
  ip netns del "$actor_ns" 2>/dev/null || true
  rm -rf "$dir"
}
trap cleanup EXIT

ip netns add "$learner_ns"
ip netns add "$actor_ns"
ip link add "vl$id" type veth peer name "va$id"
ip link set "vl$id" netns "$learner_ns"
ip link set "va$id" netns "$actor_ns"
ip -n "$learner_ns" addr add "${net}1/24" dev "vl$id"
ip -n "$actor_ns" addr add "${net}2/24" dev "va$id"
for ns in "$learner_ns" "$actor_ns"; do ip -n "$ns" link set lo up; done
ip -n "$learner_ns" link set "vl$id" up
ip -n "$actor_ns" link set "va$id" up

common=(--config configs/paper.textproto --set transport.kind=UDP_ONLY --set transport.domain_id=$((id % 200))
        --set experiment_id=netns$id)
ip netns exec "$learner_ns" "$bin/lsnav-learner" "${common[@]}" --set "transport.udp_interfaces=${net}1" \
  --out "$dir/run" --minutes 2 --drain-timeout 1 2>"$dir/learner.log" &
disown
ip netns exec "$actor_ns" "$bin/lsnav-actor" "${common[@]}" --set "transport.udp_interfaces=${net}2" \
  --status "$dir/actor.json" 2>"$dir/actor.log" &
disown

for _ in $(seq 1 60); do
  sleep 1
  if grep -q '"weights_applied":"[1-9]' "$dir/actor.json" 2>/dev/null &&
     grep -q '"sequences_received":{"[0-9]*":"[1-9][0-9][0-9]' "$dir/run/status.json" 2>/dev/null; then
    echo "multi-host: actor acting with $(grep -o '"weights_version":"[0-9]*"' "$dir/actor.json"), learner $(grep -o '"sequences_received":{[^}]*}' "$dir/run/status.json")"
    exit 0
  fi
done
echo "multi-host: no exchange across the veth within 60 s" >&2
tail -5 "$dir/learner.log" "$dir/actor.log" >&2
exit 1
