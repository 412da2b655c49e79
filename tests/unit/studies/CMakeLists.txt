despin_add_test(NAME test_studies SOURCES test_compare.cpp LIBS despin_studies)
