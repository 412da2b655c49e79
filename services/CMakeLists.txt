add_subdirectory(despin)
