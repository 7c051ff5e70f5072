# The SIL world: scenes, ground-truth voxels, the ray-cast camera, multirotor dynamics,
# lockstep time and the collision monitor. Embree and OpenCV stay private (src/ only).
find_package(embree 3 REQUIRED)
# Debian ships OpenCV's CMake package only with the full libopencv-dev; the component
# packages we install (core, imgcodecs) have headers and libraries, so find those.
find_package(OpenCV QUIET COMPONENTS core imgcodecs)
if(NOT OpenCV_FOUND AND NOT TARGET snbv_opencv_png)
  find_path(SNBV_OPENCV_INCLUDE opencv2/imgcodecs.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(SNBV_OPENCV_CORE opencv_core REQUIRED)
  find_library(SNBV_OPENCV_IMGCODECS opencv_imgcodecs REQUIRED)
  add_library(snbv_opencv_png INTERFACE)
  target_include_directories(snbv_opencv_png SYSTEM INTERFACE ${SNBV_OPENCV_INCLUDE})
  target_link_libraries(snbv_opencv_png INTERFACE ${SNBV_OPENCV_IMGCODECS} ${SNBV_OPENCV_CORE})
elseif(NOT TARGET snbv_opencv_png)
  add_library(snbv_opencv_png INTERFACE)
  target_link_libraries(snbv_opencv_png INTERFACE opencv_core opencv_imgcodecs)
endif()

snbv_module(sim_hil
  SOURCES src/mission_schema.cpp src/scene_schema.cpp src/scene.cpp src/ground_truth.cpp src/camera.cpp
          src/images.cpp src/png.cpp src/vehicle_dynamics.cpp src/collision.cpp src/lockstep.cpp
          src/plot_data.cpp src/bootstrap.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception snbv::msgs snbv::planning Eigen3::Eigen
  PRIVATE_DEPS embree snbv_opencv_png nlohmann_json::nlohmann_json)


# The emulated autopilot (speaks the CAN protocol of firmware_bridge to the SIL vehicle).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/autopilot/CMakeLists.txt)
  add_subdirectory(autopilot)
endif()

# Missions: the SIL world flying the onboard pipeline (the code that flies), with metrics.
add_library(snbv_sim_mission STATIC src/mission_runner.cpp)
target_include_directories(snbv_sim_mission PUBLIC include)
target_link_libraries(snbv_sim_mission PUBLIC snbv::sim_hil snbv::onboard_config
                      PRIVATE snbv_sim_autopilot snbv_warnings nlohmann_json::nlohmann_json)
add_library(snbv::sim_mission ALIAS snbv_sim_mission)

# Plots: tools/plot_mission.py and tools/plot_compare.py need a python3 with matplotlib
# (Debian's python3-matplotlib installs into the system python3, which may not be the
# first python3 on PATH). Empty when there is none: snbv_sil then says so and skips plots.
if(NOT SNBV_PLOT_PYTHON)
  find_program(SNBV_SYSTEM_PYTHON3 NAMES python3 HINTS /usr/bin NO_CACHE)
  find_program(SNBV_PATH_PYTHON3 NAMES python3 NO_CACHE)
  set(SNBV_PLOT_PYTHON "" CACHE STRING "python3 with matplotlib for the plot scripts (empty: no plots)" FORCE)
  foreach(py ${SNBV_SYSTEM_PYTHON3} ${SNBV_PATH_PYTHON3})
    execute_process(COMMAND ${py} -c "import matplotlib" RESULT_VARIABLE py_rc OUTPUT_QUIET ERROR_QUIET)
    if(py_rc EQUAL 0)
      set(SNBV_PLOT_PYTHON ${py} CACHE STRING "python3 with matplotlib for the plot scripts (empty: no plots)" FORCE)
      break()
    endif()
  endforeach()
  if(NOT SNBV_PLOT_PYTHON)
    message(STATUS "snbv: no python3 with matplotlib: snbv_sil writes no plots (apt-get install python3-matplotlib)")
  endif()
endif()

snbv_executable(snbv_sil SOURCES app/main.cpp app/render.cpp app/world.cpp app/mission_setup.cpp app/compare.cpp app/plots.cpp app/process.cpp
                DEPS snbv::sim_hil snbv::sim_mission snbv::onboard_config snbv::dds snbv::sim_autopilot snbv::version)
set_source_files_properties(app/plots.cpp PROPERTIES COMPILE_DEFINITIONS
  "SNBV_PLOT_PYTHON=\"${SNBV_PLOT_PYTHON}\";SNBV_TOOLS_DIR=\"${PROJECT_SOURCE_DIR}/tools\"")
