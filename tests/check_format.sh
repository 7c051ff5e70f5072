#!/usr/bin/env bash
# Every C++ source the repository holds is formatted with its .clang-format (issue 20): prints
# each file clang-format would change, with the first lines of the change, and fails if there
# is one. Uses Debian 12's clang-format 14 (toolchain/debian-packages.txt); other major versions
# format some constructs differently, so they are refused rather than trusted.
#   check_format.sh SOURCE_DIR [FILE ...]   (FILEs: check only those, relative to SOURCE_DIR)
set -u
root=${1:?usage: check_format.sh SOURCE_DIR [FILE ...]}
shift
cd "$root" || exit 2
fmt=$(command -v clang-format-14 || command -v clang-format) ||
  { echo "format: no clang-format (apt-get install clang-format)"; exit 2; }
version=$("$fmt" --version)
case "$version" in *"version 14."*) ;; *) echo "format: $fmt is not clang-format 14: $version"; exit 2 ;; esac

if [ $# -gt 0 ]; then
  files=$(printf '%s\n' "$@")
elif [ "$(git rev-parse --show-toplevel 2>/dev/null)" = "$(pwd -P)" ]; then
  files=$(git ls-files -co --exclude-standard -- '*.hpp' '*.cpp' '*.h')
else
  files=$(find . -path ./build -prune -o \( -name '*.[ch]pp' -o -name '*.h' \) -print | sed 's|^\./||')
fi

bad=0 checked=0
while IFS= read -r f; do
  [ -f "$f" ] || continue
  checked=$((checked + 1))
  if ! "$fmt" --style=file --dry-run -Werror "$f" >/dev/null 2>&1; then
    bad=$((bad + 1))
    echo "format: $f is not formatted; the change clang-format makes begins:"
    diff <("$fmt" --style=file "$f") "$f" | head -8 | sed 's/^/    /'
  fi
done <<< "$files"
if [ "$bad" -gt 0 ]; then
  echo "format: $bad of $checked files not formatted (run: clang-format -i FILE)"
  exit 1
fi
echo "format: $checked files formatted as .clang-format says ($version)"
