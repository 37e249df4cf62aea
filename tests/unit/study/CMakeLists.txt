# Unit tests of heli_study: one executable per unit.
heli_add_unit_tests(study LIBS heli_study UNITS study plan_yaml study_report)
