# libFuzzer targets (issue 14). Built only with -DDESPIN_BUILD_FUZZERS=ON and clang, in a build
# directory of their own whose CMAKE_CXX_FLAGS instrument every library with ASan + UBSan
# (fuzz/build.sh configures it for bench/fuzz and fuzz/ci.sh; see fuzz/README.md). Each target
# reads the same input a user or a peer could hand the program and must never crash, hang or
# leak.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DESPIN_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(DESPIN_FUZZ_TARGETS "" CACHE INTERNAL "")
function(despin_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} despin_warnings)
  target_compile_definitions(${name} PRIVATE ${F_DEFINES} DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(DESPIN_FUZZ_TARGETS ${DESPIN_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

despin_add_fuzzer(fuzz_scenario_text SOURCES fuzz_scenario_text.cpp LIBS despin_scenario)
# One harness compiled once; each format's target adds only its file extension.
add_library(despin_fuzz_mesh OBJECT fuzz_mesh.cpp)
target_link_libraries(despin_fuzz_mesh PRIVATE despin_mesh_loader despin_warnings)
foreach(fmt obj stl ply gltf)
  set(_ext ${CMAKE_CURRENT_BINARY_DIR}/mesh_extension_${fmt}.cpp)
  file(WRITE ${_ext}.in "extern const char* const kFuzzMeshExtension = \".${fmt}\";\n")
  configure_file(${_ext}.in ${_ext} COPYONLY)
  despin_add_fuzzer(fuzz_mesh_${fmt} SOURCES ${_ext} $<TARGET_OBJECTS:despin_fuzz_mesh>
                    LIBS despin_mesh_loader)
endforeach()
despin_add_fuzzer(fuzz_merit_expression SOURCES fuzz_merit_expression.cpp LIBS despin_merit_expression)
despin_add_fuzzer(fuzz_mcap_reader SOURCES fuzz_mcap_reader.cpp LIBS despin_mcap)
despin_add_fuzzer(fuzz_mcap_recover SOURCES fuzz_mcap_recover.cpp LIBS despin_mcap)
despin_add_fuzzer(fuzz_dds_samples SOURCES fuzz_dds_samples.cpp LIBS despin_dds_types)

add_custom_target(fuzzers DEPENDS ${DESPIN_FUZZ_TARGETS})

# Regenerates the MCAP and DDS seeds of fuzz/corpus/ (run from fuzz/); not a fuzz target.
add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE despin_mcap despin_dds_types)
