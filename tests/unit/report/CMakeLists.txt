# unit.report.out_dir: the output folder check and the removal of a tool's own earlier files.
heli_add_test(unit.report.out_dir SOURCES test_out_dir.cpp LIBS heli_report)
# unit.report.results_table: the terminal table of a run's results, read from its summary.json.
heli_add_test(unit.report.results_table SOURCES test_results_table.cpp LIBS heli_report)
