# Debian 12 ships OpenCVConfig.cmake only in the libopencv-dev metapackage, which pulls every
# OpenCV module (GUI, video, DNN, ...). despin needs core, imgproc and imgcodecs only, so it
# installs the split -dev packages and finds them with this small config instead.
# Provides: OpenCV_FOUND, OpenCV_INCLUDE_DIRS, OpenCV_LIBS and imported targets opencv_<module>.
set(_despin_cv_modules core imgproc imgcodecs)
find_path(OpenCV_INCLUDE_DIRS opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(OpenCV_LIBS "")
foreach(_m ${_despin_cv_modules})
  if(NOT TARGET opencv_${_m})
    find_library(_despin_cv_lib_${_m} opencv_${_m} REQUIRED)
    add_library(opencv_${_m} SHARED IMPORTED)
    set_target_properties(opencv_${_m} PROPERTIES
      IMPORTED_LOCATION ${_despin_cv_lib_${_m}}
      INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIRS}
      INTERFACE_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIRS})
  endif()
  list(APPEND OpenCV_LIBS opencv_${_m})
endforeach()
foreach(_c ${OpenCV_FIND_COMPONENTS})
  if(NOT _c IN_LIST _despin_cv_modules)
    message(FATAL_ERROR "OpenCV component '${_c}' is not installed (despin installs ${_despin_cv_modules})")
  endif()
endforeach()
set(OpenCV_VERSION 4.6.0)
set(OpenCV_FOUND TRUE)
