# libFuzzer targets for every loader (STYLE.md: every decoder and parser gets a fuzz
# target): the YAML loader with each schema (onboard and planner files, SIL missions and
# scenes), the map snapshot loader and the emulated CAN bus's datagram decoding. The
# firmware bridge's codecs have theirs in tests/firmware_bridge/fuzz.
#
# Each is built with clang (the code under test compiled with coverage, ASan and UBSan;
# what it only calls into, e.g. the planner's grid-size arithmetic, linked from the gcc
# build). Each runs as a CTest test for a fixed short time on a copy of its corpus,
# tests/fuzz/corpus/<target>/ (seeded from config/ and tests/data, grown by local runs;
# see README "Reliability" for the long-run command).
if(NOT SNBV_LIBFUZZER_OK)
  return()
endif()

set(src ${PROJECT_SOURCE_DIR})
set(fuzz_flags -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
    -isystem /usr/include/eigen3)
foreach(dir onboard/common onboard/config onboard/msgs onboard/mapping onboard/perception onboard/planning
            onboard/service onboard/dds onboard/app firmware_bridge)
  list(APPEND fuzz_flags -I${src}/${dir}/include)
endforeach()
if(SNBV_BUILD_SIL)  # the mission and scene targets; the onboard-only build names nothing of sim_hil/
  list(APPEND fuzz_flags -I${src}/sim_hil/include)
endif()
set(config_sources ${src}/onboard/config/src/loader.cpp ${src}/onboard/config/src/schema.cpp
    ${src}/onboard/common/src/status.cpp ${src}/onboard/common/src/bounded_file.cpp)
# CTest: seconds per target per run (the nine fuzz tests stay near a minute together).
set(SNBV_FUZZ_CI_SECONDS 6 CACHE STRING "seconds each tests/fuzz target runs under CTest")

# snbv_fuzz(<name> MAX_LEN <bytes> SOURCES <compiled with clang> LINK <libraries> DEPENDS <targets>)
function(snbv_fuzz name)
  cmake_parse_arguments(F "" "MAX_LEN" "SOURCES;LINK;DEPENDS" ${ARGN})
  set(exe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name})
  set(harness ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  add_custom_command(OUTPUT ${exe}
    COMMAND ${SNBV_CLANGXX} ${fuzz_flags} ${harness} ${F_SOURCES} ${F_LINK} -o ${exe}
    DEPENDS ${harness} ${CMAKE_CURRENT_SOURCE_DIR}/round_trip.hpp ${F_SOURCES} ${F_DEPENDS}
    COMMENT "libFuzzer target fuzz_${name} (clang)" VERBATIM)
  add_custom_target(fuzz_${name}_build ALL DEPENDS ${exe})
  # A copy: CI runs grow the build tree's corpus, never the committed one.
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${corpus})
  file(GLOB seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  file(COPY ${seeds} DESTINATION ${corpus})
  add_test(NAME fuzz.${name}
    COMMAND ${exe} -max_total_time=${SNBV_FUZZ_CI_SECONDS} -seed=1 -max_len=${F_MAX_LEN} -timeout=10
            -rss_limit_mb=2048 ${corpus})
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 120)
endfunction()

find_package(yaml-cpp REQUIRED)
# The onboard file: every module's schema and the service's load-time rules, as
# snbv_onboard links them; the planner's and map's size arithmetic from the gcc libraries.
snbv_fuzz(config_onboard MAX_LEN 16384
  SOURCES ${config_sources} ${src}/onboard/app/src/onboard_config.cpp
          ${src}/onboard/service/src/config_schema.cpp ${src}/onboard/service/src/budget.cpp
          ${src}/onboard/mapping/src/config_schema.cpp ${src}/onboard/perception/src/config_schema.cpp
          ${src}/onboard/msgs/src/coco.cpp ${src}/onboard/planning/src/config_schema.cpp
          ${src}/firmware_bridge/src/config_schema.cpp ${src}/onboard/dds/src/config_schema.cpp
  LINK $<TARGET_FILE:snbv_planning> $<TARGET_FILE:snbv_mapping> $<TARGET_FILE:snbv_perception>
       $<TARGET_FILE:snbv_firmware_bridge> $<TARGET_FILE:snbv_common> ${OMPL_LIBRARIES} -lopencv_imgproc
       -lopencv_core -lyaml-cpp -lpthread
  DEPENDS snbv_planning snbv_mapping snbv_perception snbv_firmware_bridge snbv_common)

# The loader compiled for fuzzing; the map it fills and the mesher from the gcc build
# (clang 14 lacks C++20's deduction for aggregates, which map.cpp uses).
snbv_fuzz(snapshot MAX_LEN 20000
  SOURCES ${src}/onboard/mapping/src/snapshot.cpp
  LINK $<TARGET_FILE:snbv_mapping> $<TARGET_FILE:snbv_perception> $<TARGET_FILE:snbv_config>
       $<TARGET_FILE:snbv_common> -lyaml-cpp -lpthread
  DEPENDS snbv_mapping snbv_perception snbv_config snbv_common)

snbv_fuzz(emulated_bus MAX_LEN 4096
  SOURCES ${src}/firmware_bridge/src/emulated_bus.cpp ${src}/firmware_bridge/src/can_bus.cpp
          ${src}/firmware_bridge/src/can_frame.cpp ${src}/onboard/common/src/clock.cpp
          ${src}/onboard/common/src/status.cpp
  LINK -lpthread)

if(SNBV_BUILD_SIL)
  snbv_fuzz(config_mission MAX_LEN 4096
    SOURCES ${config_sources} ${src}/sim_hil/src/mission_schema.cpp ${src}/onboard/msgs/src/coco.cpp
    LINK -lyaml-cpp -lpthread)
  snbv_fuzz(config_scene MAX_LEN 65536
    SOURCES ${config_sources} ${src}/sim_hil/src/scene_schema.cpp ${src}/sim_hil/src/scene.cpp
            ${src}/onboard/msgs/src/coco.cpp
    LINK -lyaml-cpp -lpthread)
endif()
