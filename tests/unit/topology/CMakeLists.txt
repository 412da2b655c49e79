despin_add_test(NAME test_topology SOURCES test_topology.cpp LIBS despin_topology)
