# Closed-loop tests: whole runs of shipped scenarios, asserting the issue's targets with margins.
heli_add_test(integration.sim.paper SOURCES test_paper.cpp LIBS heli_config heli_sim)
heli_add_test(integration.sim.disturbance SOURCES test_disturbance.cpp LIBS heli_config heli_sim)
heli_add_test(integration.sim.mismatch SOURCES test_mismatch.cpp LIBS heli_config heli_sim)
heli_add_test(integration.sim.determinism SOURCES test_determinism.cpp LIBS heli_config heli_sim)
heli_add_test(integration.sim.no_alloc SOURCES test_no_alloc.cpp
              LIBS heli_config heli_sim heli_alloc_counter)
heli_add_test(integration.sim.cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
# integration.tools.plot_run: the run plots drawn from a real heli-sim folder; an all-NaN panel
# refused by name.
add_test(NAME integration.tools.plot_run
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_run_test.py
                 ${CMAKE_BINARY_DIR}/bin/heli-sim ${CMAKE_SOURCE_DIR}/common/report/plot_run.py
                 ${HELI_DEPLOY_DIR} ${CMAKE_BINARY_DIR}/integration.tools.plot_run)
set_tests_properties(integration.tools.plot_run PROPERTIES TIMEOUT 300
                                                           LABELS "integration.tools.plot_run")
add_dependencies(test_integration_sim_cli heli-sim)
# integration.tools.mcap_read: recording.mcap of heli-sim --mcap and of a heli-launch run, read by
# @mcap/core (npm, installed into build/node by tests/run.sh) and compared with timeseries.csv.
add_test(NAME integration.tools.mcap_read
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mcap/mcap_read_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${HELI_DEPLOY_DIR} ${CMAKE_BINARY_DIR}/integration.tools.mcap_read
                 ${CMAKE_SOURCE_DIR}/build/node)
set_tests_properties(integration.tools.mcap_read PROPERTIES TIMEOUT 300
                     LABELS "integration.tools.mcap_read" RESOURCE_LOCK heli_dev_shm)
heli_dds_sanitizer_env(integration.tools.mcap_read)

heli_add_test(integration.sim.ablation SOURCES test_ablation.cpp LIBS heli_config heli_sim)
if(HELI_BUILD_SERVICES)
  # integration.tools.outputs: every tool's bad option (exit 1), unwritable --out (exit 4),
  # stale results removed, heli-launch showing a service's error line.
  heli_add_test(integration.tools.outputs SOURCES test_tool_outputs.cpp)
  add_dependencies(test_integration_tools_outputs heli-sim heli-launch heli-supervisor heli-study
                   heli-bench heli-plant heli-sensors heli-controller heli-plant-linear)
  heli_dds_sanitizer_env(integration.tools.outputs)  # it starts DDS services
  # ... whose /dev/shm files another DDS test's before/after comparison must not see.
  set_tests_properties(integration.tools.outputs PROPERTIES RESOURCE_LOCK heli_dev_shm)
endif()
