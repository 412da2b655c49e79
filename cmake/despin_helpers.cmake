# despin_add_test(NAME name SOURCES ... LIBS ... [TIMEOUT seconds])
# One GoogleTest program per library, registered with CTest; working directory is the
# source tree so tests can read deploy/, meshes/ and tests/data/ by relative path.
function(despin_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main despin_warnings)
  target_compile_definitions(${T_NAME} PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${DESPIN_SOURCE_DIR}
                       PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()

# despin_add_service(NAME twin SOURCES ... [LIBS ...])
# A service process: its adapter as a library despin_<name>_service (so the kit's tester
# drives it in one process) and the executable despin-<name> of main.cpp, in bin/.
function(despin_add_service)
  cmake_parse_arguments(S "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_library(despin_${S_NAME}_service STATIC ${S_SOURCES})
  target_include_directories(despin_${S_NAME}_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(despin_${S_NAME}_service PUBLIC despin_service_kit ${S_LIBS} PRIVATE despin_warnings)
  add_executable(despin-${S_NAME} main.cpp)
  target_link_libraries(despin-${S_NAME} PRIVATE despin_${S_NAME}_service despin_warnings)
  set_target_properties(despin-${S_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS despin-${S_NAME} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# despin_add_program(NAME despin-recorder SOURCES main.cpp LIBS ...): a program in bin/, installed.
function(despin_add_program)
  cmake_parse_arguments(P "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${P_NAME} ${P_SOURCES})
  target_link_libraries(${P_NAME} PRIVATE ${P_LIBS} despin_log despin_warnings)
  set_target_properties(${P_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${P_NAME} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
