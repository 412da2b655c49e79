despin_add_test(NAME test_optimise
  SOURCES test_merit_expression.cpp test_merit_maps.cpp test_map_filters.cpp
          test_aim_optimiser.cpp test_map_pictures.cpp
  LIBS despin_optimise TBB::tbb)
