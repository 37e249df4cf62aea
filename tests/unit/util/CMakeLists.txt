heli_add_test(unit.util.enum_names SOURCES test_enum_names.cpp LIBS heli_util)
