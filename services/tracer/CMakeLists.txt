despin_add_service(NAME tracer SOURCES tracer_service.cpp)
