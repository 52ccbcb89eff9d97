#!/usr/bin/env bash
# Issue 11, item 4: train with the README's first command under the new LOST detector and
# under the old one (single-scan det C >= 1.2e-16, first point-to-line normals), then drive
# each checkpoint's greedy policy over 200 random `train` episodes with LOST termination
# off and judge every LOST onset against the drift label (`lsnav calibrate --checkpoint`).
# Resumable: a finished training run (its summary.json) or evaluation is not redone;
# delete docs/experiments/lost_signal/<variant>.json to re-evaluate a trained run.
# Results go to docs/experiments/lost_signal/, stamped with the commit and config hash.
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/experiments/lost_signal
mkdir -p "$out" runs
lsnav=./build/bin/lsnav
commit=$(git rev-parse --short HEAD)
old=(--set localisation.lost_detector.signal=DET_C --set localisation.lost_detector.threshold=1.2e-16
     --set localisation.point_to_line_short_faces=false)
local_only=(--set transport.udp_interfaces=127.0.0.1)

for variant in new old; do
  extra=()
  [ "$variant" = old ] && extra=("${old[@]}")
  run=runs/lost_signal_$variant
  if [ ! -f "$run/summary.json" ]; then
    rm -rf "$run"
    "$lsnav" train --actors 2 --minutes 5 --out "$run" "${local_only[@]}" "${extra[@]}" > "$run.log" 2>&1
    echo "$commit" > "$run/commit"
  fi
  if [ ! -f "$out/$variant.json" ]; then
    hash=$(sha256sum "$run/config.textproto" | cut -c1-12)
    eval_json=$("$lsnav" calibrate --config "$run/config.textproto" --map train --drivers policy \
                --checkpoint "$run/checkpoint.pt" --trajectories 200 --json)
    python3 - "$run/summary.json" "$commit" "$hash" "$variant" "$(cat "$run/commit")" > "$out/$variant.json" <<PY
import json, sys
summary = json.load(open(sys.argv[1]))
print(json.dumps({"variant": sys.argv[4], "training_commit": sys.argv[5], "evaluation_commit": sys.argv[2],
                  "config_sha256": sys.argv[3],
                  "training": summary, "onsets": json.loads('''$eval_json''')}, indent=1))
PY
  fi
done
echo "lost_signal_experiment: results in $out"
