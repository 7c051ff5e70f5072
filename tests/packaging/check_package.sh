#!/usr/bin/env bash
# check_package.sh BUILD_DIR WORK_DIR VERSION DEB_ARCH [SYSROOT EMULATOR...]
# Builds the Debian package from BUILD_DIR (cpack, as `--target package` does, into
# WORK_DIR), unpacks it into a scratch root with dpkg-deb -x, and checks: the file name,
# the files and their modes, that the binaries are DEB_ARCH's (as `file` reads them), the
# conffiles, that Depends names the package of every shared library the binaries need, that
# the installed binaries run (--version, --check on the installed configs), and
# `systemd-analyze verify` of the installed unit (any output fails). Without systemd-analyze
# that last check is skipped: exit 77 after the others pass.
# A cross build passes its SYSROOT and EMULATOR (qemu-aarch64-static -L SYSROOT): the
# binaries' libraries are then resolved by the sysroot's own dynamic loader (run by the
# emulator) and their packages looked up in the sysroot's dpkg database, and the installed
# binaries run under the emulator.
set -euo pipefail
build=$1 work=$2 version=$3 arch=$4
sysroot=${5:-}
runner=("${@:6}")
fail() { echo "FAIL: $*"; exit 1; }
for tool in cpack dpkg-deb dpkg-shlibdeps dpkg-query readelf file; do
  command -v "$tool" >/dev/null || fail "$tool missing (toolchain/setup.sh installs it)"
done
if [ -n "$sysroot" ]; then
  [ ${#runner[@]} -gt 0 ] || fail "a cross build's check needs the emulator after the sysroot"
else
  command -v ldd >/dev/null || fail "ldd missing"
fi
case "$arch" in
  amd64) magic='ELF 64-bit LSB .*x86-64' ;;
  arm64) magic='ELF 64-bit LSB .*ARM aarch64' ;;
  *) fail "no ELF signature known for Debian architecture $arch" ;;
esac
rm -rf "$work" && mkdir -p "$work"

# 1. Build the package (stripped binaries, Depends from dpkg-shlibdeps).
(cd "$build" && cpack --config CPackConfig.cmake -B "$work/out") > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
deb="$work/out/snbv-onboard_${version}_${arch}.deb"
[ -f "$deb" ] || { ls "$work/out"; fail "expected $(basename "$deb")"; }
echo "package: $(basename "$deb") ($(stat -c %s "$deb") bytes)"

# 2. Files and modes, unpacked into a scratch root.
root="$work/root"
dpkg-deb -x "$deb" "$root"
expect_file() {  # path mode
  [ -f "$root$1" ] || fail "missing $1"
  [ "$(stat -c %a "$root$1")" = "$2" ] || fail "$1 has mode $(stat -c %a "$root$1"), want $2"
}
expect_file /usr/bin/snbv_onboard 755
expect_file /usr/bin/snbv_candump 755
expect_file /etc/snbv/onboard.yaml 644
expect_file /etc/snbv/planner.yaml 644
expect_file /etc/default/snbv-onboard 644
expect_file /usr/lib/systemd/system/snbv-onboard.service 644
expect_file /usr/lib/systemd/network/80-snbv-can0.network 644
for doc in README.md systemd.md service.md firmware_bridge.md; do expect_file /usr/share/doc/snbv-onboard/$doc 644; done
count=$(find "$root" -type f | wc -l)
[ "$count" -eq 11 ] || { (cd "$root" && find . -type f); fail "$count files, want 11 (a new file? list it here)"; }
for bin in snbv_onboard snbv_candump; do
  if readelf -S "$root/usr/bin/$bin" | grep -q '\.debug_info'; then fail "$bin not stripped"; fi
  kind=$(file -b "$root/usr/bin/$bin")
  grep -Eq "$magic" <<< "$kind" || fail "$bin is not a $arch binary: $kind"
done
echo "files: $count, modes ok, binaries stripped; snbv_onboard: $(file -b "$root/usr/bin/snbv_onboard" | cut -d, -f1-2)"

