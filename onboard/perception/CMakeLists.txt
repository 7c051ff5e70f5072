snbv_module(perception
  SOURCES src/coco.cpp src/config_schema.cpp
  PUBLIC_DEPS snbv::common snbv::config)
