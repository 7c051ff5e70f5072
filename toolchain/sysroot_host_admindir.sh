#!/usr/bin/env bash
# sysroot_host_admindir.sh SYSROOT OUT
# Writes OUT, a dpkg database (admindir) that describes the sysroot's packages at the paths
# the build host sees them under: the sysroot's own database (sysroot_dpkg_db.sh) with every
# file list prefixed by SYSROOT, its status and control files (shlibs, symbols) shared by
# symbolic links. The cross build's `cpack -G DEB` points dpkg-shlibdeps at it through
# DPKG_ADMINDIR (toolchain/cmake/SnbvPackage.cmake): dpkg-shlibdeps finds a linked library
# as a host path (SYSROOT/usr/lib/aarch64-linux-gnu/libyaml-cpp.so.0.7, through -l) and asks
# `dpkg-query --search` which package owns exactly that path; dpkg-query has no notion of a
# sysroot (--root only moves the database, not the paths searched), so the lists must carry it.
# Made anew on every packaging run, so a remade or moved sysroot is never described stale.
set -euo pipefail
sysroot=$(cd "$1" && pwd) out=$2
src="$sysroot/var/lib/dpkg"
[ -s "$src/status" ] && [ -f "$src/info/format" ] ||
  { echo "sysroot_host_admindir: $src holds no dpkg database (remake it: toolchain/make_sysroot.sh)" >&2; exit 1; }
rm -rf "$out"
mkdir -p "$out/info" "$out/updates" "$out/triggers"
for f in status arch; do [ -f "$src/$f" ] && ln -s "$src/$f" "$out/$f"; done
cp "$src/info/format" "$out/info/format"
for f in "$src"/info/*; do
  base=${f##*/}
  case "$base" in
    format) ;;
    *.list) sed "s|^/|$sysroot/|" "$f" > "$out/info/$base" ;;
    *) ln -s "$f" "$out/info/$base" ;;
  esac
done
