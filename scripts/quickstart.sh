#!/usr/bin/env bash
# Sets up (Debian packages), builds, and runs the default study: the thesis's quadruped trot
# (section 6.2.3) with the GA, CMA-ES and two NLopt algorithms side by side, 5 seeds each, at
# the quick budget (studies/compare/quadruped_trot.toml). Prints the comparison's summary;
# results go to results/compare_quadruped_trot/. Extra arguments go to `gaitforge compare`,
# e.g. `--budget full` or `--jobs 1`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target gaitforge
build/bin/gaitforge compare studies/compare/quadruped_trot.toml \
  --out results/compare_quadruped_trot --budget quick "$@"
# The page of the comparison (doc/results-page.md), with the stored flagship trot beside it as
# the full-budget reference: its path is printed last.
build/bin/gaitforge report results/compare_quadruped_trot \
  --reference tests/data/reference/flagship_trot
