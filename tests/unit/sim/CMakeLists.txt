heli_add_test(unit.sim.summary SOURCES test_summary.cpp LIBS heli_sim)
