# Test support: the analytic synthetic-scene ray caster (planes, boxes, cylinders, a room),
# shared by the mapping and perception tests and benchmarks.
add_library(snbv_synthetic_scene STATIC support/synthetic_scene.cpp)
target_include_directories(snbv_synthetic_scene PUBLIC support)
target_link_libraries(snbv_synthetic_scene PUBLIC snbv::msgs PRIVATE snbv_warnings)
# The ray caster renders many frames; -O0 Eigen (Debug + sanitizers) would make the tests crawl.
target_compile_options(snbv_synthetic_scene PRIVATE -O2)

# Mapping test support: comparing two maps.
add_library(snbv_mapping_testsupport STATIC support/map_compare.cpp)
target_include_directories(snbv_mapping_testsupport PUBLIC support)
target_link_libraries(snbv_mapping_testsupport PUBLIC snbv::mapping snbv_synthetic_scene PRIVATE snbv_warnings)
target_compile_options(snbv_mapping_testsupport PRIVATE -O2)

snbv_test(mapping_test
  SOURCES map_test.cpp integrator_test.cpp mesh_snapshot_test.cpp
  DEPS snbv::mapping snbv_mapping_testsupport)

# The speed comparison with OctoMap (prints a table; not a CTest test).
if(SNBV_BUILD_BENCHMARKS)
  find_package(octomap REQUIRED)
  snbv_benchmark(mapping_benchmark
    SOURCES mapping_benchmark.cpp
    DEPS snbv::mapping snbv_mapping_testsupport snbv::version ${OCTOMAP_LIBRARIES})
  target_include_directories(mapping_benchmark SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
endif()
