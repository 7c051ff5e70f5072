#!/usr/bin/env bash
# Layering rules of STYLE.md, checked over the source tree. Prints every violation and
# exits non-zero if there is one.
#  1. Only the config loader includes YAML.
#  2. Algorithm modules include no middleware (DDS, SocketCAN, systemd, YAML).
#  3. Public headers include no heavy third-party headers (OMPL, OpenCV): they stay
#     behind one interface, out of widely included headers.
#  4. Nobody includes another module's src/.
set -u
root=${1:?usage: check_layering.sh SOURCE_DIR}
cd "$root" || exit 2
fail=0
report() { echo "layering: $1"; fail=1; }

sources=$(git ls-files -co --exclude-standard -- '*.hpp' '*.cpp' '*.h' 2>/dev/null || find . -name '*.[ch]pp')

while IFS= read -r f; do
  [ -n "$f" ] || continue
  case "$f" in onboard/config/src/loader.cpp) ;; *)
    if grep -n '#include *[<"]yaml-cpp/' "$f" >/dev/null; then
      report "YAML outside the loader: $f: $(grep -n '#include *[<"]yaml-cpp/' "$f" | head -1)"
    fi ;;
  esac
  case "$f" in onboard/common/*|onboard/config/include/*|onboard/perception/*|onboard/mapping/*|onboard/planning/*)
    if grep -nE '#include *[<"](dds/|linux/can|systemd/|yaml-cpp/)' "$f" >/dev/null; then
      report "middleware in an algorithm module: $f: $(grep -nE '#include *[<"](dds/|linux/can|systemd/|yaml-cpp/)' "$f" | head -1)"
    fi ;;
  esac
  case "$f" in */include/*)
    if grep -nE '#include *[<"](ompl/|opencv2/)' "$f" >/dev/null; then
      report "heavy header in a public header: $f: $(grep -nE '#include *[<"](ompl/|opencv2/)' "$f" | head -1)"
    fi ;;
  esac
  if grep -nE '#include *"[^"]*src/' "$f" >/dev/null; then
    report "include of a module's src/: $f: $(grep -nE '#include *"[^"]*src/' "$f" | head -1)"
  fi
done <<< "$sources"

if [ "$fail" -ne 0 ]; then
  echo "layering: FAILED"
  exit 1
fi
echo "layering: ok ($(wc -l <<< "$sources") files checked)"
