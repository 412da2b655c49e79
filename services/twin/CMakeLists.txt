despin_add_service(NAME twin SOURCES twin_service.cpp LIBS despin_estimation)
