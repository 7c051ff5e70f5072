include(GoogleTest)

# Tests that start one of our executables as a shell command put this in front of it: in
# a cross build the emulator (qemu-aarch64-static -L <sysroot>), otherwise nothing.
set(SNBV_EXE_RUNNER "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  string(JOIN " " SNBV_EXE_RUNNER ${CMAKE_CROSSCOMPILING_EMULATOR})
  string(APPEND SNBV_EXE_RUNNER " ")
endif()

# Test-only support: the heap-allocation counter (interposes the C allocator, so it is an
# OBJECT library: every test binary links its object file whole).
add_library(snbv_testing OBJECT support/allocation_counter.cpp)
target_include_directories(snbv_testing PUBLIC support/include)
target_link_libraries(snbv_testing PRIVATE snbv_warnings)
add_library(snbv::testing ALIAS snbv_testing)

# snbv_test(<name> SOURCES ... DEPS ...): one GoogleTest binary, tests registered with CTest.
function(snbv_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE snbv_warnings snbv::testing ${T_DEPS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# snbv_benchmark(<name> SOURCES ... DEPS ...): a Google Benchmark binary (not a CTest test:
# speed is measured by benchmarks that print figures, never by timed tests).
function(snbv_benchmark name)
  if(NOT SNBV_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE snbv_warnings ${B_DEPS} benchmark::benchmark)
endfunction()

snbv_test(common_test
  SOURCES common/allocation_counter_test.cpp common/status_test.cpp common/clock_test.cpp
          common/fixed_pool_test.cpp common/spsc_ring_test.cpp common/logger_test.cpp
  DEPS snbv::common)

snbv_test(config_test
  SOURCES config/loader_test.cpp
  DEPS snbv::config snbv::service)

snbv_test(cli_test SOURCES apps/cli_test.cpp)
add_dependencies(cli_test snbv_onboard snbv_candump)
target_compile_definitions(cli_test PRIVATE
  SNBV_ONBOARD_EXE="${SNBV_EXE_RUNNER}$<TARGET_FILE:snbv_onboard>"
  SNBV_CANDUMP_EXE="${SNBV_EXE_RUNNER}$<TARGET_FILE:snbv_candump>"
  SNBV_VERSION="${PROJECT_VERSION}"
  SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SNBV_BUILD_SIL)
  add_dependencies(cli_test snbv_sil)
  target_compile_definitions(cli_test PRIVATE SNBV_SIL_EXE="$<TARGET_FILE:snbv_sil>")
endif()

# The onboard-only build (SNBV_BUILD_SIL=OFF) touches none of the SIL's libraries.
if(NOT SNBV_BUILD_SIL)
  add_test(NAME onboard_only_dependencies COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_onboard_only.sh ${CMAKE_BINARY_DIR})
endif()

# CMake 3.22 is the floor (Ubuntu 22.04 / JetPack 6): nothing newer in our CMake code or presets.
add_test(NAME cmake_floor COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_cmake_floor.sh ${PROJECT_SOURCE_DIR})

# Layering rules from STYLE.md, checked on every run: only the config loader includes
# YAML, algorithms include no middleware, nobody includes another module's src/.
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})

# libFuzzer targets (tests/fuzz, tests/firmware_bridge/fuzz) are built with clang next to
# the gcc build, only in the plain presets (the asan preset runs the gcc-built random and
# mutation tests instead) and only on the host. SNBV_LIBFUZZER_OK says whether they can be.
find_program(SNBV_CLANGXX NAMES clang++ clang++-14)
set(SNBV_LIBFUZZER_OK FALSE)
if(SNBV_CLANGXX AND NOT SNBV_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  # Is libFuzzer's runtime there? (clang without compiler-rt cannot link -fsanitize=fuzzer.)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe.cpp)
  file(WRITE ${probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${SNBV_CLANGXX} -fsanitize=fuzzer ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe
                  RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(probe_rc EQUAL 0)
    set(SNBV_LIBFUZZER_OK TRUE)
  else()
    message(STATUS "clang++ cannot link libFuzzer: fuzz targets skipped")
  endif()
endif()

# One folder per module, each with its own CMakeLists.txt (tests mirror the modules).
set(snbv_test_dirs mapping perception planning service dds firmware_bridge fuzz)
if(SNBV_BUILD_SIL)
  list(APPEND snbv_test_dirs sim_hil)
endif()
foreach(module_dir ${snbv_test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module_dir}/CMakeLists.txt)
    add_subdirectory(${module_dir})
  endif()
endforeach()

# The Debian package (toolchain/cmake/SnbvPackage.cmake) built, unpacked into a scratch
# root and checked: files, conffiles, Depends against the linked libraries, the installed
# binaries and configs, `systemd-analyze verify` of the installed unit (skipped, 77,
# without systemd-analyze).
# Host builds only (it runs the installed binaries and the host's dpkg on them).
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME package_install
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_package.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/package_install ${PROJECT_VERSION})
  set_tests_properties(package_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The cross build makes aarch64 binaries (as `file` reads them; not run, only inspected).
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
  foreach(exe snbv_onboard snbv_candump)
    add_test(NAME aarch64_${exe} COMMAND file -L $<TARGET_FILE:${exe}>)
    set_tests_properties(aarch64_${exe} PROPERTIES PASS_REGULAR_EXPRESSION "ELF 64-bit LSB .*ARM aarch64")
  endforeach()
endif()
