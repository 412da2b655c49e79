cmake_minimum_required(VERSION 3.25)
project(despin VERSION 0.1.0 LANGUAGES C CXX)

option(DESPIN_BUILD_TESTS "Build the GoogleTest programs and register them with CTest" ON)
option(DESPIN_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" ON)
# Shifts every integration test's DDS domain id, so two checkouts can run their tests at once on one
# machine without hearing each other (default 0: the ids written in tests/integration/).
set(DESPIN_TEST_DOMAIN_OFFSET 0 CACHE STRING "Added to every integration test's DDS domain id (0..232 after the shift)")
option(DESPIN_BUILD_FUZZERS "Build the libFuzzer targets under fuzz/ (clang; own build dir, see fuzz/README.md)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings apply to despin's own targets only (third-party headers are SYSTEM includes).
add_library(despin_warnings INTERFACE)
target_compile_options(despin_warnings INTERFACE -Wall -Wextra)

# Debian's split OpenCV -dev packages have no CMake config: see cmake/opencv/.
list(APPEND CMAKE_PREFIX_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake/opencv)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(TBB REQUIRED)

set(DESPIN_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

if(DESPIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

include(cmake/despin_helpers.cmake)
include(cmake/install_layout.cmake)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)
include(cmake/install_pki.cmake)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/meshes/CMakeLists.txt)
  add_subdirectory(meshes)
endif()
if(DESPIN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DESPIN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DESPIN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
