# Target model generator. The generated OBJ/MTL files are committed; regenerate with
#   cmake --build <build> --target regenerate_meshes
add_executable(make_meshes generator/make_meshes.cpp)
target_link_libraries(make_meshes PRIVATE despin_geometry despin_warnings)
add_custom_target(regenerate_meshes
  COMMAND make_meshes --out ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Regenerating the target models under meshes/")
if(DESPIN_BUILD_TESTS)
  # The committed models must be exactly what the generator writes.
  add_test(NAME meshes_match_generator COMMAND make_meshes --check ${CMAKE_CURRENT_SOURCE_DIR})
endif()
