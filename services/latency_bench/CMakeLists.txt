# heli-bench: the latency benchmarks (issue 4). So far the raw baselines: plain UDP and Fast DDS
# ping-pong between two processes of this host, per transport and rate.
add_executable(heli-bench heli_bench.cpp ping_pong.cpp)
target_link_libraries(heli-bench PRIVATE heli_dds heli_metrics nlohmann_json::nlohmann_json)
target_compile_definitions(heli-bench PRIVATE HELI_DEPLOY_DIR_DEFAULT="${HELI_DEPLOY_DIR}")
heli_target_warnings(heli-bench)
