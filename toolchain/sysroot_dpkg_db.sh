#!/usr/bin/env bash
# sysroot_dpkg_db.sh ROOT
# mmdebstrap extract hook of make_sysroot.sh: records the packages just extracted into ROOT
# (--variant=extract unpacks them but, running no dpkg, leaves ROOT/var/lib/dpkg empty) in
# ROOT's own dpkg database, as `dpkg --unpack` would have: a status entry per package
# (installed), its file list, and its shlibs, symbols and md5sums control files. With it
# `dpkg-query --root=ROOT -S FILE` names the package of a file in the sysroot and
# dpkg-shlibdeps finds the symbols/shlibs files that turn a linked library into a Depends
# entry with the right version (toolchain/cmake/SnbvPackage.cmake). Its input are the .deb
# files mmdebstrap downloaded (ROOT/var/cache/apt/archives, still there at this hook).
#
# Why not let dpkg make it: dpkg would run the arm64 packages' maintainer scripts, which
# needs arm64 emulation through binfmt_misc (not available in every build container), or
# in mmdebstrap's chrootless mode runs them on the build host itself. The database format
# is dpkg's documented one (dpkg-query(1), deb-control(5)); the sysroot check in
# make_sysroot.sh reads it back with dpkg-query.
set -euo pipefail
root=$1
db="$root/var/lib/dpkg"
mkdir -p "$db/info"
echo 1 > "$db/info/format"  # info files named <package>:<arch> for Multi-Arch: same packages
status="$db/status.snbv-new"
: > "$status"
ctrl=$(mktemp -d)
trap 'rm -rf "$ctrl"' EXIT
count=0
for deb in "$root"/var/cache/apt/archives/*.deb; do
  [ -e "$deb" ] || { echo "sysroot_dpkg_db: no .deb files in $root/var/cache/apt/archives" >&2; exit 1; }
  pkg=$(dpkg-deb -f "$deb" Package)
  name=$pkg
  [ "$(dpkg-deb -f "$deb" Multi-Arch)" = same ] && name="$pkg:$(dpkg-deb -f "$deb" Architecture)"
  { echo "Package: $pkg"; echo "Status: install ok installed"; dpkg-deb -f "$deb" | grep -v '^Package:'; echo; } >> "$status"
  # The file list as dpkg writes it: "/." for the root, absolute paths, no trailing "/".
  dpkg-deb --fsys-tarfile "$deb" | tar -t | sed -e 's|^\.||' -e 's|/$||' -e 's|^$|/.|' > "$db/info/$name.list"
  rm -rf "${ctrl:?}"/*
  dpkg-deb -e "$deb" "$ctrl"
  for f in shlibs symbols md5sums; do
    if [ -f "$ctrl/$f" ]; then cp "$ctrl/$f" "$db/info/$name.$f"; fi
  done
  count=$((count + 1))
done
mv "$status" "$db/status"
echo "sysroot_dpkg_db: $count packages recorded in $db"
