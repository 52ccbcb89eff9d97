#!/usr/bin/env bash
# Three "hosts" as network namespaces on one bridge, multicast dropped inside each, so the
# discovery server is the only way peers find each other:
#   h0: discovery server + learner;  h1, h2: one actor each, with its own host name.
# Every node is started as the compose files start it: deploy/node.sh ROLE with
# deploy/lsnav.env. Checks, in order:
#   1. with no discovery server running, nothing matches within 15 s;
#   2. once it runs, host 1's sequences arrive and it acts with the learner's weights;
#   3. host 2, joining late, gets the current weights within 2 s of starting;
#   4. host 1, killed (SIGKILL) and restarted, rejoins;
#   5. after a clean stop, every live actor's sent == the learner's received == what the
#      learner's summary says the actor reported, per actor id, and the ids are distinct;
#   6. the secure mode (LSNAV_SECURITY=on, keys from deploy/security/make-keys.sh): with
#      no discovery server, host 1's actor reaches the learner as its initial peer, and
#      sent == received again.
# Usage: multihost_test.sh BIN_DIR, from the repository root, as root. Tears everything down.
set -euo pipefail
bin=$(cd "$1" && pwd)
id=$$
pre=lsmh$id
sw=${pre}_sw
hosts=("${pre}_h0" "${pre}_h1" "${pre}_h2")
net=10.$((id % 200 + 20)).$((id / 200 % 250)).
dir=$(mktemp -d)
pids=()
cleanup() {
  for ns in "${hosts[@]}" "$sw"; do
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -9 2>/dev/null || true
    ip netns del "$ns" 2>/dev/null || true
  done
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 1' INT TERM  # still through cleanup
# Namespaces a killed earlier run of this test left behind (its pid is in their names).
for ns in $(ip netns list | awk '/^lsmh[0-9]+_/ {print $1}'); do
  owner=${ns#lsmh}
  owner=${owner%%_*}
  kill -0 "$owner" 2>/dev/null && continue
  ip netns pids "$ns" | xargs -r kill -9 2>/dev/null || true
  ip netns del "$ns" 2>/dev/null || true
done
fail() {
  echo "multihost: FAIL: $*" >&2
  for f in "$dir"/*.log; do echo "--- $(basename "$f")" >&2; tail -4 "$f" >&2; done
  exit 1
}
# A JSON field's value (as protobuf's JSON prints it: 64-bit integers quoted).
field() { grep -o "\"$2\":\"\?[^,\"}]*" "$1" 2>/dev/null | sed -n '1s/.*:"\?//p'; }
# An entry of one of a JSON file's maps: map_entry FILE MAP KEY.
map_entry() { grep -o "\"$2\":{[^}]*}" "$1" 2>/dev/null | grep -o "\"$3\":\"[0-9]*" | sed 's/.*:"//'; }
wait_for() {  # seconds, description, test command...
  local limit=$1 what=$2
  shift 2
  for _ in $(seq 1 $((limit * 10))); do
    if "$@"; then return 0; fi
    sleep 0.1
  done
  fail "$what within $limit s"
}

# The network: a bridge in its own namespace, a veth from each host to it.
ip netns add "$sw"
ip -n "$sw" link add br0 type bridge
ip -n "$sw" link set br0 up
for i in 0 1 2; do
  ns=${hosts[$i]}
  ip netns add "$ns"
  ip link add "m${id}h$i" type veth peer name "m${id}s$i"
  ip link set "m${id}h$i" netns "$ns"
  ip link set "m${id}s$i" netns "$sw"
  ip -n "$sw" link set "m${id}s$i" master br0 up
  ip -n "$ns" addr add "${net}$((i + 1))/24" dev "m${id}h$i"
  ip -n "$ns" link set lo up
  ip -n "$ns" link set "m${id}h$i" up
  # No multicast in or out: only the discovery server can introduce peers.
  ip netns exec "$ns" nft -f - <<'EOF'
table inet lsnav_multihost {
  chain out { type filter hook output priority 0; ip daddr 224.0.0.0/4 drop; }
  chain in { type filter hook input priority 0; ip daddr 224.0.0.0/4 drop; }
}
EOF
done

# The compose files' environment, for this run.
set -a
# shellcheck source=../deploy/lsnav.env
source deploy/lsnav.env
set +a
export PATH="$bin:$PATH" LSNAV_EXPERIMENT=multihost$id LSNAV_RUN_DIR="$dir/run" LSNAV_MINUTES=3
export LSNAV_LEARNER_HOST=${net}1

# start NAME HOST_INDEX ROLE [flags...]: deploy/node.sh ROLE on that host, under its own
# host name (a UTS namespace), as a container would be; its pid goes to $dir/NAME.pid.
start() {
  local name=$1 host=$2 role=$3
  shift 3
  LSNAV_INTERFACE=${net}$((host + 1)) ip netns exec "${hosts[$host]}" unshare --uts \
    sh -c 'hostname "$0" && exec deploy/node.sh "$@"' "lsnav-host-$host" "$role" "$@" >"$dir/$name.log" 2>&1 &
  echo $! >"$dir/$name.pid"
  disown
}
stop() {  # NAME SIGNAL: signal it and wait for it to exit
  local pid
  pid=$(cat "$dir/$1.pid")
  kill "-$2" "$pid" 2>/dev/null || true
  for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  fail "$1 did not exit within 10 s of SIG$2"
}
received_from() { map_entry "$dir/run/status.json" sequences_received "$(field "$dir/$1.json" actor_id)"; }

# 1. No discovery server: the learner and host 1's actor must not find each other.
start learner 0 learner --drain-timeout 1
start actor1 1 actor --status "$dir/actor1.json"
sleep 15
[ "$(field "$dir/actor1.json" weights_applied)" = "" ] || [ "$(field "$dir/actor1.json" weights_applied)" = 0 ] ||
  fail "host 1 got weights with no discovery server: multicast is not blocked"
grep -q '"sequences_received":{"' "$dir/run/status.json" 2>/dev/null &&
  fail "the learner received sequences with no discovery server"
echo "multihost: nothing matched in 15 s without the discovery server"

# 2. The discovery server starts: host 1 joins.
start discovery 0 discovery
has_exchange() {
  [ "$(field "$dir/$1.json" weights_applied)" -ge 1 ] 2>/dev/null &&
    [ "$(received_from "$1")" -ge 50 ] 2>/dev/null
}
wait_for 15 "host 1 exchanging with the learner after the discovery server started" has_exchange actor1
echo "multihost: host 1 trains through the discovery server ($(received_from actor1) sequences in)"

# 3. Host 2 joins late, once the learner is training, and gets the current weights at once.
trained() { [ "$(field "$dir/run/status.json" weights_version)" -ge 100 ] 2>/dev/null; }
wait_for 30 "the learner publishing trained weights" trained
current=$(field "$dir/run/status.json" weights_version)
start actor2 2 actor --status "$dir/actor2.json"
wait_for 15 "host 2 exchanging with the learner" has_exchange actor2
first=$(grep -o 'acting with weights v[0-9]* after [0-9.]* s' "$dir/actor2.log" | sed -n 1p)
version=$(sed 's/.*weights v\([0-9]*\).*/\1/' <<<"$first")
seconds=$(sed 's/.* after \([0-9.]*\) s/\1/' <<<"$first")
[ "$version" -ge "$current" ] || fail "host 2 started on weights v$version, older than the learner's v$current"
awk -v s="$seconds" 'BEGIN { exit !(s <= 2) }' || fail "host 2 took $seconds s from its start to its first weights"
echo "multihost: late host 2 acted with v$version (learner at v$current when it started) $seconds s after its start"

# 4. Host 1 is killed and restarted: a new process, so a new actor id and session.
stop actor1 KILL
old_id=$(field "$dir/actor1.json" actor_id)
mv "$dir/actor1.json" "$dir/actor1_killed.json"
start actor1 1 actor --status "$dir/actor1.json"
wait_for 15 "restarted host 1 exchanging with the learner" has_exchange actor1
echo "multihost: host 1 rejoined after SIGKILL as actor $(field "$dir/actor1.json" actor_id) (was $old_id)"

# 5. A clean stop: actors first (they hand over what they made), then the learner.
stop actor1 INT
stop actor2 INT
stop learner INT
[ -f "$dir/run/summary.json" ] || fail "the learner wrote no summary.json"
ids=()
for a in actor1 actor2; do
  aid=$(field "$dir/$a.json" actor_id)
  sent=$(field "$dir/$a.json" sequences_sent)
  got=$(map_entry "$dir/run/summary.json" sequences_received "$aid")
  reported=$(map_entry "$dir/run/summary.json" sequences_sent "$aid")
  [ -n "$sent" ] && [ "$sent" = "$got" ] || fail "$a (actor $aid) sent $sent sequences, the learner received ${got:-none}"
  # What the learner says the actor reported: no launcher reads the actors' files.
  [ "$reported" = "$sent" ] || fail "$a (actor $aid) sent $sent, the learner's summary says it reported ${reported:-nothing}"
  ids+=("$aid")
  echo "multihost: $a (actor $aid) sent $sent, reported $reported to the learner, learner received $got"
done
[ "${ids[0]}" != "${ids[1]}" ] && [ "${ids[0]}" != "$old_id" ] && [ "${ids[1]}" != "$old_id" ] ||
  fail "actor ids are not distinct: ${ids[*]} $old_id"

# 6. The secure mode: a new run, the discovery server stopped, DDS Security on.
stop discovery TERM
deploy/security/make-keys.sh --out "$dir/keys" --domain "$LSNAV_DOMAIN" --days 1 >/dev/null
export LSNAV_SECURITY=on LSNAV_KEYS_DIR="$dir/keys" LSNAV_RUN_DIR="$dir/secure" LSNAV_EXPERIMENT=multihost${id}s
rm -f "$dir/actor1.json"
start learner 0 learner --drain-timeout 1
start actor1 1 actor --status "$dir/actor1.json"
received_from() { map_entry "$dir/secure/status.json" sequences_received "$(field "$dir/$1.json" actor_id)"; }
wait_for 20 "host 1 exchanging with the secured learner, its initial peer" has_exchange actor1
stop actor1 INT
stop learner INT
aid=$(field "$dir/actor1.json" actor_id)
sent=$(field "$dir/actor1.json" sequences_sent)
got=$(map_entry "$dir/secure/summary.json" sequences_received "$aid")
reported=$(map_entry "$dir/secure/summary.json" sequences_sent "$aid")
[ -n "$sent" ] && [ "$sent" = "$got" ] && [ "$sent" = "$reported" ] ||
  fail "secured actor $aid sent $sent sequences, reported ${reported:-nothing}, the learner received ${got:-none}"
echo "multihost: secure mode without a discovery server: actor $aid sent $sent, learner received $got"
echo "multihost: PASS"
