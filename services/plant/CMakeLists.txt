despin_add_service(NAME plant SOURCES plant_service.cpp plant_journal.cpp closed_loop_command.cpp LIBS despin_runs despin_outputs)
