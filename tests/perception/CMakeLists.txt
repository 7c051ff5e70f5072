snbv_test(perception_test
  SOURCES segmenter_test.cpp
  DEPS snbv::perception snbv::config)
