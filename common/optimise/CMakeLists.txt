# despin_optimise: merit expressions, merit maps, jitter-aware map filters, aim selection and
# map pictures (paper §4.2, §5.2, §5.3; DESIGN §3 "Optimiser").
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)  # cmake/opencv/ on Debian
find_path(MUPARSER_INCLUDE_DIR muParser.h REQUIRED)
find_library(MUPARSER_LIBRARY muparser REQUIRED)

# The merit expression alone (muParser), so the scenario validator compiles and test-evaluates
# it at load without pulling in the tracer.
add_library(despin_merit_expression STATIC merit_expression.cpp)
target_include_directories(despin_merit_expression PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_include_directories(despin_merit_expression SYSTEM PRIVATE ${MUPARSER_INCLUDE_DIR})
target_link_libraries(despin_merit_expression PRIVATE ${MUPARSER_LIBRARY} despin_warnings)

add_library(despin_optimise STATIC
  merit_maps.cpp
  map_filters.cpp
  aim_optimiser.cpp
  map_pictures.cpp
)
target_include_directories(despin_optimise PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_include_directories(despin_optimise SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_include_directories(despin_optimise SYSTEM PRIVATE ${MUPARSER_INCLUDE_DIR})
target_link_libraries(despin_optimise
  PUBLIC despin_merit_expression despin_trace despin_geometry despin_physics ${OpenCV_LIBS}
  PRIVATE ${MUPARSER_LIBRARY} TBB::tbb despin_warnings)
