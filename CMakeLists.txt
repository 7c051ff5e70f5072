# The floor is Ubuntu 22.04 / JetPack 6: CMake 3.22 and GCC 11 (README, "Building by hand").
cmake_minimum_required(VERSION 3.22)
project(snbv VERSION 0.1.0 LANGUAGES CXX)

# The whole build: one CMake target per module, public headers under
# include/snbv/<module>/, sources under src/. Nobody includes another module's src/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SNBV_WERROR "Treat warnings as errors (CI)" OFF)
option(SNBV_BUILD_TESTS "Build the test suite" ON)
option(SNBV_BUILD_BENCHMARKS "Build the benchmarks" ON)
# OFF: the onboard-only build the vehicle gets (onboard/, firmware_bridge/, their tests,
# snbv_onboard and snbv_candump), without the SIL's Embree, OpenCV imgcodecs or matplotlib.
option(SNBV_BUILD_SIL "Build the SIL harness (sim_hil) and the tests that fly it" ON)
set(SNBV_SANITIZE "" CACHE STRING "Sanitizers: empty, 'address,undefined' or 'thread'")

find_program(SNBV_CCACHE ccache)
if(SNBV_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SNBV_CCACHE})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# Warnings apply to our targets only (through this interface target), never to
# third-party headers, which are included as SYSTEM by their imported targets.
add_library(snbv_warnings INTERFACE)
target_compile_options(snbv_warnings INTERFACE
  -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wimplicit-fallthrough -Wformat=2)
if(SNBV_WERROR)
  target_compile_options(snbv_warnings INTERFACE -Werror)
endif()

if(SNBV_SANITIZE)
  add_compile_options(-fsanitize=${SNBV_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SNBV_SANITIZE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/cmake)
include(SnbvModule)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# Header-only: every binary's command line (onboard/version) and the JSON of snbv_candump
# and the SIL (Debian 12: CLI11 2.1, nlohmann/json 3.11).
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(onboard)
add_subdirectory(firmware_bridge)
if(SNBV_BUILD_SIL)
  add_subdirectory(sim_hil)
endif()
include(SnbvPackage)  # install() rules and the Debian package snbv-onboard

if(SNBV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
