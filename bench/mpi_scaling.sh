#!/usr/bin/env bash
# `gaitforge run` on the trot, the same study and seed, as one process with 1 and 2 threads
# and as 2 MPI ranks of 1 thread each, REPEATS times in turn (so load on a shared machine
# falls on all three alike); prints each run's optimization wall time (best.json's
# wall_seconds) and the medians. The study is the thesis trot at a budget of EVALS
# evaluations (quick budget replaced), so the generations are the GA's 100.
#
#   bash bench/mpi_scaling.sh [EVALS] [REPEATS]      (default: 300 3)
set -euo pipefail
cd "$(dirname "$0")/.."
evals=${1:-300}
repeats=${2:-3}
bin=build/bin/gaitforge
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# (its hand-over and body files are named relative to the study's folder, so those paths are
# made absolute)
sed -e "s/^quick = 100 .*/quick = $evals/" -e "s|^start_file = \"|start_file = \"$PWD/studies/thesis/|" \
  -e "s|^body = \"|body = \"$PWD/studies/thesis/|" \
  studies/thesis/ch6_quadruped_trot.toml > "$work/trot.toml"
# Open MPI refuses root without these; one machine needs no network transport.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader

wall() { sed -n 's/.*"wall_seconds": *\([0-9.e+-]*\).*/\1/p' "$1/trot/ga/seed-1/best.json"; }
median() { sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

declare -A times
for r in $(seq "$repeats"); do
  for config in "1x1" "1x2" "2x1"; do
    out="$work/$config-$r"
    case $config in
      1x1) "$bin" run "$work/trot.toml" --out "$out" --seed 1 --budget quick --threads 1 2>/dev/null >/dev/null ;;
      1x2) "$bin" run "$work/trot.toml" --out "$out" --seed 1 --budget quick --threads 2 2>/dev/null >/dev/null ;;
      2x1) mpirun -np 2 "$bin" run "$work/trot.toml" --out "$out" --seed 1 --budget quick --threads 1 2>/dev/null >/dev/null ;;
    esac
    t=$(wall "$out")
    times[$config]+="$t "
    echo "repeat $r  $config (processes x threads)  $t s"
  done
done
for config in 1x1 1x2 2x1; do
  echo "median $config: $(echo ${times[$config]} | tr ' ' '\n' | median) s"
done
# The same numbers from every configuration, or the comparison means nothing.
for config in 1x2 2x1; do
  diff <(grep -v wall_seconds "$work/1x1-1/trot/ga/seed-1/best.json") \
       <(grep -v wall_seconds "$work/$config-1/trot/ga/seed-1/best.json") >/dev/null \
    && echo "best.json of $config identical to 1x1 (wall time aside)" \
    || echo "best.json of $config DIFFERS from 1x1"
done
