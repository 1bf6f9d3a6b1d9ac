#!/usr/bin/env bash
# Installs gaitforge's build dependencies from Debian 12 packages.
# Idempotent: apt-get runs only when a package is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libsimbody-dev          # physics: MobilizedBody trees, Motion, compliant contact
  libeigen3-dev           # linear algebra (CMA-ES)
  libnlopt-cxx-dev        # NLopt's derivative-free optimizers
  libsundials-dev         # CVODE integrator
  libtomlplusplus-dev     # study files (TOML) with line/column in errors
  libcli11-dev            # command line
  libfmt-dev              # formatting
  nlohmann-json3-dev      # best.json
  liburdfdom-dev          # URDF robots (model/urdf_body.h)
  libgtest-dev googletest # tests
  gnuplot-nox fonts-dejavu-core libpng-dev  # gaitforge plot; the plot tests decode its PNGs
  xvfb libgl1-mesa-dri    # the replay test runs Simbody's visualizer on a virtual display
  libjs-three             # gaitforge report embeds three.js in its page (report/results_page.h)
  chromium                # the results page's tests open it headless
  libopenmpi-dev openmpi-bin  # optional MPI build: mpirun -np N gaitforge run|compare
  liblapack-dev libblas-dev dpkg-dev xz-utils  # scripts/build-simbody.sh (Release Simbody)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all dependencies present" >&2
fi

# A Release build of Simbody from Debian's source package, cached outside the checkout
# (about 10 minutes once; never fatal: without it the build uses Debian's package).
bash "$(dirname "$0")/build-simbody.sh"
