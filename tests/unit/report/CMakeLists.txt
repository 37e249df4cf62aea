# unit.report.out_dir: the output folder check and the removal of a tool's own earlier files.
heli_add_test(unit.report.out_dir SOURCES test_out_dir.cpp LIBS heli_report)
