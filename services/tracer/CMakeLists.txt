add_executable(despin-tracer main.cpp tracer_service.cpp)
target_link_libraries(despin-tracer PRIVATE despin_service_kit despin_warnings)
set_target_properties(despin-tracer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
