despin_add_service(NAME twin SOURCES twin_service.cpp twin_checkpoint.cpp twin_journal.cpp twin_closed_loop.cpp slot_misses.cpp LIBS despin_estimation)
