snbv_test(dds_test
  SOURCES frames_test.cpp telemetry_test.cpp bad_samples_test.cpp flood_test.cpp config_test.cpp camera_stack_test.cpp
          qos_test.cpp
          tsan_suppressions.cpp
  DEPS snbv::dds snbv::config snbv::mapping snbv_dds_types Threads::Threads)
target_include_directories(dds_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# libFuzzer target for the camera-sample decoders (decode.cpp), as for the firmware
# bridge's decoders (tests/firmware_bridge/CMakeLists.txt): clang beside the gcc build,
# plain presets only, a bounded run as a CTest test, seeds in fuzz/corpus/dds_samples/.
if(SNBV_LIBFUZZER_OK)  # tests/CMakeLists.txt probes clang and libFuzzer once
  set(dds ${PROJECT_SOURCE_DIR}/onboard/dds)
  set(exe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_dds_samples)
  find_package(CycloneDDS REQUIRED)  # its imported target is local to onboard/dds
  get_target_property(ddsc_includes CycloneDDS::ddsc INTERFACE_INCLUDE_DIRECTORIES)
  set(ddsc_flags)
  foreach(dir ${ddsc_includes})
    if(NOT dir STREQUAL "/usr/include")  # already searched; -isystem on it breaks #include_next
      list(APPEND ddsc_flags -isystem ${dir})
    endif()
  endforeach()
  add_custom_command(OUTPUT ${exe}
    COMMAND ${SNBV_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
            -I${dds}/src -isystem ${PROJECT_BINARY_DIR}/onboard/dds/generated ${ddsc_flags}
            -I${PROJECT_SOURCE_DIR}/onboard/msgs/include -I${PROJECT_SOURCE_DIR}/onboard/common/include
            -I${PROJECT_SOURCE_DIR}/onboard/perception/include -isystem /usr/include/eigen3
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_dds_samples.cpp ${dds}/src/decode.cpp -o ${exe}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_dds_samples.cpp ${dds}/src/decode.cpp ${dds}/src/decode.hpp
            snbv_dds_types
    COMMENT "libFuzzer target fuzz_dds_samples (clang)" VERBATIM)
  add_custom_target(fuzz_dds_samples_build ALL DEPENDS ${exe})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus_dds_samples)
  file(MAKE_DIRECTORY ${corpus})
  file(GLOB seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/dds_samples/*)
  file(COPY ${seeds} DESTINATION ${corpus})
  add_test(NAME fuzz.dds_samples COMMAND ${exe} -runs=50000 -max_total_time=20 -seed=1 -max_len=4096 ${corpus})
  set_tests_properties(fuzz.dds_samples PROPERTIES TIMEOUT 120)
endif()

# DDS Security with Cyclone's plugins: certificates made with openssl at test time.
# snbv_dds_types brings Cyclone's C API: one test asks Cyclone itself which domain ids it takes.
snbv_test(dds_security_test SOURCES security_test.cpp tsan_suppressions.cpp
  DEPS snbv::dds snbv::config snbv_dds_types Threads::Threads)
target_include_directories(dds_security_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dds_security_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SNBV_DDS_SECURITY_PLUGIN_DIR="${SNBV_DDS_SECURITY_PLUGIN_DIR}")

# Camera input only from the companion: publishers in forked processes, one test per process.
snbv_test(dds_camera_input_test SOURCES camera_input_test.cpp tsan_suppressions.cpp
  DEPS snbv::dds snbv::config Threads::Threads)
target_include_directories(dds_camera_input_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
