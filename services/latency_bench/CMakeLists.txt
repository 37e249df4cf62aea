# heli-bench: the latency benchmarks: the raw baselines (plain UDP and Fast DDS
# ping-pong between two processes of this host, per transport and rate) and the distributed
# system itself (heli-launch per transport, rate and clock mode, each service's loop probe),
# compared in one run; plots with plot_bench.py.
add_executable(heli-bench heli_bench.cpp baseline_figures.cpp bench_md.cpp ping_pong.cpp system_runs.cpp)
target_link_libraries(heli-bench PRIVATE heli_dds heli_runtime heli_probe heli_report heli_cli
                                         nlohmann_json::nlohmann_json)
target_compile_definitions(heli-bench PRIVATE
  HELI_DEPLOY_DIR_DEFAULT="${HELI_DEPLOY_DIR}"
  HELI_SECURITY_DIR_DEFAULT="${HELI_SECURITY_DIR}"
  HELI_BENCH_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_bench.py")
heli_target_warnings(heli-bench)
