# unit.math.*: tests for the heli_math headers.
heli_add_unit_tests(math LIBS heli_math UNITS rotation rk4 random)
