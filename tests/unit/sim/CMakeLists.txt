heli_add_unit_tests(sim LIBS heli_sim UNITS summary series_spill)