# 3. Control: conffiles, maintainer scripts, Depends.
ctrl="$work/control"
dpkg-deb -e "$deb" "$ctrl"
want_conffiles=$'/etc/snbv/onboard.yaml\n/etc/snbv/planner.yaml\n/etc/default/snbv-onboard'
[ "$(cat "$ctrl/conffiles")" = "$want_conffiles" ] || { cat "$ctrl/conffiles"; fail "conffiles"; }
for s in postinst prerm postrm; do [ -x "$ctrl/$s" ] || fail "no executable $s"; done
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
depend_names=$(tr ',' '\n' <<< "$depends" | awk '{ print $1 }')  # one package name per line
# Every shared library the binaries need must come from a package named in Depends. The
# libraries are found by the target's dynamic loader (ldd on the host; in a cross build the
# sysroot's ld.so --list under the emulator, which prints paths inside the sysroot), their
# packages in the dpkg database (the host's, or the sysroot's: dpkg-query --root).
dpkg_root=()
[ -n "$sysroot" ] && dpkg_root=(--root="$sysroot")
list_libraries() {  # binary
  if [ -z "$sysroot" ]; then ldd "$1"; return; fi
  local interp
  interp=$(readelf -l "$1" | sed -n 's/.*Requesting program interpreter: \(.*\)\]/\1/p')
  [ -n "$interp" ] || fail "$1 names no program interpreter"
  "${runner[@]}" "$sysroot$interp" --list "$1"
}
owner() {  # path (inside the sysroot, if any): the package that ships it, or its target
  local pkg real
  pkg=$(dpkg-query "${dpkg_root[@]}" -S "$1" 2>/dev/null | head -1 | cut -d: -f1) || true
  if [ -z "$pkg" ]; then
    real=$(readlink -f "$sysroot$1")
    pkg=$(dpkg-query "${dpkg_root[@]}" -S "${real#"$sysroot"}" 2>/dev/null | head -1 | cut -d: -f1) || true
  fi
  echo "$pkg"
}
checked=0
for bin in snbv_onboard snbv_candump; do
  needed=$(readelf -d "$root/usr/bin/$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
  [ -n "$needed" ] || fail "$bin needs no shared library at all?"
  resolved=$(list_libraries "$root/usr/bin/$bin")
  for soname in $needed; do
    path=$(awk -v s="$soname" '$1 == s && $2 == "=>" { print $3; exit }' <<< "$resolved")
    [ -n "$path" ] && [ "$path" != "not" ] || fail "$bin needs $soname, which the loader does not find"
    pkg=$(owner "$path")
    [ -n "$pkg" ] || fail "no package owns $path ($soname)"
    grep -Fxq "$pkg" <<< "$depend_names" || fail "$bin needs $soname from $pkg, not in Depends"
    checked=$((checked + 1))
  done
done
for never in embree opencv-imgcodecs gdal; do
  if grep -q "$never" <<< "$depends"; then fail "Depends names $never (SIL only)"; fi
done
echo "Depends: covers the $checked NEEDED libraries of both binaries, no SIL library"

# 4. The installed binaries run, and the installed configs are valid.
"${runner[@]}" "$root/usr/bin/snbv_onboard" --version | grep -Eq "^snbv_onboard $version \(git " || fail "snbv_onboard --version"
"${runner[@]}" "$root/usr/bin/snbv_candump" --version | grep -Eq "^snbv_candump $version \(git " || fail "snbv_candump --version"
"${runner[@]}" "$root/usr/bin/snbv_onboard" --check --config "$root/etc/snbv/onboard.yaml" --planner "$root/etc/snbv/planner.yaml" ||
  fail "installed configuration invalid"

# 5. The installed unit, as systemd loads it from that root.
unit=/usr/lib/systemd/system/snbv-onboard.service
grep -q '^ExecStart=/usr/bin/snbv_onboard ' "$root$unit" || fail "ExecStart does not run /usr/bin/snbv_onboard"
grep -q '^RestartPreventExitStatus=2$' "$root$unit" || fail "no RestartPreventExitStatus=2"
grep -q '^EnvironmentFile=-/etc/default/snbv-onboard$' "$root$unit" || fail "no EnvironmentFile=-/etc/default/snbv-onboard"
if ! command -v systemd-analyze >/dev/null; then
  echo "systemd-analyze verify: skipped (systemd-analyze not installed; Debian package systemd)"
  exit 77
fi
# verify checks that ExecStart's program exists, so point it at the installed binary (the
# scratch root has no systemd of its own for --root= to load the unit against).
mkdir -p "$work/unit"
sed "s|^ExecStart=/usr/bin/snbv_onboard |ExecStart=$root/usr/bin/snbv_onboard |" "$root$unit" > "$work/unit/snbv-onboard.service"
out=$(cd "$work/unit" && systemd-analyze verify "$work/unit/snbv-onboard.service" 2>&1) ||
  { echo "$out"; fail "systemd-analyze verify exited non-zero"; }
[ -z "$out" ] || { echo "$out"; fail "systemd-analyze verify printed the above"; }
echo "systemd-analyze verify of the installed unit: clean"
echo "package ok"
