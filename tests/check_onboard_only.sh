#!/usr/bin/env bash
# check_onboard_only.sh BUILD_DIR
# In a SNBV_BUILD_SIL=OFF build: CMake never looked for the SIL's libraries (Embree,
# OpenCV imgcodecs, a python3 with matplotlib), nothing compiles sim_hil/, and no built
# binary links libembree, libopencv_imgcodecs or GDAL.
set -euo pipefail
build=$1
fail() { echo "FAIL: $*"; exit 1; }
if grep -Eiq '^(embree_DIR|SNBV_OPENCV_IMGCODECS|SNBV_OPENCV_INCLUDE|SNBV_PLOT_PYTHON)[:=]' "$build/CMakeCache.txt"; then
  grep -Ei '^(embree_DIR|SNBV_OPENCV_IMGCODECS|SNBV_OPENCV_INCLUDE|SNBV_PLOT_PYTHON)[:=]' "$build/CMakeCache.txt"
  fail "the onboard-only configure looked up SIL libraries"
fi
if grep -q 'sim_hil/' "$build/build.ninja"; then fail "build.ninja compiles something of sim_hil/"; fi
count=0
while IFS= read -r -d '' f; do
  head -c 4 "$f" | grep -q $'\x7fELF' || continue
  count=$((count + 1))
  if readelf -d "$f" 2>/dev/null | grep -Eq 'NEEDED.*(libembree|libopencv_imgcodecs|libgdal)'; then
    fail "$f links a SIL library: $(readelf -d "$f" | grep -E 'libembree|imgcodecs|gdal')"
  fi
done < <(find "$build" -type f -perm -u+x -not -path '*/CMakeFiles/*' -print0)
for exe in onboard/app/snbv_onboard firmware_bridge/snbv_candump; do
  [ -x "$build/$exe" ] || fail "$exe not built"
done
[ "$count" -gt 2 ] || fail "only $count binaries found"
echo "onboard-only: $count binaries, none links Embree, imgcodecs or GDAL; no SIL lookups in the cache"
