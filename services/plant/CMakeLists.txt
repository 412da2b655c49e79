add_executable(despin-plant main.cpp closed_loop_command.cpp plant_service.cpp ../twin/measurement_wire.cpp)
target_link_libraries(despin-plant PRIVATE despin_service_kit despin_mission despin_warnings)
set_target_properties(despin-plant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
