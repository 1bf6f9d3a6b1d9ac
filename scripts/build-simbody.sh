#!/usr/bin/env bash
# Builds Simbody 3.7 in Release from Debian's own source package and installs it into a cache
# outside the checkout, where CMakeLists.txt looks for it first.
#
# Why: Debian's libsimbody3.7 was built without NDEBUG, so Simbody's internal debug checks run
# on every integration step; the Release build of the same source (same Debian patches) gives
# the same numbers faster (figures in doc/performance.md).
#
# Idempotent: does nothing when the cache holds a finished build. The source comes through a
# deb-src line in a private apt configuration; the machine's own apt sources are not touched.
# Never fatal for the caller: on any failure it says so and the build uses Debian's package.
#
# GAITFORGE_SIMBODY=debian skips it; GAITFORGE_CACHE overrides the cache folder.
set -uo pipefail

cache="${GAITFORGE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/gaitforge}"
prefix="$cache/simbody-3.7-release"
stamp="$prefix/.complete"

if [ "${GAITFORGE_SIMBODY:-}" = "debian" ]; then
  echo "build-simbody: GAITFORGE_SIMBODY=debian, using Debian's package" >&2
  exit 0
fi
if [ -f "$stamp" ]; then
  echo "build-simbody: Release Simbody present in $prefix" >&2
  exit 0
fi

work="$cache/simbody-src"
rm -rf "$work" "$prefix"
mkdir -p "$work/apt/lists/partial" "$work/apt/cache/archives/partial" "$work/src"

fail() {
  echo "build-simbody: $1; the build falls back to Debian's Simbody package (log: $work/log)" >&2
  rm -rf "$prefix"
  exit 0
}

# Keep the machine's suite name (bookworm on Debian 12).
suite="$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")"
echo "deb-src http://deb.debian.org/debian $suite main" > "$work/apt/sources.list"
apt_opts=(-o Dir::Etc::SourceList="$work/apt/sources.list" -o Dir::Etc::SourceParts=/dev/null
          -o Dir::State::Lists="$work/apt/lists" -o Dir::Cache="$work/apt/cache"
          -o Debug::NoDropPrivs=true)

echo "build-simbody: fetching Debian's simbody source package" >&2
{
  apt-get "${apt_opts[@]}" update &&
  (cd "$work/src" && apt-get "${apt_opts[@]}" source --download-only simbody) &&
  (cd "$work/src" && dpkg-source -x simbody_*.dsc simbody)
} > "$work/log" 2>&1 || fail "could not fetch or unpack the source"

echo "build-simbody: building Release (about 6 minutes on 2 cores)" >&2
# Debian's patch 0001 needs the visualizer folder: point it at the one Debian's package
# installs, so the Release library finds Debian's simbody-visualizer.
arch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)"
{
  cmake -S "$work/src/simbody" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DBUILD_TESTING=OFF -DBUILD_EXAMPLES=OFF -DBUILD_VISUALIZER=OFF \
    -DSIMBODY_VISUALIZER_INSTALL_DIR="/usr/lib/$arch/simbody/libexec" \
    -DCMAKE_INSTALL_PREFIX="$prefix" &&
  cmake --build "$work/build" &&
  cmake --install "$work/build"
} >> "$work/log" 2>&1 || fail "the build failed"

touch "$stamp"
rm -rf "$work"
echo "build-simbody: installed in $prefix" >&2
