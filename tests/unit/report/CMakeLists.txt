# unit.report.out_dir: the output folder check and the removal of a tool's own earlier files.
heli_add_test(unit.report.out_dir SOURCES test_out_dir.cpp LIBS heli_report)
# unit.report.results_table: the terminal table of a run's results, read from its summary.json.
heli_add_test(unit.report.results_table SOURCES test_results_table.cpp LIBS heli_report)
# unit.report.mcap_writer: the MCAP file's records, offsets and CRCs as the spec lays them out.
heli_add_test(unit.report.mcap_writer SOURCES test_mcap_writer.cpp LIBS heli_report)
# unit.report.mcap_recording: a row's JSON messages and their schemas.
heli_add_test(unit.report.mcap_recording SOURCES test_mcap_recording.cpp LIBS heli_report)
# unit.report.csv_writer: timeseries.csv's rows byte for byte as printf prints them.
heli_add_test(unit.report.csv_writer SOURCES test_csv_writer.cpp LIBS heli_report)
