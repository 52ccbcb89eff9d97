#!/usr/bin/env bash
# The compose files as far as they can be checked without a Docker engine:
# `docker-compose config -q` accepts both, the services are there, the actors-only file
# needs LSNAV_LEARNER_HOST, and a broken file is refused (so that this test can fail).
# Run from the repository root.
set -uo pipefail
fail() { echo "compose: FAIL: $*" >&2; exit 1; }
main=deploy/docker-compose.yml
actors=deploy/docker-compose.actors.yml

docker-compose -f "$main" config -q || fail "$main is refused"
services=$(docker-compose -f "$main" config --services | sort | tr '\n' ' ')
[ "$services" = "actor discovery learner " ] || fail "$main has services '$services', want actor discovery learner"

LSNAV_LEARNER_HOST=192.0.2.1 docker-compose -f "$actors" config -q || fail "$actors is refused"
services=$(LSNAV_LEARNER_HOST=192.0.2.1 docker-compose -f "$actors" config --services | tr '\n' ' ')
[ "$services" = "actor " ] || fail "$actors has services '$services', want only actor"
# Captured first: `grep -q` on the pipe would close it early, and pipefail would count
# docker-compose's SIGPIPE as a failure.
resolved=$(LSNAV_LEARNER_HOST=192.0.2.1 docker-compose -f "$actors" config)
grep -q "LSNAV_LEARNER_HOST: 192.0.2.1" <<<"$resolved" || fail "$actors does not point its actors at LSNAV_LEARNER_HOST"
# Security is off unless asked for, and then every node of both files has it.
grep -q 'LSNAV_SECURITY: "off"' <<<"$resolved" || fail "$actors does not default LSNAV_SECURITY to off"
for file in "$main" "$actors"; do
  on=$(LSNAV_SECURITY=on LSNAV_LEARNER_HOST=192.0.2.1 docker-compose -f "$file" config)
  nodes=$(grep -c 'LSNAV_SECURITY: "on"' <<<"$on" || true)
  want=$(LSNAV_LEARNER_HOST=192.0.2.1 docker-compose -f "$file" config --services | wc -l)
  [ "$nodes" = "$want" ] || fail "$file: LSNAV_SECURITY=on reaches $nodes of $want services"
  grep -q "/lsnav/deploy/security/keys" <<<"$on" || fail "$file does not mount the keys"
done
message=$(env -u LSNAV_LEARNER_HOST docker-compose -f "$actors" config -q 2>&1) && fail "$actors accepted without LSNAV_LEARNER_HOST"
grep -q "LSNAV_LEARNER_HOST" <<<"$message" || fail "no LSNAV_LEARNER_HOST in the error: $message"

# Negative controls, in a scratch copy beside the env file they read.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp deploy/lsnav.env "$scratch/"
sed 's/^services:/servces:/' "$main" >"$scratch/schema.yml"
sed 's/^    command: \["learner"\]/    command: ["learner"/' "$main" >"$scratch/syntax.yml"
for broken in schema syntax; do
  cmp -s "$main" "$scratch/$broken.yml" && fail "the $broken control did not change the file"
  docker-compose -f "$scratch/$broken.yml" config -q 2>/dev/null && fail "a $broken error was accepted"
done
echo "compose: PASS (both files valid, services discovery learner actor, broken files refused)"
