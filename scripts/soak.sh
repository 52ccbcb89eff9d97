#!/usr/bin/env bash
# Soak (not in CI): one lsnav-learner and 4 lsnav-actor processes over Fast DDS on this
# host for SOAK_MINUTES (30). Every 90-150 s one actor, picked at random, is killed with
# SIGKILL and started again; at a third of the run the learner is killed with SIGKILL and
# resumed from its checkpoint. It checks
#   - no crash: every process that ended, ended by our SIGKILL or with exit code 0;
#   - sent == received for every actor session alive at the end (the final learner's
#     summary.json, sequences_received_by_session, against the actor's own status);
#   - the learner's RSS, sampled every 10 s into rss.csv and drawn in rss.svg, stays
#     within +-5% of its median once the replay has filled (from 120 s into each learner
#     life; a resumed learner starts with an empty replay).
# A SIGKILLed learner takes its counts with it, so after the resume every actor is killed
# once (in random order) before any is killed twice: the sessions alive at the end then
# began under the final learner, which saw all they sent.
#
# Usage: scripts/soak.sh [OUT_DIR]   (default runs/soak; build first with scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/soak}
minutes=${SOAK_MINUTES:-30}
[[ $minutes =~ ^[1-9][0-9]{0,3}$ ]] || { echo "soak: SOAK_MINUTES must be a whole number of minutes, 1-9999 (got '$minutes')" >&2; exit 1; }
[[ ${SOAK_SEED:-7} =~ ^[0-9]{1,5}$ ]] || { echo "soak: SOAK_SEED must be a number 0-99999 (got '$SOAK_SEED')" >&2; exit 1; }
actors=4
bin=build/bin
for b in lsnav-learner lsnav-actor; do
  [[ -x $bin/$b ]] || { echo "soak: $bin/$b missing; run scripts/build.sh first" >&2; exit 1; }
done
# Only a soak's own earlier output is ever removed.
if [[ -e $out && ! -f $out/soak.log ]] && [[ -n $(ls -A "$out" 2>/dev/null) || ! -d $out ]]; then
  echo "soak: $out exists and is not an earlier soak's directory; give another OUT_DIR" >&2
  exit 1
fi
rm -rf "$out"
mkdir -p "$out"
RANDOM=${SOAK_SEED:-7}
overrides=(--set "experiment_id=soak-$$" --set "transport.domain_id=$((40 + $$ % 100))"
           --set transport.udp_interfaces=127.0.0.1)
total_s=$((minutes * 60))
learner_kill_s=$((total_s / 3))
crashes=0
start=$(date +%s)
now() { echo $(($(date +%s) - start)); }
log() { echo "soak $(printf '%5d' "$(now)")s: $*" | tee -a "$out/soak.log"; }

rss() { awk '/VmRSS/ { print $2 / 1024 }' "/proc/$1/status" 2>/dev/null || echo 0; }  # MB

# json FILE FIELD: a number or string field of a one-line JSON object.
json() { grep -o "\"$2\":\"\?[^,\"}]*" "$1" | sed -n '1s/.*:"\?//p'; }

start_learner() {  # $1: extra arguments (--resume DIR or --out DIR)
  "$bin/lsnav-learner" --config configs/paper.textproto "${overrides[@]}" "$@" \
    --minutes "$(awk -v s=$((total_s - $(now))) 'BEGIN { print s / 60 }')" --drain-timeout 60 \
    >>"$out/learner.log" 2>&1 &
  learner=$!
  log "learner pid $learner $*"
}

start_actor() {  # $1: actor id
  "$bin/lsnav-actor" --config configs/paper.textproto "${overrides[@]}" --actor-id "$1" \
    --num-actors $actors --status "$out/actor_$1.json" >>"$out/actor_$1.log" 2>&1 &
  actor_pid[$1]=$!
  log "actor $1 pid ${actor_pid[$1]}"
}

# A process that is gone without our SIGKILL must have exited 0.
reap() {  # $1: pid, $2: name
  local rc=0
  wait "$1" || rc=$?
  if ((rc != 0)); then
    log "CRASH: $2 (pid $1) exited with $rc"
    crashes=$((crashes + 1))
  fi
}

kill_hard() {  # $1: pid, $2: name
  kill -KILL "$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
  log "killed $2 (pid $1)"
}

