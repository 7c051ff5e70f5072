snbv_test(firmware_bridge_test
  SOURCES dronecan_test.cpp mavlink_test.cpp transport_test.cpp link_test.cpp stream_transport_test.cpp
          time_sync_test.cpp pose_history_test.cpp
  DEPS snbv::firmware_bridge)

if(SNBV_BUILD_SIL)  # the emulated autopilot flies the SIL dynamics
  snbv_test(sim_autopilot_test
    SOURCES autopilot_sil_test.cpp px4_sil_test.cpp timesync_sil_test.cpp
    DEPS snbv::sim_autopilot snbv::firmware_bridge)
endif()

snbv_test(candump_test
  SOURCES candump_test.cpp
  DEPS snbv::firmware_bridge)
add_dependencies(candump_test snbv_candump)
target_compile_definitions(candump_test PRIVATE
  SNBV_CANDUMP_EXE="${SNBV_EXE_RUNNER}$<TARGET_FILE:snbv_candump>"
  SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# libFuzzer targets for the decoders (built with clang next to the gcc build, only in the
# plain presets; the asan preset runs the gcc-built random/mutation tests instead). Each
# runs for a bounded number of inputs as a CTest test. SNBV_LIBFUZZER_OK: tests/CMakeLists.txt.
if(SNBV_LIBFUZZER_OK)
  set(fb ${PROJECT_SOURCE_DIR}/firmware_bridge)
  set(fuzz_common_sources ${fb}/src/crc.cpp ${fb}/src/can_frame.cpp ${fb}/src/dronecan.cpp
      ${fb}/src/dronecan_types.cpp ${fb}/src/mavlink.cpp)
  set(fuzz_flags -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
      -I${fb}/include -I${PROJECT_SOURCE_DIR}/onboard/common/include)
  foreach(name reassembler mavlink_parser mavlink_stream candump)
    set(extra)
    set(extra_flags)
    if(name STREQUAL "candump")
      set(extra ${fb}/src/candump.cpp)
    elseif(name STREQUAL "mavlink_stream")
      # The whole receive path of the UART/UDP transports: the link on top of the parser.
      set(extra ${fb}/src/autopilot_link.cpp ${fb}/src/dronecan_transport.cpp ${fb}/src/dronecan_node.cpp
          ${fb}/src/time_sync.cpp
          ${fb}/src/ned.cpp ${PROJECT_SOURCE_DIR}/onboard/common/src/clock.cpp
          ${PROJECT_SOURCE_DIR}/onboard/common/src/status.cpp)
      set(extra_flags -I${PROJECT_SOURCE_DIR}/onboard/msgs/include -I${PROJECT_SOURCE_DIR}/onboard/config/include
          -isystem /usr/include/eigen3)
    endif()
    set(exe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name})
    add_custom_command(OUTPUT ${exe}
      COMMAND ${SNBV_CLANGXX} ${fuzz_flags} ${extra_flags} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp
              ${fuzz_common_sources} ${extra} -o ${exe}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/decode_any.hpp
              ${fuzz_common_sources} ${extra}
      COMMENT "libFuzzer target fuzz_${name} (clang)" VERBATIM)
    add_custom_target(fuzz_${name}_build ALL DEPENDS ${exe})
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus_${name})
    file(MAKE_DIRECTORY ${corpus})
    file(GLOB seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/*${name}*/*)
    file(COPY ${seeds} DESTINATION ${corpus})
    add_test(NAME fuzz.${name} COMMAND ${exe} -runs=50000 -max_total_time=20 -seed=1 -max_len=1024 ${corpus})
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 120)
  endforeach()
endif()

snbv_benchmark(firmware_bridge_bench SOURCES link_bench.cpp DEPS snbv::firmware_bridge)
