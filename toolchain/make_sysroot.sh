#!/usr/bin/env bash
# make_sysroot.sh [DIR]
# Makes (once) an arm64 Debian 12 sysroot for the aarch64 cross build: the packages of
# toolchain/sysroot-arm64-packages.txt and their dependencies, unpacked by mmdebstrap
# (--variant=extract: no maintainer scripts, so no emulation is needed to make it), from
# the same Debian archive the host's apt uses, and recorded in the sysroot's dpkg database
# (sysroot_dpkg_db.sh, run as mmdebstrap's extract hook): the arm64 package's Depends come
# from it (dpkg-shlibdeps, toolchain/cmake/SnbvPackage.cmake). Debian's arm64 -dev packages of OMPL,
# yaml-cpp and OpenCV are not co-installable with the host's amd64 ones, hence a sysroot
# and not multiarch.
#
# Idempotent and cached: DIR (default $SNBV_SYSROOT, else ~/.cache/snbv/sysroot-arm64-bookworm,
# outside the work tree so that fresh clones reuse it) holds a stamp with the hash of the
# package list and the scripts that make it; when it matches, the script only says so. A
# change makes it anew. Either way the result is checked (tests/packaging/check_sysroot.sh:
# the onboard libraries and their dpkg records are there, none of the SIL's libraries is).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
dir=${1:-${SNBV_SYSROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/snbv/sysroot-arm64-bookworm}}
list="$here/sysroot-arm64-packages.txt"
mapfile -t pkgs < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' "$list" | grep -v '^$')
check="$here/../tests/packaging/check_sysroot.sh"
# The stamp covers the package list and the recipe: changing either makes it anew.
hash=$( (printf '%s\n' "${pkgs[@]}"; cat "${BASH_SOURCE[0]}" "$here/sysroot_dpkg_db.sh") | sha256sum | cut -c1-16)
stamp="$dir/.snbv-sysroot"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$hash" ]; then
  echo "sysroot: $dir is current (${#pkgs[@]} packages listed, recipe $hash)"
  "$check" "$dir"
  exit 0
fi
command -v mmdebstrap >/dev/null || { echo "sysroot: mmdebstrap missing (toolchain/setup.sh --aarch64 installs it)" >&2; exit 1; }
# The host's own apt sources (deb822 or one-line), so no archive is named here.
sources=""
for f in /etc/apt/sources.list.d/debian.sources /etc/apt/sources.list; do
  [ -s "$f" ] && { sources=$f; break; }
done
[ -n "$sources" ] || { echo "sysroot: no apt sources file found on this host" >&2; exit 1; }
echo "sysroot: making $dir (arm64 bookworm, ${#pkgs[@]} packages + dependencies; a few minutes)"
tmp="$dir.tmp.$$"
rm -rf "$tmp"
mkdir -p "$(dirname "$dir")"
trap 'rm -rf "$tmp"' EXIT
mmdebstrap --quiet --variant=extract --architectures=arm64 \
  --include="$(IFS=,; echo "${pkgs[*]}")" --extract-hook="$here/sysroot_dpkg_db.sh" \
  bookworm "$tmp" - < "$sources"
# Absolute symbolic links (e.g. lib -> /usr/lib) would point into the host: make them
# relative to the sysroot so the cross linker and qemu's -L resolve them inside it.
while IFS= read -r -d '' link; do
  target=$(readlink "$link")
  case "$target" in
    /*) ln -sfn "$(realpath -m --relative-to="$(dirname "$link")" "$tmp$target")" "$link" ;;
  esac
done < <(find "$tmp" -type l -print0)
# qemu-user's -L looks every absolute path up in the sysroot first: the /dev and /tmp
# mmdebstrap made would stand in for the host's (a ptmx without its devpts, so no pty
# opens; a /dev/shm on disk). A sysroot needs neither.
rm -rf "$tmp/dev" "$tmp/tmp"
# What the packages' maintainer scripts would have done and the linker needs: the
# update-alternatives links of the reference BLAS/LAPACK (libopencv_core links them).
for alt in blas/libblas.so.3 lapack/liblapack.so.3; do
  libdir="$tmp/usr/lib/aarch64-linux-gnu"
  if [ -e "$libdir/$alt" ] && [ ! -e "$libdir/$(basename "$alt")" ]; then
    ln -s "$alt" "$libdir/$(basename "$alt")"
  fi
done
"$check" "$tmp"
echo "$hash" > "$tmp/.snbv-sysroot"
rm -rf "$dir"
mv "$tmp" "$dir"
trap - EXIT
echo "sysroot: $dir ready ($(du -sh "$dir" | cut -f1))"
