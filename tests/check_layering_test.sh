#!/usr/bin/env bash
# check_layering_test.sh SOURCE_DIR WORK_DIR
# The layering check (check_layering.sh) passes on a copy of the tree, and fails on the same
# copy once a back edge is injected (msgs including perception, the cycle issue 20 removed)
# and once the module graph itself has a cycle.
set -u
src=${1:?usage: check_layering_test.sh SOURCE_DIR WORK_DIR}
work=${2:?usage: check_layering_test.sh SOURCE_DIR WORK_DIR}
check="$src/tests/check_layering.sh"
rm -rf "$work"
mkdir -p "$work/tree"
(cd "$src" && { git ls-files -co --exclude-standard -- '*.hpp' '*.cpp' '*.h' docs/modules.md 2>/dev/null ||
                find . -path ./build -prune -o \( -name '*.[ch]pp' -o -path ./docs/modules.md \) -print; } |
   while IFS= read -r f; do [ -f "$f" ] && echo "$f"; done | tar -cf - -T -) | tar -xf - -C "$work/tree"
fail() { echo "FAIL: $*"; exit 1; }

out=$("$check" "$work/tree" 2>&1) || fail "the copied tree does not pass: $out"
echo "tree: ${out##*$'\n'}"

frames="$work/tree/onboard/msgs/include/snbv/msgs/frames.hpp"
[ -f "$frames" ] || fail "no $frames to inject into"
sed -i '0,/#include "snbv\/msgs\/coco.hpp"/s//#include "snbv\/msgs\/coco.hpp"\n#include "snbv\/perception\/config.hpp"/' "$frames"
grep -q 'snbv/perception/config.hpp' "$frames" || fail "injection into $frames did not take"
if out=$("$check" "$work/tree" 2>&1); then fail "a back edge msgs -> perception passed: $out"; fi
grep -q "back edge: msgs may not include perception" <<< "$out" || fail "the failure does not name the back edge: $out"
echo "injected back edge: $(grep 'back edge' <<< "$out" | head -1)"
sed -i '/snbv\/perception\/config.hpp/d' "$frames"

graph="$work/tree/docs/modules.md"
sed -i 's|^common\( *onboard/common/ *\): -|common\1: service|' "$graph"
grep -q '^common .*: service' "$graph" || fail "injection into $graph did not take"
if out=$("$check" "$work/tree" 2>&1); then fail "a cyclic graph passed: $out"; fi
grep -q "the graph has a cycle through common" <<< "$out" || fail "the failure does not name the cycle: $out"
echo "injected cycle: $(grep 'cycle' <<< "$out" | head -1)"
rm -rf "$work"
echo "layering check: ok"
