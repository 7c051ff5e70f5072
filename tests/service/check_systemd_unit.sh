#!/usr/bin/env bash
# check_systemd_unit.sh UNIT_FILE ONBOARD_BINARY MAX_EXPOSURE
# Verifies the unit as systemd would load it (with ExecStart pointed at the built binary,
# since verify checks that the program exists) and checks its security exposure.
set -u
unit=$1 binary=$2 max=$3
command -v systemd-analyze >/dev/null || { echo "systemd-analyze missing (install systemd)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
copy="$work/snbv-onboard.service"
sed "s|^ExecStart=/usr/bin/snbv_onboard|ExecStart=$binary|" "$unit" > "$copy"

out=$(cd "$work" && systemd-analyze verify "$copy" 2>&1)
if [ -n "$out" ]; then
  echo "systemd-analyze verify printed (treated as failure):"
  echo "$out"
  exit 1
fi
echo "verify: clean"

sec=$(systemd-analyze security --offline=true "$copy" 2>&1)
level=$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p' <<< "$sec")
if [ -z "$level" ]; then
  echo "could not read the exposure level:"; echo "$sec" | tail -5; exit 1
fi
echo "security exposure: $level (limit $max)"
awk -v l="$level" -v m="$max" 'BEGIN { exit !(l <= m) }' || { echo "exposure above the limit"; exit 1; }
