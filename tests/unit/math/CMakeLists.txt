# unit.math.*: tests for the heli_math headers.
heli_add_test(unit.math.rotation SOURCES test_rotation.cpp LIBS heli_math)
heli_add_test(unit.math.rk4 SOURCES test_rk4.cpp LIBS heli_math)
heli_add_test(unit.math.random SOURCES test_random.cpp LIBS heli_math)
