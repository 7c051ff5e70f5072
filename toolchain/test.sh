#!/usr/bin/env bash
# The whole test suite, from a fresh clone: installs what is missing, builds with
# warnings as errors and runs every test, builds the onboard-only configuration (no SIL)
# and checks it and its Debian package, then builds and tests under ASan+UBSan, then
# builds the threaded tests (service, DDS, firmware bridge) under ThreadSanitizer and runs them.
#   toolchain/test.sh            all four builds
#   toolchain/test.sh --no-asan  the main and onboard-only builds (quicker, for local iterations)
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
  if [ "$preset" = ci ]; then
    # What the vehicle gets (SNBV_BUILD_SIL=OFF): it configures and builds without the SIL
    # (same compile flags as ci, so ccache serves its objects: 1 min here), links
    # none of the SIL's libraries, and its package installs and verifies. Its module tests
    # are the ones ci just ran, on the same objects, so only these run again.
    echo "== onboard: configure, build, check the onboard-only build and its package"
    cmake --preset onboard >/dev/null
    cmake --build --preset onboard -j "$jobs"
    ctest --preset onboard -j "$jobs" -R '^(onboard_only_dependencies|package_install|systemd_unit)$|^(SnbvOnboard|Version)\.'
  fi
done
[ "$asan" -eq 1 ] || exit 0

# ThreadSanitizer: only the test binaries whose code runs threads (service loops, DDS
# listeners, the emulated CAN bus and link), and what they link (snbv_onboard, which
# onboard_process_test starts, included). Their tests are selected by their GoogleTest
# suite names, read from the binaries, so a new suite is run without editing this file.
echo "== tsan: configure, build and test the threaded tests"
tsan_tests=(service/service_test service/service_sil_test service/onboard_process_test dds/dds_test
            firmware_bridge/firmware_bridge_test firmware_bridge/sim_autopilot_test firmware_bridge/candump_test
            service/reliability_test sim_hil/world_restart_test)
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j "$jobs" --target "${tsan_tests[@]##*/}"
suites=()
for t in "${tsan_tests[@]}"; do
  while IFS= read -r line; do
    if [[ "$line" =~ ^([A-Za-z0-9_]+)\.$ ]]; then suites+=("${BASH_REMATCH[1]}"); fi
  done < <(TSAN_OPTIONS=report_bugs=0 "build/tsan/tests/$t" --gtest_list_tests)
done
regex="^($(IFS='|'; echo "${suites[*]}"))\\."
ctest --preset tsan -j "$jobs" -R "$regex"
