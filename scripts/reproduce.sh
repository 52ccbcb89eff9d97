#!/usr/bin/env bash
# Regenerates lsnav's results (docs/results.md): every experiment of configs/experiments/
# trained with `lsnav train` (one lsnav-learner and two lsnav-actor processes over Fast
# DDS) for a fixed budget per seed, each final model evaluated with `lsnav eval` on the
# evaluation suite, then the tables (`lsnav results`) and the curves (`lsnav curves`).
#
#   scripts/reproduce.sh [--smoke] [--out DIR] [--seeds "1 2"] [--minutes M] [EXPERIMENT...]
#
# --minutes M trains each run for M minutes instead of the issue's 15, to find the budget
# the final checkpoint needs; its results must go elsewhere (--out), and its training runs
# go to runs/reproduce_<M>min/, so that no run of one budget is taken for the other's.
#
# Resumable, split by run: a run whose result JSON (DIR/runs/<experiment>_s<seed>.json)
# exists is not redone; delete that file to redo its evaluation, and its run directory too
# to retrain it. Training runs go to runs/reproduce/
# (DIR/train with --smoke), out of docs/. Each result JSON carries the commit
# lsnav was built from and the effective config's hash (from the run's summary.json).
# Run time on the 2-core reference VM: 13 runs x (15 min training + ~1 min evaluation),
# about 3.5 hours. --smoke: one seed per experiment, 0.5 min each, a few evaluation
# episodes, into a scratch directory by default: about 5 minutes, what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
lsnav=./build/bin/lsnav
smoke=false
out=docs/results
experiments=()
while [ $# -gt 0 ]; do
  case "$1" in
    --smoke) smoke=true; out=${out_set:-$(mktemp -d /tmp/lsnav-reproduce-smoke.XXXX)} ;;
    --out) out=$2; out_set=$2; shift ;;
    --seeds) seeds_set=$2; shift ;;
    --minutes) minutes_set=$2; shift ;;
    -*) echo "reproduce.sh: unknown flag $1" >&2; exit 2 ;;
    *) experiments+=("$1") ;;
  esac
  shift
