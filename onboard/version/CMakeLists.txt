# --version of every binary: project version and git revision (read at build time).
set(SNBV_GIT_REVISION "" CACHE STRING "Fixed git revision for --version (empty: read from git at build time)")
set(snbv_build_info ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(snbv_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${snbv_build_info}
          -DVERSION=${PROJECT_VERSION} -DREVISION=${SNBV_GIT_REVISION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${snbv_build_info}
  VERBATIM)

# cli.hpp: every binary's command line (CLI11, header-only; only executables link this module).
snbv_module(version SOURCES src/version.cpp src/cli.cpp ${snbv_build_info} PUBLIC_DEPS CLI11::CLI11)
add_dependencies(snbv_version snbv_build_info)
