snbv_test(sim_hil_test
  SOURCES scene_test.cpp camera_test.cpp dynamics_test.cpp lockstep_test.cpp
  DEPS snbv::sim_hil snbv::config)
target_compile_definitions(sim_hil_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The harness's metric pieces (seeable surface, eq. 9 statistics, planner labels) and the
# planner's trajectories flown by its vehicle, fast.
snbv_test(sim_metrics_test SOURCES metrics_test.cpp tracking_test.cpp
  DEPS snbv::sim_mission snbv::sim_hil snbv::config nlohmann_json::nlohmann_json)

snbv_benchmark(snbv_sim_benchmark SOURCES camera_benchmark.cpp DEPS snbv::sim_hil)
if(TARGET snbv_sim_benchmark)
  target_compile_definitions(snbv_sim_benchmark PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Whole missions: about 30 s each in the ci preset on an idle machine, many times that under
# the sanitizers on a loaded one, so a longer CTest timeout than snbv_test's 300 s.
add_executable(sim_mission_test mission_test.cpp)
target_link_libraries(sim_mission_test PRIVATE snbv_warnings snbv::testing snbv::sim_mission snbv::config
                      nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
gtest_discover_tests(sim_mission_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1500)
target_compile_definitions(sim_mission_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The documented render command, run the way a user runs it.
add_test(NAME snbv_sil_render_collapsed_room
         COMMAND ${CMAKE_COMMAND} -E env $<TARGET_FILE:snbv_sil> render --scene collapsed_room
                 --scenes ${PROJECT_SOURCE_DIR}/config/scenes --out ${CMAKE_CURRENT_BINARY_DIR}/renders)
set_tests_properties(snbv_sil_render_collapsed_room PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote .*collapsed_room_overview.png.*wrote .*collapsed_room_start_depth.png.*collapsed_room_target_masks.png")

# `snbv_sil mission` loads the mission's scene and checks its targets.
foreach(m collapsed_room kitchen_dining kitchen_dining_multi corridor_offices small_rooms)
  add_test(NAME snbv_sil_mission_scene_${m}
           COMMAND $<TARGET_FILE:snbv_sil> mission --check --mission ${PROJECT_SOURCE_DIR}/config/missions/${m}.yaml)
  set_tests_properties(snbv_sil_mission_scene_${m} PROPERTIES
    PASS_REGULAR_EXPRESSION "scene     ${m} \\(.*scenes/${m}.yaml: [0-9]+ objects")
endforeach()
# The ablation label: S-NBV's planner file, flown with the yaw choice off.
add_test(NAME snbv_sil_mission_planner_snbv_random_yaw
         COMMAND $<TARGET_FILE:snbv_sil> mission --check --planner snbv_random_yaw
                 --mission ${PROJECT_SOURCE_DIR}/config/missions/collapsed_room.yaml)
set_tests_properties(snbv_sil_mission_planner_snbv_random_yaw PROPERTIES
  PASS_REGULAR_EXPRESSION "planner   snbv_random_yaw \\(yaw choice off\\)")
add_test(NAME snbv_sil_mission_planner_snbv
         COMMAND $<TARGET_FILE:snbv_sil> mission --check --planner snbv
                 --mission ${PROJECT_SOURCE_DIR}/config/missions/collapsed_room.yaml)
set_tests_properties(snbv_sil_mission_planner_snbv PROPERTIES PASS_REGULAR_EXPRESSION "planner   snbv \\(yaw choice on\\)")
add_test(NAME snbv_sil_mission_wrong_targets
         COMMAND $<TARGET_FILE:snbv_sil> mission --check --mission ${CMAKE_CURRENT_SOURCE_DIR}/data/missions/wrong_targets.yaml)
set_tests_properties(snbv_sil_mission_wrong_targets PROPERTIES
  PASS_REGULAR_EXPRESSION "targets 'person' differ from the scene's targets 'refrigerator'")
add_test(NAME snbv_sil_mission_missing_scene
         COMMAND $<TARGET_FILE:snbv_sil> mission --check --mission ${CMAKE_CURRENT_SOURCE_DIR}/data/missions/missing_scene.yaml)
set_tests_properties(snbv_sil_mission_missing_scene PROPERTIES
  PASS_REGULAR_EXPRESSION "invalid scene: .*no_such_scene.yaml: cannot open config file")

# The SIL dynamics flown by the emulated autopilot through the real CAN link.
if(TARGET snbv_sim_autopilot)
  snbv_test(sim_linked_test SOURCES can_linked_vehicle_test.cpp DEPS snbv::sim_autopilot snbv::sim_hil)
  target_compile_definitions(sim_linked_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The SIL world as its own process (snbv_sil world): frames over DDS, autopilot on the bus.
snbv_test(sim_world_test SOURCES world_test.cpp ${PROJECT_SOURCE_DIR}/tests/dds/tsan_suppressions.cpp
  DEPS snbv::dds snbv::firmware_bridge snbv::onboard_config snbv::config snbv::sim_hil snbv::mapping)
add_dependencies(sim_world_test snbv_sil)
target_include_directories(sim_world_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
target_compile_definitions(sim_world_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  SNBV_SIL_EXE="$<TARGET_FILE:snbv_sil>")

# The two-process mission (world + unchanged snbv_onboard over DDS and the emulated bus).
# Skipped (77) only if snbv_onboard had no DDS configuration section.
# Real time: 300 s give the search a margin (in lockstep S-NBV sees the person at 60-150 s;
# one 150 s real-time run on a loaded machine missed it). Not in sanitizer builds: there
# the onboard side runs several times slower than the real-time world it flies in.
if(NOT SNBV_SANITIZE)
  add_test(NAME sil_two_process_mission
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_process_mission.sh $<TARGET_FILE:snbv_sil>
                   $<TARGET_FILE:snbv_onboard> ${PROJECT_SOURCE_DIR} collapsed_room 300)
  # Alone: a real-time mission must not share the two cores with other tests.
  set_tests_properties(sil_two_process_mission PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 700 RUN_SERIAL TRUE)
endif()

# The mission plots (tools/plot_mission.py) on a tiny mission; skipped without matplotlib.
add_test(NAME plot_mission_pngs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_mission_test.sh $<TARGET_FILE:snbv_sil> "${SNBV_PLOT_PYTHON}"
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_mission)
set_tests_properties(plot_mission_pngs PROPERTIES SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "plots ok")

# `snbv_sil compare` end to end on a tiny grid: S-NBV, its ablation and a baseline, one seed,
# 5 s missions; the report has the claims' table, the paper's numbers and the ablation's
# section (figures too when matplotlib is there).
add_test(NAME snbv_sil_compare_tiny
         COMMAND $<TARGET_FILE:snbv_sil> compare --missions collapsed_room --planners snbv,snbv_random_yaw,rhnbv --seeds 1
                 --duration 5 --jobs 2 --missions-dir ${PROJECT_SOURCE_DIR}/config/missions
                 --out ${CMAKE_CURRENT_BINARY_DIR}/compare_tiny)
set_tests_properties(snbv_sil_compare_tiny PROPERTIES
  PASS_REGULAR_EXPRESSION "compare: 3 runs, 0 failed.*S-NBV ahead of both baselines in directivity from first detection.*report: .*report.md")
add_test(NAME snbv_sil_compare_report
         COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/compare_tiny/report.md)
set_tests_properties(snbv_sil_compare_report PROPERTIES DEPENDS snbv_sil_compare_tiny
  PASS_REGULAR_EXPRESSION "snbv_sil compare --missions collapsed_room.*Table 2 shape.*0\\.905 ± 0\\.04.*Final normalised ROI reconstruction volume.*99\\.03.*Mean ROI-to-full.*0\\.3268.*What the yaw choice alone does.*\\| collapsed_room \\| S-NBV \\| 1/1 \\|")
# A campaign as GNU parallel's job list, collected into the same report as compare's own loop.
add_test(NAME snbv_sil_compare_campaign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh $<TARGET_FILE:snbv_sil> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/compare_campaign)
set_tests_properties(snbv_sil_compare_campaign PROPERTIES PASS_REGULAR_EXPRESSION "campaign ok" TIMEOUT 900)
add_test(NAME snbv_sil_compare_bad_planner COMMAND $<TARGET_FILE:snbv_sil> compare --planners snbv,astar)
set_tests_properties(snbv_sil_compare_bad_planner PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown planner 'astar'")

# The world process restarted mid-mission: the onboard side re-joins the new hub and flies
# on (both as child processes; also under TSan, toolchain/test.sh).
snbv_test(world_restart_test SOURCES world_restart_test.cpp ${PROJECT_SOURCE_DIR}/tests/dds/tsan_suppressions.cpp
  DEPS snbv::dds snbv::onboard_config snbv::config)
add_dependencies(world_restart_test snbv_sil snbv_onboard)
target_include_directories(world_restart_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
target_compile_definitions(world_restart_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SNBV_SIL_EXE="$<TARGET_FILE:snbv_sil>" SNBV_ONBOARD_EXE="$<TARGET_FILE:snbv_onboard>")