declare -a actor_pid
# Stopped early (Ctrl-C, a timeout): take the learner and the actors down with the script.
trap 'kill -KILL $(jobs -p) 2>/dev/null || true' EXIT
trap 'exit 130' INT TERM
echo "seconds,learner_life,learner_rss_mb,actors_rss_mb,updates" >"$out/rss.csv"
start_learner --out "$out"
life=1
for ((i = 0; i < actors; ++i)); do start_actor $i; done
pending=()  # actors not yet killed since the learner's resume
next_kill=$((90 + RANDOM % 61))
learner_killed=0
while :; do
  sleep 10
  t=$(now)
  actors_rss=0
  for ((i = 0; i < actors; ++i)); do
    if ! kill -0 "${actor_pid[$i]}" 2>/dev/null; then
      reap "${actor_pid[$i]}" "actor $i"
      start_actor $i
    fi
    actors_rss=$(awk -v a="$actors_rss" -v b="$(rss "${actor_pid[$i]}")" 'BEGIN { print a + b }')
  done
  if ! kill -0 "$learner" 2>/dev/null; then
    reap "$learner" "learner"
    break
  fi
  updates=$(json "$out/status.json" updates 2>/dev/null || echo 0)
  echo "$t,$life,$(rss "$learner"),$actors_rss,${updates:-0}" >>"$out/rss.csv"
  state=$(json "$out/status.json" state 2>/dev/null || echo)
  [[ $state == DRAINING || $state == DONE ]] && break
  if ((!learner_killed && t >= learner_kill_s)); then
    kill_hard "$learner" learner
    learner_killed=1
    sleep 2
    start_learner --resume "$out"
    life=2
    pending=($(seq 0 $((actors - 1))))
    for ((i = actors - 1; i > 0; --i)); do  # shuffled
      j=$((RANDOM % (i + 1)))
      tmp=${pending[$i]} pending[$i]=${pending[$j]} pending[$j]=$tmp
    done
  fi
  if ((t >= next_kill && t < total_s - 60)); then
    if ((${#pending[@]} > 0)); then
      victim=${pending[0]}
      pending=("${pending[@]:1}")
    else
      victim=$((RANDOM % actors))
    fi
    kill_hard "${actor_pid[$victim]}" "actor $victim"
    start_actor "$victim"
    next_kill=$((t + 90 + RANDOM % 61))
  fi
done

log "learner finished training; stopping the actors, then the learner"
for ((i = 0; i < actors; ++i)); do kill -TERM "${actor_pid[$i]}" 2>/dev/null || true; done
for ((i = 0; i < actors; ++i)); do reap "${actor_pid[$i]}" "actor $i"; done
kill -TERM "$learner" 2>/dev/null || true
reap "$learner" learner

# sent == received for every actor session alive at the end.
mismatches=0
summary="$out/summary.json"
[[ -f $summary ]] || { log "FAIL: no summary.json"; exit 1; }
for ((i = 0; i < actors; ++i)); do
  session=$(json "$out/actor_$i.json" session)
  sent=$(json "$out/actor_$i.json" sequences_sent)
  received=$(grep -o "\"$i/$session\":\"[0-9]*\"" "$summary" | sed 's/.*:"//; s/"//')
  log "actor $i session $session: sent $sent, received ${received:-none}"
  [[ $sent == "${received:-x}" ]] || mismatches=$((mismatches + 1))
done

# RSS within +-5% of its median once each learner life's replay has filled.
flat=$(awk -F, -v settle=120 'NR > 1 {
    if (!($2 in start)) start[$2] = $1
    if ($1 - start[$2] >= settle) { n[$2]++; v[$2, n[$2]] = $3 }
  }
  END {
    worst = (length(n) == 0) ? 1 : 0  # no sample to judge is no pass
    for (l in n) {
      m = n[l]; for (i = 1; i <= m; ++i) s[i] = v[l, i]
      for (i = 1; i <= m; ++i) for (j = i + 1; j <= m; ++j) if (s[j] < s[i]) { x = s[i]; s[i] = s[j]; s[j] = x }
      med = (m % 2) ? s[(m + 1) / 2] : (s[m / 2] + s[m / 2 + 1]) / 2
      lo = s[1] / med - 1; hi = s[m] / med - 1
      printf "life %s: median %.1f MB, min %+.1f%%, max %+.1f%% (%d samples); ", l, med, 100 * lo, 100 * hi, m
      if (-lo > worst) worst = -lo; if (hi > worst) worst = hi
    }
    printf "worst %.1f%%\n", 100 * worst
  }' "$out/rss.csv")
log "learner RSS after 120 s of each life: $flat"
worst=$(sed 's/.*worst \([0-9.]*\)%.*/\1/' <<<"$flat")

# rss.svg: the learner's RSS over time, one line per learner life.
awk -F, 'NR > 1 { t[NR] = $1; l[NR] = $2; r[NR] = $3; if ($3 > max) max = $3; if ($1 > tmax) tmax = $1; n = NR }
  END {
    w = 720; h = 320; x0 = 60; y0 = 280; top = max * 1.15
    printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"12\">\n", w, h
    printf "<rect width=\"%d\" height=\"%d\" fill=\"white\"/>\n", w, h
    printf "<text x=\"%d\" y=\"20\">learner RSS (MB) over the soak (s); a SIGKILLed learner resumed once</text>\n", x0
    printf "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\"/>\n", x0, y0, w - 20, y0
    printf "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"40\" stroke=\"black\"/>\n", x0, y0, x0
    for (k = 0; k <= 4; ++k) {
      y = y0 - k * (y0 - 40) / 4
      printf "<text x=\"5\" y=\"%.0f\">%.0f</text>\n", y + 4, top * k / 4
      printf "<text x=\"%.0f\" y=\"%d\">%.0f</text>\n", x0 + k * (w - 80) / 4 - 10, y0 + 18, tmax * k / 4
    }
    for (i = 2; i <= n; ++i) {
      if (l[i] != prev) { if (prev != "") printf "\"/>\n"; printf "<polyline fill=\"none\" stroke=\"%s\" points=\"", l[i] == 1 ? "steelblue" : "darkorange"; prev = l[i] }
      printf "%.1f,%.1f ", x0 + t[i] / tmax * (w - 80), y0 - r[i] / top * (y0 - 40)
    }
    printf "\"/>\n</svg>\n"
  }' "$out/rss.csv" >"$out/rss.svg"

log "crashes $crashes, sessions with sent != received $mismatches, worst RSS deviation ${worst}%"
if ((crashes == 0 && mismatches == 0)) && awk -v w="$worst" 'BEGIN { exit !(w <= 5) }'; then
  log "PASS"
else
  log "FAIL"
  exit 1
fi
