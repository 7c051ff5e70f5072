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
          src/plot_data.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception snbv::msgs snbv::planning Eigen3::Eigen
  PRIVATE_DEPS embree snbv_opencv_png)


# The emulated autopilot (speaks the CAN protocol of firmware_bridge to the SIL vehicle).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/autopilot/CMakeLists.txt)
  add_subdirectory(autopilot)
endif()

# Missions: the SIL world flying the onboard pipeline (the code that flies), with metrics.
add_library(snbv_sim_mission STATIC src/mission_runner.cpp)
target_include_directories(snbv_sim_mission PUBLIC include)
target_link_libraries(snbv_sim_mission PUBLIC snbv::sim_hil snbv::service PRIVATE snbv_sim_autopilot snbv_warnings)
add_library(snbv::sim_mission ALIAS snbv_sim_mission)

snbv_executable(snbv_sil SOURCES app/main.cpp app/render.cpp DEPS snbv::sim_hil snbv::sim_mission snbv::service)
