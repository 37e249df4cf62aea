# Unit tests of heli_study: one executable per unit.
heli_add_test(unit.study.study SOURCES test_study.cpp LIBS heli_study)
heli_add_test(unit.study.plan_yaml SOURCES test_plan_yaml.cpp LIBS heli_study)
heli_add_test(unit.study.study_report SOURCES test_study_report.cpp LIBS heli_study)
