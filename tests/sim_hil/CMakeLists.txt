snbv_test(sim_hil_test
  SOURCES scene_test.cpp camera_test.cpp dynamics_test.cpp lockstep_test.cpp
  DEPS snbv::sim_hil snbv::config)
target_compile_definitions(sim_hil_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

snbv_benchmark(snbv_sim_benchmark SOURCES camera_benchmark.cpp DEPS snbv::sim_hil)
if(TARGET snbv_sim_benchmark)
  target_compile_definitions(snbv_sim_benchmark PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The documented render command, run the way a user runs it.
add_test(NAME snbv_sil_render_collapsed_room
         COMMAND ${CMAKE_COMMAND} -E env $<TARGET_FILE:snbv_sil> render --scene collapsed_room
                 --scenes ${PROJECT_SOURCE_DIR}/config/scenes --out ${CMAKE_CURRENT_BINARY_DIR}/renders)
set_tests_properties(snbv_sil_render_collapsed_room PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote .*collapsed_room_overview.png.*wrote .*collapsed_room_start_depth.png.*collapsed_room_target_masks.png")
