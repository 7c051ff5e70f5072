snbv_module(common
  SOURCES src/status.cpp src/clock.cpp src/logger.cpp src/bounded_file.cpp src/system_time.cpp src/colour.cpp
  PUBLIC_DEPS Threads::Threads)
