add_executable(despin-optimiser main.cpp optimiser_service.cpp)
target_link_libraries(despin-optimiser PRIVATE despin_service_kit despin_warnings)
set_target_properties(despin-optimiser PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
