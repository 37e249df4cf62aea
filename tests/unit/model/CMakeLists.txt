# unit.model.*: one test executable per heli_model unit.
heli_add_unit_tests(model LIBS heli_model UNITS params forces dynamics trim plant disturbance)
