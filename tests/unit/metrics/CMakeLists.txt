# unit.metrics.*: tests for heli_metrics.
heli_add_test(unit.metrics.statistics SOURCES test_statistics.cpp LIBS heli_metrics)
heli_add_test(unit.metrics.step_metrics SOURCES test_step_metrics.cpp LIBS heli_metrics)
heli_add_test(unit.metrics.disturbance_metrics SOURCES test_disturbance_metrics.cpp LIBS heli_metrics)
heli_add_test(unit.metrics.latency SOURCES test_latency.cpp LIBS heli_metrics)
