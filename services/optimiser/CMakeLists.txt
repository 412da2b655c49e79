despin_add_service(NAME optimiser SOURCES optimiser_service.cpp)
