# The derived Foxglove channels (common/foxglove), fed with Fast DDS-serialized samples (an
find_package(nlohmann_json REQUIRED)
# independent CDR encoder) and a fixed mesh; the scene of a real scenario from its text.
despin_add_test(NAME test_foxglove SOURCES test_derived_channels.cpp test_scene_mesh.cpp
                LIBS despin_foxglove_scene despin_idl_fastdds fastrtps fastcdr nlohmann_json::nlohmann_json)