done
# The issue's four, and `no_rlost` without the localisable shaping too (must-show 3a).
[ ${#experiments[@]} -gt 0 ] || experiments=(full no_rlost no_rlost_geodesic mlp ground_truth)

# Seeds per experiment (the thresholds apply to the mean over them) and the budget.
declare -A seeds=([full]="1 2 3" [no_rlost]="1 2 3" [no_rlost_geodesic]="1 2 3" [mlp]="1 2" [ground_truth]="1 2")
minutes=15
episodes_train=200 episodes_scenarios=50 episodes_unseen=100
if $smoke; then
  seeds=([full]="1" [no_rlost]="1" [no_rlost_geodesic]="1" [mlp]="1" [ground_truth]="1")
  minutes=0.5 episodes_train=4 episodes_scenarios=4 episodes_unseen=2
fi
if [ -n "${minutes_set:-}" ]; then
  [[ $minutes_set =~ ^[0-9]+([.][0-9]+)?$ ]] && awk "BEGIN { exit !($minutes_set > 0) }" ||
    { echo "reproduce.sh: --minutes wants a positive number of minutes, not '$minutes_set'" >&2; exit 2; }
  # --smoke writes to a scratch directory anyway, so only a real run needs --out.
  $smoke || [ -n "${out_set:-}" ] ||
    { echo "reproduce.sh: --minutes $minutes_set needs --out DIR: docs/results holds the 15-minute runs" >&2; exit 2; }
  minutes=$minutes_set
  train_dir=${train_dir:-runs/reproduce_${minutes}min}
fi
if [ -n "${seeds_set:-}" ]; then
  for experiment in "${!seeds[@]}"; do seeds[$experiment]=$seeds_set; done
fi
local_only=(--set transport.udp_interfaces=127.0.0.1)  # one host: keep DDS traffic on loopback

# Training runs (episode logs, checkpoints: megabytes each) stay out of docs/, under runs/.
train_dir=${train_dir:-runs/reproduce}
$smoke && train_dir=$out/train
mkdir -p "$out/runs" "$train_dir"
start=$(date +%s)
for experiment in "${experiments[@]}"; do
  config=configs/experiments/$experiment.textproto
  [ -f "$config" ] || { echo "reproduce.sh: no experiment '$experiment' ($config)" >&2; exit 2; }
  # An experiment outside the table above (a screen of one change) runs --seeds, else seed 1.
  for seed in ${seeds[$experiment]:-${seeds_set:-1}}; do
    name=${experiment}_s$seed
    result=$out/runs/$name.json
    [ -f "$result" ] && { echo "reproduce.sh: $name done ($result)"; continue; }
    run=$train_dir/$name
    # A finished training (its model.pt and summary.json are written last) is kept: only
    # its evaluation is redone. Delete the run directory too to retrain.
    if [ -f "$run/model.pt" ] && [ -f "$run/summary.json" ]; then
      echo "reproduce.sh: $name trained ($run), evaluating it"
    else
      rm -rf "$run"
      echo "reproduce.sh: training $name for $minutes min"
      "$lsnav" train --config "$config" --set seed="$seed" --actors 2 --minutes "$minutes" --out "$run" \
        "${local_only[@]}" > "$run.log" 2>&1 || { echo "reproduce.sh: $name failed, see $run.log" >&2; exit 1; }
    fi
    # The evaluation suite, each with the shipped environment (LOST ends episodes for every
    # agent) and the scan-matcher pose; seed 7 for every run, so all agents meet the same starts.
    # All of them run before anything is written: a failed evaluation stops the script
    # instead of leaving a result file with a hole in it.
    evaluate() {
      local label=$1 summary; shift
      summary=$("$lsnav" eval --checkpoint "$run/model.pt" --pose scan_matcher --seed 7 --json "$@") ||
        { echo "reproduce.sh: $name's evaluation '$label' failed (lsnav eval $*)" >&2; exit 1; }
      evaluations+=("{\"name\":\"$label\",\"summary\":$summary}")
    }
    evaluations=()
    evaluate train --map train --episodes $episodes_train
    evaluate corridor --map corridor --scenario all --episodes $episodes_scenarios
    for k in 1 2 3; do
      evaluate unseen_$k --map unseen_$k --episodes $episodes_unseen
    done
    evaluate pilaster_corridor --map pilaster_corridor --scenario all --episodes $episodes_scenarios
    evaluate aisles --map aisles --scenario all --episodes $episodes_scenarios
    (IFS=,; printf '{"experiment":"%s","seed":%s,"training":%s,"evaluations":[%s]}\n' \
      "$experiment" "$seed" "$(cat "$run/summary.json")" "${evaluations[*]}") > "$result.tmp"
    # The curves need only each episode's outcome: a thin copy of the episode log (about
    # 100 kB) is kept beside the result, since the run directory (megabytes) is not.
    mkdir -p "$out/runs/$name"
    grep -o '"outcome":"[A-Z_]*"' "$run/episodes.jsonl" | sed 's/.*/{&}/' > "$out/runs/$name/episodes.jsonl"
    mv "$result.tmp" "$result"
  done
done

"$lsnav" results "$out"/runs/*.json --markdown "$out/tables.md"
for experiment in "${experiments[@]}"; do
  # Every seed with a result, not only this invocation's --seeds: a resumed experiment
  # keeps all its curves. A result without its thin episode log (made before they were
  # kept) leaves the committed figure as it is rather than drop that seed from it.
  runs=() missing=()
  for result in "$out/runs/${experiment}"_s*.json; do
    [ -f "$result" ] || continue
    log_dir=${result%.json}
    if [ -f "$log_dir/episodes.jsonl" ]; then runs+=("$log_dir"); else missing+=("$(basename "$log_dir")"); fi
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "reproduce.sh: curves_$experiment.svg kept as it is: no episode log of ${missing[*]} in $out/runs"
    continue
  fi
  [ ${#runs[@]} -gt 0 ] || { echo "reproduce.sh: no results of $experiment in $out/runs for its curves"; continue; }
  "$lsnav" curves "${runs[@]}" --out "$out/curves_$experiment.svg" --title "lsnav $experiment: training episodes, per seed"
done
echo "reproduce.sh: results in $out (tables.md, curves_*.svg, runs/*.json) after $(( $(date +%s) - start )) s"
