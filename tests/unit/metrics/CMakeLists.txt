# unit.metrics.*: tests for heli_metrics.
heli_add_unit_tests(metrics LIBS heli_metrics
                    UNITS statistics step_metrics disturbance_metrics latency)
