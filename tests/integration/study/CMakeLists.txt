# integration.study.report: heli-study on a tiny plan; every number of report.md's tables is
# recomputed from runs.csv by the checker, and the files and figures the report names exist.
add_test(NAME integration.study.report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
                 --heli-study $<TARGET_FILE:heli-study>
                 --study ${CMAKE_CURRENT_SOURCE_DIR}/tiny.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/tiny)
set_tests_properties(integration.study.report PROPERTIES TIMEOUT 600
                     LABELS integration.study.report)
