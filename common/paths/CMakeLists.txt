# despin_paths: the run-time data directory (share/despin beside the binary's bin/).
add_library(despin_paths STATIC share_dir.cpp)
target_include_directories(despin_paths PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_paths PRIVATE despin_warnings)
