#!/usr/bin/env bash
# scripts/reproduce.sh --smoke end to end: every experiment trains over DDS, is evaluated,
# and lands in the tables and curves, each result stamped with its commit and config hash.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d /tmp/lsnav-reproduce-smoke.XXXX)
trap 'rm -rf "$out"' EXIT
scripts/reproduce.sh --smoke --out "$out"
for experiment in full no_rlost no_rlost_geodesic mlp ground_truth; do
  result=$out/runs/${experiment}_s1.json
  grep -q '"commit":"[0-9a-f]\{40\}' "$result" || { echo "FAIL: $result has no commit"; exit 1; }
  grep -q '"config_hash":"[0-9a-f]\{16\}"' "$result" || { echo "FAIL: $result has no config hash"; exit 1; }
  for evaluation in train corridor unseen_1 unseen_2 unseen_3 pilaster_corridor aisles; do
    grep -q "\"name\":\"$evaluation\"" "$result" || { echo "FAIL: $result lacks $evaluation"; exit 1; }
  done
  grep -q "^| $experiment |" "$out/tables.md" || { echo "FAIL: tables.md has no row for $experiment"; exit 1; }
  xmllint --noout "$out/curves_$experiment.svg"
  # The curve's data outlives the run directory: one outcome per training episode.
  episodes=$(grep -o '"episodes":"[0-9]*"' "$result" | grep -o '[0-9]\+')
  [ "$(grep -c '^{"outcome":"[A-Z_]*"}$' "$out/runs/${experiment}_s1/episodes.jsonl")" = "$episodes" ] ||
    { echo "FAIL: $out/runs/${experiment}_s1/episodes.jsonl does not hold $episodes outcomes"; exit 1; }
done
# Without the run directories the curves are drawn again from those logs.
rm -rf "$out/train"
rm "$out/curves_full.svg"
scripts/reproduce.sh --smoke --out "$out" full > /dev/null
xmllint --noout "$out/curves_full.svg"
# A second run resumes: every result exists, so nothing is trained again.
scripts/reproduce.sh --smoke --out "$out" | grep -c "done (" | grep -qx 5 || { echo "FAIL: the rerun did not resume"; exit 1; }
# A budget other than the issue's 15 minutes is never written among the 15-minute results.
if scripts/reproduce.sh --minutes 30 full 2> "$out/minutes.err"; then
  echo "FAIL: --minutes without --out was accepted"; exit 1
fi
grep -q "^reproduce.sh: --minutes 30 needs --out DIR" "$out/minutes.err" ||
  { echo "FAIL: --minutes without --out: $(cat "$out/minutes.err")"; exit 1; }
# ... but --smoke writes to a scratch directory of its own, so it may take --minutes alone.
scripts/reproduce.sh --smoke --minutes 0.1 full > "$out/minutes.out" 2>&1 ||
  { echo "FAIL: --smoke --minutes without --out: $(tail -1 "$out/minutes.out")"; exit 1; }
scratch=$(sed -n 's/^reproduce.sh: results in \(\/tmp\/lsnav-reproduce-smoke\.[^ ]*\) .*/\1/p' "$out/minutes.out")
[ -f "$scratch/runs/full_s1.json" ] || { echo "FAIL: --smoke --minutes wrote no result"; exit 1; }
rm -rf "$scratch"
echo "reproduce smoke: PASS"
