#!/usr/bin/env bash
# The whole test suite, from a fresh clone: installs what is missing, builds with
# warnings as errors, runs every test, then does the same under ASan+UBSan.
#   toolchain/test.sh            both builds
#   toolchain/test.sh --no-asan  the main build only (quicker, for local iterations)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
asan=1
[ "${1:-}" = "--no-asan" ] && asan=0

toolchain/setup.sh
# ccache keyed on paths relative to the source tree, so fresh clones hit the cache.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
jobs=$(nproc)

presets=(ci)
[ "$asan" -eq 1 ] && presets+=(asan)
for preset in "${presets[@]}"; do
  echo "== $preset: configure, build, test"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
done
