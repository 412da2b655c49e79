add_executable(despin-jitter main.cpp jitter_service.cpp)
target_link_libraries(despin-jitter PRIVATE despin_service_kit despin_warnings)
set_target_properties(despin-jitter PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
