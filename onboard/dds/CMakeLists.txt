# DDS adapter (Cyclone DDS, C API): ROS 2 wire types compiled from idl/ by idlc at build
# time into a private C library; the module's public headers include neither dds.h nor
# the generated types.
find_package(CycloneDDS REQUIRED)
enable_language(C)

find_program(SNBV_IDLC idlc REQUIRED)  # Debian: cyclonedds-tools
set(snbv_dds_idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/snbv_ros2.idl)
set(snbv_dds_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${snbv_dds_gen}/snbv_ros2.c ${snbv_dds_gen}/snbv_ros2.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${snbv_dds_gen}
  # -x final: ROS 2 types are final (plain XCDR1); -t: no XTypes type information, so a
  # ROS 2 peer (which matches by type name) is never refused on type-object grounds.
  COMMAND ${SNBV_IDLC} -x final -t -o ${snbv_dds_gen} ${snbv_dds_idl}
  DEPENDS ${snbv_dds_idl}
  COMMENT "idlc: ROS 2 wire types (snbv_ros2.idl)"
  VERBATIM)

# Generated C code: compiled as C, without our warning set (it is not our code).
add_library(snbv_dds_types STATIC ${snbv_dds_gen}/snbv_ros2.c)
target_include_directories(snbv_dds_types SYSTEM PUBLIC ${snbv_dds_gen})
target_link_libraries(snbv_dds_types PUBLIC CycloneDDS::ddsc)
set_target_properties(snbv_dds_types PROPERTIES POSITION_INDEPENDENT_CODE ON)

snbv_module(dds
  SOURCES src/config_schema.cpp src/participant.cpp src/frames.cpp src/telemetry.cpp src/decode.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::msgs Eigen3::Eigen
  PRIVATE_DEPS snbv_dds_types CycloneDDS::ddsc)

# Cyclone's DDS Security plugins: Debian ships them in libddsc0debian's own directory.
set(SNBV_DDS_SECURITY_PLUGIN_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian" CACHE PATH
    "Directory of libdds_security_{auth,ac,crypto}.so (dds.security.plugin_dir's default)")
set_source_files_properties(src/participant.cpp PROPERTIES
  COMPILE_DEFINITIONS "SNBV_DDS_SECURITY_PLUGIN_DIR=\"${SNBV_DDS_SECURITY_PLUGIN_DIR}\"")
