# despin_forecast: the mission-scale response model (docs/forecast.md): the optimal-aim
# pulse response tabulated over the view direction in the body frame, built from the real
# optimiser and tracer, and its on-disk cache. No DDS, no scenario parsing (despin_scenario only
# for its FNV-1a hash).
#
# code_version.cpp is generated: a hash of every source the model's numbers depend on, so a
# cache written by other physics code is stale (code_version.cmake).
file(GLOB_RECURSE DESPIN_MODEL_SOURCES CONFIGURE_DEPENDS
  ${DESPIN_SOURCE_DIR}/common/physics/*.cpp ${DESPIN_SOURCE_DIR}/common/physics/*.hpp
  ${DESPIN_SOURCE_DIR}/common/geometry/*.cpp ${DESPIN_SOURCE_DIR}/common/geometry/*.hpp
  ${DESPIN_SOURCE_DIR}/common/trace/*.cpp ${DESPIN_SOURCE_DIR}/common/trace/*.hpp
  ${DESPIN_SOURCE_DIR}/common/optimise/*.cpp ${DESPIN_SOURCE_DIR}/common/optimise/*.hpp
  ${DESPIN_SOURCE_DIR}/common/forecast/response_*.cpp ${DESPIN_SOURCE_DIR}/common/forecast/response_*.hpp
  ${DESPIN_SOURCE_DIR}/common/forecast/roll_model.* ${DESPIN_SOURCE_DIR}/common/forecast/spin_frame.*)
list(SORT DESPIN_MODEL_SOURCES)
set(code_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/code_version.cpp)
set(code_version_list ${CMAKE_CURRENT_BINARY_DIR}/code_version_sources.txt)
file(WRITE ${code_version_list} "${DESPIN_MODEL_SOURCES}")
add_custom_command(OUTPUT ${code_version_cpp}
  COMMAND ${CMAKE_COMMAND} -DLIST=${code_version_list} -DOUT=${code_version_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/code_version.cmake
  DEPENDS ${DESPIN_MODEL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/code_version.cmake
  COMMENT "response model code version"
  VERBATIM)

add_library(despin_forecast STATIC
  response_grid.cpp
  response_builder.cpp
  response_cache.cpp
  roll_model.cpp
  spin_frame.cpp
  ${code_version_cpp}
)
target_include_directories(despin_forecast PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_forecast PUBLIC despin_optimise despin_trace despin_physics
                      PRIVATE despin_scenario despin_warnings)
