#!/usr/bin/env bash
# check_cmake_floor.sh SOURCE_DIR
# The CMake floor is 3.22 (Ubuntu 22.04, JetPack 6). cmake_minimum_required(VERSION 3.22)
# sets every policy to 3.22's behaviour, so the build already runs with that version's
# rules; a newer CMake still accepts newer commands, though, so this scans our CMake code
# (CMakeLists.txt, toolchain/cmake, *.cmake) and CMakePresets.json for what came after
# 3.22 (each entry names the version that brought it, from the CMake release notes).
set -euo pipefail
src=$1
fail=0
files=$(cd "$src" && find . \( -name build -o -name .git \) -prune -o \( -name CMakeLists.txt -o -name '*.cmake' \) -print | sort)

check() {  # regex version what
  local hits
  hits=$(cd "$src" && grep -HnE -- "$1" $files | grep -v '^\./tests/check_cmake_floor\.sh' || true)
  if [ -n "$hits" ]; then
    echo "CMake $2 ($3), above the 3.22 floor:"; echo "$hits"; fail=1
  fi
}
check 'FILE_SET'                                  3.23 'target_sources FILE_SET'
check '\$<LINK_(LIBRARY|GROUP):'                  3.24 'link features'
check 'find_package\([^)]*\bGLOBAL\b'             3.24 'find_package GLOBAL'
check 'COMPILE_WARNING_AS_ERROR'                  3.24 'COMPILE_WARNING_AS_ERROR'
check 'REGISTRY_VIEW|FIND_PACKAGE_ARGS'           3.24 'find_* REGISTRY_VIEW, FetchContent FIND_PACKAGE_ARGS'
check '\$<PATH(_EQUAL)?:'                         3.24 '$<PATH:> generator expression'
check '^\s*(block|endblock)\s*\('                 3.25 'block()'
check 'return\s*\(\s*PROPAGATE'                   3.25 'return(PROPAGATE)'
check 'add_subdirectory\([^)]*\bSYSTEM\b'         3.25 'add_subdirectory SYSTEM'
check 'PROPERTIES[^)]*\bSYSTEM\b'                 3.25 'SYSTEM target property'
check '\bVALIDATOR\b'                             3.25 'find_* VALIDATOR'
check 'SOURCE_FROM_(CONTENT|VAR|FILE)'            3.25 'try_compile signatures'
check '-E env --modify'                           3.25 'cmake -E env --modify'
check '\$<BUILD_LOCAL_INTERFACE:'                 3.26 '$<BUILD_LOCAL_INTERFACE:>'
check 'copy_directory_if_different'               3.26 'cmake -E copy_directory_if_different'
check '\$<(LIST|COMPILE_ONLY):'                   3.27 '$<LIST:>, $<COMPILE_ONLY:>'
check 'DEPENDS_EXPLICIT_ONLY'                     3.27 'add_custom_command DEPENDS_EXPLICIT_ONLY'
check 'cmake_language\s*\(\s*EXIT'                3.29 'cmake_language(EXIT)'
check 'LINKER_TYPE'                               3.29 'LINKER_TYPE'
check 'cmake_minimum_required\s*\(\s*VERSION\s+3\.(2[3-9]|[3-9][0-9])' 3.23+ 'a higher minimum'

# Presets: CMake 3.22 reads presets files of version 3 at most.
version=$(sed -n 's/^ *"version": *\([0-9]*\).*/\1/p' "$src/CMakePresets.json" | head -1)
if [ -z "$version" ] || [ "$version" -gt 3 ]; then
  echo "CMakePresets.json version '$version': CMake 3.22 reads version 3 at most"; fail=1
fi
if grep -q '"packagePresets"\|"workflowPresets"' "$src/CMakePresets.json"; then
  echo "CMakePresets.json uses package or workflow presets (version 6, CMake 3.25)"; fail=1
fi
grep -q '"cmakeMinimumRequired": {"major": 3, "minor": 22' "$src/CMakePresets.json" ||
  { echo "CMakePresets.json cmakeMinimumRequired is not 3.22"; fail=1; }
grep -q '^cmake_minimum_required(VERSION 3.22)' "$src/CMakeLists.txt" ||
  { echo "CMakeLists.txt: cmake_minimum_required is not 3.22"; fail=1; }
[ "$fail" -eq 0 ] || exit 1
echo "CMake floor 3.22: $(wc -w <<< "$files") CMake files and the presets (version $version) use nothing newer"
