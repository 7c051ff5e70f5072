snbv_module(mapping
  SOURCES src/config_schema.cpp src/block_hash.cpp src/map.cpp src/integration_common.cpp
          src/reference_integrator.cpp src/depth_integrator.cpp src/mesh.cpp src/snapshot.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::msgs Eigen3::Eigen)
# The inner loops are float-heavy; keep them optimised in every build type (the reference
# integrator too: tests run it in the Debug + sanitizer build, where -O0 Eigen is ~100x slower).
set_source_files_properties(src/depth_integrator.cpp PROPERTIES COMPILE_OPTIONS "-O3")
set_source_files_properties(src/reference_integrator.cpp PROPERTIES COMPILE_OPTIONS "-O2")
