# unit.linear_hover.*: the independent linear hover model.
heli_add_test(unit.linear_hover.linear_hover SOURCES test_linear_hover.cpp LIBS heli_linear_hover)
