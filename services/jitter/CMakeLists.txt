despin_add_service(NAME jitter SOURCES jitter_service.cpp)
