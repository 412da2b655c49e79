# despin_log: whole lines on a stderr shared by the processes of a run.
add_library(despin_log STATIC stderr_lines.cpp)
target_include_directories(despin_log PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_log PRIVATE despin_warnings)
