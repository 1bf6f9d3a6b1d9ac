#!/usr/bin/env bash
# Sets up (Debian packages), builds, and runs the default study, the thesis's two-link spring
# case study (section 2.4.3), at its quick budget. Results go to results/ch2_two_link/.
# Extra arguments go to `gaitforge run`, e.g. `--budget full` or `--seed 2`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target gaitforge
build/bin/gaitforge run studies/thesis/ch2_two_link.toml --out results/ch2_two_link \
  --budget quick "$@"
