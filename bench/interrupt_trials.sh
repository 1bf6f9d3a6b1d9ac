#!/usr/bin/env bash
# Interrupts at random moments (issue 23): for a study, one run that is never stopped, then
#   - KILL trials: the run is killed (SIGKILL) at a random moment, then `run --resume`; the
#     resumed folder must equal the uninterrupted one byte for byte, wall times aside;
#   - INT trials: Ctrl-C (SIGINT) at a random moment; the run must exit with status 130 within
#     2 s, leaving a complete folder (best.json, history.csv, timeseries.csv).
# A moment is drawn as a generation k, uniform over the uninterrupted run's generations, and a
# delay uniform over one generation's mean wall time: the signal comes once k generations are
# journaled, plus the delay, so that it lands inside the run however loaded the machine is (the
# seed makes the draws repeatable). Studies whose optimizer evaluates a generation as one batch
# (the GA, CMA-ES).
#
#   bench/interrupt_trials.sh STUDY [TRIALS] [SEED] [BUDGET]
#   e.g. bench/interrupt_trials.sh studies/thesis/ch2_two_link.toml 10 1 quick
set -euo pipefail
study=$1
trials=${2:-10}
RANDOM=${3:-1}
budget=${4:-quick}
bin=${GAITFORGE_BIN:-build/bin/gaitforge}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

args=(--seed 1 --budget "$budget" --threads 2)
# One folder's files without wall times, as text.
fingerprint() {
  local dir
  dir=$(find "$1" -name best.json -printf '%h\n' | sort)
  for d in $dir; do
    echo "== ${d#"$1"}"
    grep -v '"wall_seconds"' "$d/best.json"
    sed 's/,[^,]*$//' "$d/history.csv"
    cat "$d/improvements.csv" "$d/study.toml"
    [ -f "$d/timeseries.csv" ] && cat "$d/timeseries.csv"
  done | sha256sum | cut -c1-16
}

start=$(date +%s.%N)
"$bin" run "$study" --out "$work/reference" "${args[@]}" >/dev/null 2>&1
wall=$(echo "$(date +%s.%N) - $start" | bc)
reference=$(fingerprint "$work/reference")
generations=$(($(find "$work/reference" -name history.csv -exec cat {} + | wc -l) - 1))
per_generation=$(echo "scale=3; $wall / $generations" | bc)
echo "study $study, budget $budget: uninterrupted run $(printf %.1f "$wall") s, $generations generations, files $reference"

# Starts the run into $1 in the background ($pid), and returns once it has journaled a random
# number of generations and then slept a random part of one ($at: "generation k + d s").
launch() {
  local out=$1 k delay
  k=$((RANDOM % generations))
  delay=$(echo "scale=3; $per_generation * $RANDOM / 32768" | bc)
  "$bin" run "$study" --out "$out" "${args[@]}" >/dev/null 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null &&
        [ "$(cat "$out"/*/*/seed-1/checkpoint.journal 2>/dev/null | grep -c '^sum ' || true)" -lt "$k" ]; do
    sleep 0.01
  done
  sleep "$delay"
  at="after generation $k + $(printf %.2f "$delay") s"
}

kill_ok=0
for t in $(seq 1 "$trials"); do
  out="$work/kill-$t"
  launch "$out"
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  journaled=$(cat "$out"/*/*/seed-1/checkpoint.journal 2>/dev/null | grep -c '^sum ' || true)
  state="$journaled batches journaled"
  [ -z "$(find "$out" -name checkpoint.journal)" ] && [ -n "$(find "$out" -name best.json)" ] &&
    state="the run had finished"
  "$bin" run "$study" --out "$out" "${args[@]}" --resume >/dev/null 2>"$work/resume.err"
  got=$(fingerprint "$out")
  verdict=differs
  [ "$got" = "$reference" ] && verdict=identical && kill_ok=$((kill_ok + 1))
  echo "KILL trial $t: $at, $state; resumed: $verdict"
done

int_ok=0
for t in $(seq 1 "$trials"); do
  out="$work/int-$t"
  launch "$out"
  sent=$(date +%s.%N)
  kill -INT "$pid" 2>/dev/null || true
  status=0
  wait "$pid" || status=$?
  took=$(echo "$(date +%s.%N) - $sent" | bc)
  complete=no
  d=$(find "$out" -name best.json -printf '%h\n' | head -1)
  if [ -n "$d" ] && [ -f "$d/history.csv" ] && [ -f "$d/improvements.csv" ] &&
     [ -f "$d/timeseries.csv" ]; then
    complete=yes
  fi
  # Status 0 when the run had already finished before the signal.
  pass=no
  if [ "$complete" = yes ] && { [ "$status" = 130 ] || [ "$status" = 0 ]; } &&
     [ "$(echo "$took < 2" | bc)" = 1 ]; then
    pass=yes && int_ok=$((int_ok + 1))
  fi
  echo "INT trial $t: $at, exit $status after $(printf %.2f "$took") s, files complete: $complete, pass: $pass"
done
echo "KILL then resume identical: $kill_ok/$trials; INT exit 130 within 2 s with complete files: $int_ok/$trials"
[ "$kill_ok" = "$trials" ] && [ "$int_ok" = "$trials" ]
