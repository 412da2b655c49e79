# despin_add_test(NAME name SOURCES ... LIBS ...)
# One GoogleTest program per library, registered with CTest; working directory is the
# source tree so tests can read deploy/, meshes/ and tests/data/ by relative path.
function(despin_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main despin_warnings)
  target_compile_definitions(${T_NAME} PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${DESPIN_SOURCE_DIR}
                       PROPERTIES TIMEOUT 600)
endfunction()
