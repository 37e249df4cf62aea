# unit.sensors.*: tests for heli_sensors.
heli_add_test(unit.sensors.noise SOURCES test_noise.cpp LIBS heli_sensors)
heli_add_test(unit.sensors.sensor_suite SOURCES test_sensor_suite.cpp LIBS heli_sensors)
