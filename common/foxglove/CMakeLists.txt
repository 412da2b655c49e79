# despin_foxglove: the derived Foxglove channels (FrameTransform, SceneUpdate, Log as JSON with
# @foxglove/schemas' JSON Schemas, embedded at configure time from schemas/, which
# tests/console/dump-foxglove-schemas.mjs writes from the npm package). No DDS.
foreach(_t FrameTransform SceneUpdate Log)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schemas/foxglove.${_t}.json)
endforeach()
file(READ schemas/foxglove.FrameTransform.json FOX_FRAME_TRANSFORM)
file(READ schemas/foxglove.SceneUpdate.json FOX_SCENE_UPDATE)
file(READ schemas/foxglove.Log.json FOX_LOG)
configure_file(foxglove_schemas.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/foxglove_schemas.hpp @ONLY)

# The messages and the channel logic alone (unit-tested with a fixed mesh).
add_library(despin_foxglove STATIC despin_cdr.cpp foxglove_messages.cpp derived_channels.cpp)
target_include_directories(despin_foxglove PUBLIC ${DESPIN_SOURCE_DIR}/common PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(despin_foxglove PRIVATE despin_warnings)
# The scene of an announced scenario: the scenario loader and the cores' target placement.
add_library(despin_foxglove_scene STATIC scene_mesh.cpp)
target_link_libraries(despin_foxglove_scene PUBLIC despin_foxglove despin_mission_cores despin_scenario PRIVATE despin_warnings)
