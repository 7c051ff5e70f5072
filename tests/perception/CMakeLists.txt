snbv_test(perception_test
  SOURCES segmenter_test.cpp labeler_test.cpp instance_table_test.cpp allocation_test.cpp config_test.cpp
  DEPS snbv::perception snbv::config snbv_synthetic_scene)

snbv_benchmark(perception_benchmark
  SOURCES perception_benchmark.cpp
  DEPS snbv::perception snbv_synthetic_scene)
