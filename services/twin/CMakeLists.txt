add_executable(despin-twin main.cpp twin_service.cpp measurement_wire.cpp)
target_link_libraries(despin-twin PRIVATE despin_service_kit despin_warnings)
set_target_properties(despin-twin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
