despin_add_service(NAME twin SOURCES twin_service.cpp twin_checkpoint.cpp LIBS despin_estimation)
