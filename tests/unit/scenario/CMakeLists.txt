heli_add_unit_tests(scenario LIBS heli_scenario UNITS reference scenario)
