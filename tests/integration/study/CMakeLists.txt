# integration.study.report: heli-study on a tiny plan; every number of report.md's tables is
# recomputed from runs.csv by the checker, and the files and figures the report names exist.
add_test(NAME integration.study.report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
                 --heli-study $<TARGET_FILE:heli-study>
                 --study ${CMAKE_CURRENT_SOURCE_DIR}/tiny.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/tiny)
set_tests_properties(integration.study.report PROPERTIES TIMEOUT 600
                     LABELS integration.study.report)

# integration.study.resume: Ctrl-C keeps the runs begun (exit 130), --resume completes the
# study to the runs.csv of an uninterrupted one, byte for byte.
add_test(NAME integration.study.resume
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.py
                 $<TARGET_FILE:heli-study> ${CMAKE_CURRENT_SOURCE_DIR}/tiny.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/resume)
set_tests_properties(integration.study.resume PROPERTIES TIMEOUT 600
                     LABELS integration.study.resume)
