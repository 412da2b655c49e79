despin_add_test(NAME test_geometry
  SOURCES
    test_mass_properties.cpp
    test_mesh_loader.cpp
    test_mesh_guards.cpp
    test_gltf_check.cpp
    test_obj_reader.cpp
    test_embree_scene.cpp
    test_mesh_report.cpp
    test_target_models.cpp
    geometry_test_support.cpp
  LIBS despin_geometry)
