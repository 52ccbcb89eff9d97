#!/usr/bin/env bash
# Makes what DDS Security needs for lsnav (Fast DDS 2.9's builtin PKI-DH, Access-Permissions
# and AES-GCM-GMAC plugins), with openssl:
#   ca.pem, ca.key             one ECDSA P-256 CA, for identities and permissions both
#   learner.pem, learner.key   the learner's identity
#   actor.pem, actor.key       the identity every actor shares
#   governance.xml/.p7s        the domain's rules: nobody unauthenticated, every lsnav topic
#                              access-controlled and encrypted
#   permissions.xml/.p7s       who may do what: actors publish sequences, episode stats and
#                              actor reports and read weights and ingest progress; the
#                              learner the reverse
# The .p7s files are the XML signed by the CA (S/MIME, as the plugins read them).
#
#   deploy/security/make-keys.sh [--out DIR] [--domain N] [--days N] [--force]
#
# DIR defaults to deploy/security/keys (mounted by the compose files). Keep ca.key off
# the hosts: they need ca.pem, their role's .pem/.key and the two .p7s files.
set -euo pipefail
out=deploy/security/keys domain=17 days=365 force=false
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift ;;
    --domain) domain=$2; shift ;;
    --days) days=$2; shift ;;
    --force) force=true ;;
    *) echo "make-keys.sh: unknown argument '$1' (--out DIR, --domain N, --days N, --force)" >&2; exit 2 ;;
  esac
  shift
done
[[ $domain =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || { echo "make-keys.sh: --domain must be 0..232, got '$domain'" >&2; exit 2; }
[[ $days =~ ^[1-9][0-9]*$ ]] || { echo "make-keys.sh: --days must be a positive integer, got '$days'" >&2; exit 2; }
if [ -e "$out/ca.key" ] && ! $force; then
  echo "make-keys.sh: $out/ca.key exists; --force replaces every key and document there" >&2
  exit 2
fi
mkdir -p "$out"
cd "$out"
umask 077

openssl ecparam -name prime256v1 -genkey -noout -out ca.key
openssl req -x509 -new -key ca.key -sha256 -days "$days" -subj "/C=DE/O=lsnav/CN=lsnav CA" -out ca.pem 2>/dev/null
for role in learner actor; do
  openssl ecparam -name prime256v1 -genkey -noout -out "$role.key"
  openssl req -new -key "$role.key" -subj "/C=DE/O=lsnav/CN=lsnav $role" -out "$role.csr" 2>/dev/null
  openssl x509 -req -in "$role.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -sha256 -days "$days" \
    -out "$role.pem" 2>/dev/null
  rm -f "$role.csr"
done
rm -f ca.srl

# Subjects as the permissions plugin compares them: RFC 2253 order, CN first (FACTS.md:
# any other order fails participant creation with only a generic error).
subject() { openssl x509 -in "$1.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'; }
# Validity in local time, the format the plugin parses.
not_before=$(date +%Y-%m-%dT%H:%M:%S)
not_after=$(date -d "+$days days" +%Y-%m-%dT%H:%M:%S)

topic_rule() {
  cat <<RULE
        <topic_rule>
          <topic_expression>$1</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
RULE
}
# dds_open SCHEMA: a DDS Security document's preamble, up to its <dds> element.
dds_open() {
  cat <<OPEN
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_$1.xsd">
OPEN
}
{
  dds_open governance
  cat <<HEAD
  <domain_access_rules>
    <domain_rule>
      <domains><id>$domain</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
HEAD
  for topic in lsnav_sequences lsnav_episode_stats lsnav_actor_reports lsnav_weights lsnav_ingest_progress; do
    topic_rule "$topic"
  done
  cat <<TAIL
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
TAIL
} >governance.xml

# grant NAME SUBJECT "PUBLISHED TOPICS" "SUBSCRIBED TOPICS"; any partition (the experiment id).
grant() {
  local topics
  cat <<GRANT
    <grant name="$1">
      <subject_name>$2</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id>$domain</id></domains>
GRANT
  for side in publish subscribe; do
    [ "$side" = publish ] && topics=$3 || topics=$4
    echo "        <$side>"
    echo "          <topics>"
    for t in $topics; do echo "            <topic>$t</topic>"; done
    echo "          </topics>"
    echo "          <partitions><partition>*</partition></partitions>"
    echo "        </$side>"
  done
  cat <<GRANT
      </allow_rule>
      <default>DENY</default>
    </grant>
GRANT
}
{
  dds_open permissions
  echo "  <permissions>"
  grant learner "$(subject learner)" "lsnav_weights lsnav_ingest_progress" \
    "lsnav_sequences lsnav_episode_stats lsnav_actor_reports"
  grant actor "$(subject actor)" "lsnav_sequences lsnav_episode_stats lsnav_actor_reports" \
    "lsnav_weights lsnav_ingest_progress"
  cat <<TAIL
  </permissions>
</dds>
TAIL
} >permissions.xml

for doc in governance permissions; do
  openssl smime -sign -in "$doc.xml" -text -out "$doc.p7s" -signer ca.pem -inkey ca.key
done
chmod 644 ca.pem learner.pem actor.pem governance.xml governance.p7s permissions.xml permissions.p7s
echo "make-keys.sh: CA, learner and actor identities, governance and permissions (domain $domain, $days days) in $out"
