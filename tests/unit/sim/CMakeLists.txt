heli_add_test(unit.sim.summary SOURCES test_summary.cpp LIBS heli_sim)
heli_add_test(unit.sim.series_spill SOURCES test_series_spill.cpp LIBS heli_sim)
