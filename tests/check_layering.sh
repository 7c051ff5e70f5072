#!/usr/bin/env bash
# Layering rules of STYLE.md, checked over the source tree. Prints every violation and
# exits non-zero if there is one.
#  1. Only the config loader includes YAML.
#  2. Algorithm modules include no middleware (DDS, SocketCAN, systemd, YAML).
#  3. Public headers include no heavy third-party headers (OMPL, OpenCV): they stay
#     behind one interface, out of widely included headers.
#  4. Nobody includes another module's src/.
#  5. Dependency direction: every #include "snbv/..." follows the module graph of
#     docs/modules.md (GRAPH, the second argument, for tests of this script): a back edge
#     or an edge the graph does not have fails, and so does a cycle in the graph.
set -u
root=${1:?usage: check_layering.sh SOURCE_DIR [GRAPH]}
cd "$root" || exit 2
graph=${2:-docs/modules.md}
fail=0
report() { echo "layering: $1"; fail=1; }

# The files git knows when SOURCE_DIR is a checkout's top (a copy inside a build tree is not:
# git would answer for the checkout around it), else every source file below it.
if [ "$(git rev-parse --show-toplevel 2>/dev/null)" = "$(pwd -P)" ]; then
  sources=$(git ls-files -co --exclude-standard -- '*.hpp' '*.cpp' '*.h')
else
  sources=$(find . -path ./build -prune -o \( -name '*.[ch]pp' -o -name '*.h' \) -print | sed 's|^\./||')
fi

while IFS= read -r f; do
  [ -f "$f" ] || continue  # (an index entry deleted in the work tree)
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

# ---- 5. The module graph ----
declare -A owns deps closure header_module
modules=()
if [ ! -f "$graph" ]; then
  report "no module graph at $graph"
else
  # The ```modules block: "<module> <path>... : <dep>... | -".
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    left=${line%%:*}
    right=${line#*:}
    read -r -a words <<< "$left"
    name=${words[0]}
    modules+=("$name")
    owns[$name]="${words[*]:1}"
    deps[$name]=$(tr -d '-' <<< "$right" | xargs)
  done < <(awk '/^```modules/ {on = 1; next} /^```/ {on = 0} on' "$graph")
  [ ${#modules[@]} -gt 0 ] || report "no \`\`\`modules block in $graph"
fi
for m in "${modules[@]}"; do
  for d in ${deps[$m]}; do
    [ -n "${owns[$d]+x}" ] || report "$graph: $m may include '$d', which is no module of the graph"
  done
done
# Transitive closure of each module's dependencies (what it may include besides itself).
for m in "${modules[@]}"; do
  reach=" "
  todo=${deps[$m]}
  while [ -n "$todo" ]; do
    next=""
    for d in $todo; do
      case "$reach" in *" $d "*) continue ;; esac
      reach+="$d "
      next+=" ${deps[$d]:-}"
    done
    todo=$(xargs <<< "$next")
  done
  closure[$m]=$reach
  case "$reach" in *" $m "*) report "$graph: the graph has a cycle through $m (it reaches itself: $reach)" ;; esac
done
# The module owning a repository path, in REPLY (empty: none): the first line with a
# matching path. (A variable, not output: no subshell per file.)
moduleOf() {
  local path=$1 m p
  REPLY=""
  for m in "${modules[@]}"; do
    for p in ${owns[$m]}; do
      case "$p" in
        */) [[ "$path" == "$p"* ]] && { REPLY=$m; return; } ;;
        *) [ "$path" = "$p" ] && { REPLY=$m; return; } ;;
      esac
    done
  done
}
# Public headers by include path ("snbv/x/y.hpp") -> owning module.
while IFS= read -r f; do
  case "$f" in */include/snbv/*)
    moduleOf "$f"
    header_module["snbv/${f#*/include/snbv/}"]=$REPLY ;;
  esac
done <<< "$sources"
while IFS= read -r f; do
  [ -f "$f" ] || continue
  moduleOf "$f"
  from=$REPLY
  [ -n "$from" ] || continue  # tests/, tools/: outside the graph
  while IFS= read -r hit; do
    [ -n "$hit" ] || continue
    inc=${hit#*\"}
    inc=${inc%%\"*}
    to=${header_module[$inc]:-}
    [ -n "$to" ] || continue  # generated or not ours
    [ "$to" = "$from" ] && continue
    case "${closure[$from]:- }" in *" $to "*) continue ;; esac
    report "back edge: $from may not include $to ($graph): $f:${hit%%:*}: #include \"$inc\""
  done < <(grep -n '#include *"snbv/' "$f")
done <<< "$sources"

if [ "$fail" -ne 0 ]; then
  echo "layering: FAILED"
  exit 1
fi
echo "layering: ok ($(wc -l <<< "$sources") files checked)"
