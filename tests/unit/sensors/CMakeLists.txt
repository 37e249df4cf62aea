# unit.sensors.*: tests for heli_sensors.
heli_add_unit_tests(sensors LIBS heli_sensors UNITS noise sensor_suite)
