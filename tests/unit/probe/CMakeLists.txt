# unit.probe.*: tests for heli_probe (loop latency channels, run cost, stats JSON / samples CSV).
# heli_probe links heli_alloc_counter, so these executables count every operator new.
heli_add_test(unit.probe.loop_probe SOURCES test_loop_probe.cpp LIBS heli_probe)
heli_add_test(unit.probe.alloc_counter SOURCES test_alloc_counter.cpp LIBS heli_alloc_counter)
