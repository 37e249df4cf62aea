heli_add_test(unit.scenario.reference SOURCES test_reference.cpp LIBS heli_scenario)
heli_add_test(unit.scenario.scenario SOURCES test_scenario.cpp LIBS heli_scenario)
