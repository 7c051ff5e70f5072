#!/usr/bin/env bash
# The whole test suite, from a fresh clone: installs what is missing, builds with
# warnings as errors and runs every test, builds the onboard-only configuration (no SIL)
# and checks it and its Debian package, builds and tests under ASan+UBSan, cross-builds the
# onboard-only configuration for aarch64 and runs its tests under qemu (and checks the arm64
# package), then builds the threaded tests (service, DDS, firmware bridge) under
# ThreadSanitizer and runs them.
#   toolchain/test.sh            all five stages (what .ci/run runs)
#   toolchain/test.sh --no-asan  ci and onboard only (quicker, for local iterations)
#   toolchain/test.sh STAGE...   only those stages: ci onboard asan aarch64 tsan
# Each stage prints its wall time at the end.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
all=(ci onboard asan aarch64 tsan)
if [ $# -eq 0 ]; then
  stages=("${all[@]}")
elif [ "$1" = "--no-asan" ]; then
  stages=(ci onboard)
else
  stages=("$@")
  for s in "${stages[@]}"; do
    [[ " ${all[*]} " == *" $s "* ]] || { echo "test.sh: unknown stage '$s' (stages: ${all[*]})" >&2; exit 2; }
  done
fi
wants() { [[ " ${stages[*]} " == *" $1 "* ]]; }

if wants aarch64; then toolchain/setup.sh --aarch64; else toolchain/setup.sh; fi
# ccache keyed on paths relative to the source tree, so fresh clones hit the cache.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
jobs=$(nproc)
timings=()
stage_start() { echo "== $1: $2"; stage_t0=$SECONDS; }
stage_end() {
  local t=$((SECONDS - stage_t0))
  timings+=("$1 $((t / 60))m$((t % 60))s")
  echo "== $1: done in $((t / 60))m$((t % 60))s (load $(cut -d' ' -f1-3 /proc/loadavg))"
}

build_and_test() {  # preset
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$jobs"
  ctest --preset "$1" -j "$jobs"
}

if wants ci; then
  stage_start ci "configure, build, test"
  build_and_test ci
  stage_end ci
fi

if wants onboard; then
  # What the vehicle gets (SNBV_BUILD_SIL=OFF): it configures and builds without the SIL
  # (same compile flags as ci, so ccache serves its objects: 1 min here), links
  # none of the SIL's libraries, and its package installs and verifies. Its module tests
  # are the ones ci just ran, on the same objects, so only these run again.
  stage_start onboard "configure, build, check the onboard-only build and its package"
  cmake --preset onboard >/dev/null
  cmake --build --preset onboard -j "$jobs"
  ctest --preset onboard -j "$jobs" -R '^(onboard_only_dependencies|package_install|systemd_unit)$|^(SnbvOnboard|Version)\.'
  stage_end onboard
fi

if wants asan; then
  stage_start asan "configure, build, test under AddressSanitizer + UndefinedBehaviorSanitizer"
  build_and_test asan
  stage_end asan
fi

if wants aarch64; then
  # The companion computer's build: the onboard-only configuration cross-built against an
  # arm64 Debian 12 sysroot (made once by make_sysroot.sh and cached outside the tree; it
  # holds no Embree, imgcodecs, GDAL or matplotlib, which make_sysroot.sh and the test
  # sysroot_without_sil check, so this build succeeding shows SNBV_BUILD_SIL=OFF needs
  # none of them). Every test runs under qemu-aarch64-static but the one the aarch64 test
  # preset excludes (and says why); package_install checks the arm64 package.
  stage_start aarch64 "sysroot, cross build, tests under qemu-aarch64-static, the arm64 package"
  toolchain/make_sysroot.sh
  cmake --preset aarch64 >/dev/null
  cmake --build --preset aarch64 -j "$jobs"
  log=build/aarch64/ctest-aarch64.log
  ctest --preset aarch64 -j "$jobs" 2>&1 | tee "$log"
  total=$(sed -n 's/.* tests failed out of \([0-9]*\)$/\1/p' "$log" | tail -1)
  skipped=$(grep -c '(Skipped)$' "$log" || true)
  excluded=$(( $(ctest --test-dir build/aarch64 -N | sed -n 's/^Total Tests: //p') - total ))
  echo "aarch64: $total tests run under qemu-aarch64-static ($skipped of them skipped themselves), $excluded excluded by the aarch64 test preset"
  cmake --build --preset aarch64 --target package
  debs=(build/aarch64/package/snbv-onboard_*_arm64.deb)
  [ -f "${debs[0]}" ] || { echo "aarch64: no arm64 package in build/aarch64/package" >&2; exit 1; }
  scratch=$(mktemp -d)
  dpkg-deb -x "${debs[0]}" "$scratch"
  kind=$(file -b "$scratch/usr/bin/snbv_onboard")
  rm -rf "$scratch"
  [[ "$kind" == *"ARM aarch64"* ]] || { echo "aarch64: the package's snbv_onboard is $kind" >&2; exit 1; }
  echo "aarch64: ${debs[0]}: snbv_onboard is $(cut -d, -f1-2 <<< "$kind")"
  echo "aarch64: Depends: $(dpkg-deb -f "${debs[0]}" Depends)"
  stage_end aarch64
fi

if wants tsan; then
  # ThreadSanitizer: only the test binaries whose code runs threads (service loops, DDS
  # listeners, the emulated CAN bus and link), and what they link (snbv_onboard, which
  # onboard_process_test starts, included). Their tests are selected by their GoogleTest
  # suite names, read from the binaries, so a new suite is run without editing this file.
  stage_start tsan "configure, build and test the threaded tests"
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
  stage_end tsan
fi
echo "== stages: ${timings[*]}"
