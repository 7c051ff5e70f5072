# Image-side semantics: depth segmentation (OpenCV, private), mask/segment association,
# global instance table. OpenCV is included by src/depth_segmenter.cpp only.
#
# Debian's OpenCVConfig.cmake ships only with the full libopencv-dev (every module); the
# build installs just the core/imgproc dev packages, so fall back to locating those two
# libraries directly when the config package is absent.
find_package(OpenCV QUIET COMPONENTS core imgproc)
if(OpenCV_FOUND)
  set(SNBV_OPENCV_LIBS opencv_core opencv_imgproc)
else()
  find_path(SNBV_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(SNBV_OPENCV_CORE_LIB opencv_core REQUIRED)
  find_library(SNBV_OPENCV_IMGPROC_LIB opencv_imgproc REQUIRED)
  foreach(component core imgproc)
    string(TOUPPER ${component} upper)
    if(NOT TARGET snbv_opencv_${component})
      add_library(snbv_opencv_${component} UNKNOWN IMPORTED)
      set_target_properties(snbv_opencv_${component} PROPERTIES
        IMPORTED_LOCATION ${SNBV_OPENCV_${upper}_LIB}
        INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${SNBV_OPENCV_INCLUDE_DIR}
        INTERFACE_INCLUDE_DIRECTORIES ${SNBV_OPENCV_INCLUDE_DIR})
    endif()
  endforeach()
  set_property(TARGET snbv_opencv_imgproc PROPERTY INTERFACE_LINK_LIBRARIES snbv_opencv_core)
  set(SNBV_OPENCV_LIBS snbv_opencv_core snbv_opencv_imgproc)
  message(STATUS "perception: OpenCV core/imgproc from ${SNBV_OPENCV_CORE_LIB} (no OpenCVConfig.cmake)")
endif()

snbv_module(perception
  SOURCES src/config_schema.cpp src/frame_checks.cpp src/instance_table.cpp
          src/depth_segmenter.cpp src/semantic_labeler.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::msgs
  PRIVATE_DEPS ${SNBV_OPENCV_LIBS})

# The segmentation's full-image passes are written to vectorise; GCC does that at -O3 only
# (the 8-direction depth-edge pass runs ≈ 4× fewer instructions). Debug builds stay -O0.
set_source_files_properties(src/depth_segmenter.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
