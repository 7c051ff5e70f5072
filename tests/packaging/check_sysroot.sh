#!/usr/bin/env bash
# check_sysroot.sh SYSROOT
# The aarch64 sysroot (toolchain/make_sysroot.sh) holds what the onboard-only build
# (SNBV_BUILD_SIL=OFF) needs and nothing of the SIL: the cross build that succeeds against it
# is the proof that the onboard build needs neither Embree nor OpenCV imgcodecs (nor GDAL,
# which imgcodecs pulls in, nor matplotlib). Checked twice: by package (the sysroot's dpkg
# database, sysroot_dpkg_db.sh) and by file (a library copied in by hand would show).
# It also checks that the database is there (and no /dev, /tmp or /proc, see below) and answers for the onboard libraries, which
# the arm64 package's Depends are computed from.
set -euo pipefail
root=$1
fail() { echo "FAIL: $*"; exit 1; }
[ -d "$root/usr/lib/aarch64-linux-gnu" ] || fail "$root is no arm64 sysroot"
q() { dpkg-query --root="$root" "$@"; }
pkgs=$(q -W -f '${Package} ${db:Status-Status}\n') || fail "no dpkg database in $root (remake it: toolchain/make_sysroot.sh)"
count=$(awk '$2 == "installed"' <<< "$pkgs" | wc -l)
[ "$count" -gt 20 ] || fail "the dpkg database of $root records $count installed packages"
# The onboard build's libraries, found by file and owned by their package.
for lib in libyaml-cpp.so libompl.so libddsc.so libopencv_core.so libopencv_imgproc.so libsystemd.so libgtest.a; do
  path=$(cd "$root" && find usr/lib/aarch64-linux-gnu lib/aarch64-linux-gnu -maxdepth 1 -name "$lib" 2>/dev/null | head -1)
  [ -n "$path" ] || fail "$lib missing from $root"
  owner=$(q -S "/$path" 2>/dev/null | cut -d: -f1) || fail "no package in the database owns /$path"
  [ -n "$owner" ] || fail "no package in the database owns /$path"
done
# None of the SIL's libraries, neither as a package nor as a file.
sil='^(libembree|embree|libopencv-imgcodecs|libopencv-dev$|libgdal|python3-matplotlib)'
if grep -E "$sil" <<< "$pkgs"; then fail "the sysroot holds the SIL packages above"; fi
found=$(cd "$root" && find . \( -name 'libembree*' -o -name 'libopencv_imgcodecs*' -o -name 'libgdal*' \
          -o -path '*/dist-packages/matplotlib' \) -print | head -5)
[ -z "$found" ] || { echo "$found"; fail "the sysroot holds the SIL files above"; }
# qemu-user (-L) would take these for the host's: a sysroot must not have them.
for shadow in dev tmp proc; do
  [ ! -e "$root/$shadow" ] || fail "$root/$shadow exists: under qemu-aarch64-static -L it would stand in for the host's /$shadow"
done
echo "sysroot: $count packages recorded, the onboard libraries owned by theirs; no Embree, imgcodecs, GDAL or matplotlib"
