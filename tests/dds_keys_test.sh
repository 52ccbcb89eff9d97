#!/usr/bin/env bash
# deploy/security/make-keys.sh makes what the DDS Security plugins read: identities signed
# by the CA, governance and permissions that parse and whose signatures verify, grants for
# exactly the certificates' subjects, the private keys readable by their owner only, and it
# refuses to overwrite a CA without --force. Run from the repository root.
set -euo pipefail
fail() { echo "dds keys: FAIL: $*" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
deploy/security/make-keys.sh --out "$dir/keys" --domain 42 --days 30 >/dev/null
k=$dir/keys
openssl verify -CAfile "$k/ca.pem" "$k/learner.pem" "$k/actor.pem" >/dev/null || fail "identities not signed by the CA"
for doc in governance permissions; do
  xmllint --noout "$k/$doc.xml" || fail "$doc.xml does not parse"
  openssl smime -verify -in "$k/$doc.p7s" -CAfile "$k/ca.pem" -out "$dir/$doc.signed" 2>/dev/null ||
    fail "$doc.p7s does not verify against the CA"
  # The signed content is the document (smime -text adds a Content-Type line and CRLFs).
  tr -d '\r' <"$dir/$doc.signed" | sed '1{/^Content-Type/d}' | sed '1{/^$/d}' | cmp -s - "$k/$doc.xml" ||
    fail "$doc.p7s does not carry $doc.xml"
done
for role in learner actor; do
  subject=$(openssl x509 -in "$k/$role.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  [[ $subject == CN=* ]] || fail "$role's subject is not in RFC 2253 order: $subject"
  grep -qF "<subject_name>$subject</subject_name>" "$k/permissions.xml" || fail "no grant for $subject"
  [ "$(stat -c %a "$k/$role.key")" = 600 ] || fail "$role.key is readable by others"
done
grep -q "<id>42</id>" "$k/governance.xml" || fail "governance does not name domain 42"
# The actor's grant may not publish weights; the learner's may.
awk '/<grant name="actor">/,/<\/grant>/' "$k/permissions.xml" | awk '/<publish>/,/<\/publish>/' |
  grep -q lsnav_weights && fail "actors may publish weights"
awk '/<grant name="learner">/,/<\/grant>/' "$k/permissions.xml" | awk '/<publish>/,/<\/publish>/' |
  grep -q lsnav_weights || fail "the learner may not publish weights"
# Every lsnav topic has a governance rule (a topic without one fails every endpoint on it).
topics=$(grep -ho '"lsnav_[a-z_]*"' common/transport/*_channel.cc | tr -d '"' | sort -u)
[ "$(wc -w <<<"$topics")" -ge 5 ] || fail "found only these topics in common/transport: $topics"
for topic in $topics; do
  grep -q "<topic_expression>$topic</topic_expression>" "$k/governance.xml" || fail "no governance rule for $topic"
done
deploy/security/make-keys.sh --out "$k" 2>/dev/null && fail "an existing CA was overwritten without --force"
deploy/security/make-keys.sh --out "$k" --domain 999 2>/dev/null && fail "domain 999 was accepted"
echo "dds keys: PASS"
