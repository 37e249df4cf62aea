# heli-supervisor: lifecycle, failsafe watch, reference publisher and recorder of a distributed run.
add_executable(heli-supervisor main.cpp supervisor_app.cpp supervisor_options.cpp health_watch.cpp loop_endpoints.cpp run_report.cpp recorder.cpp heartbeat_log.cpp)
target_link_libraries(heli-supervisor PRIVATE heli_runtime heli_dds heli_config heli_sim heli_util heli_report heli_cli
                      heli_sim nlohmann_json::nlohmann_json)
heli_target_warnings(heli-supervisor)
