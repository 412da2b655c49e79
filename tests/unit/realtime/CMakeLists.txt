# The machine latency probe and the classing of deadline misses against its stalls (docs/hil.md).
despin_add_test(NAME test_realtime SOURCES test_latency_probe.cpp LIBS despin_realtime)
