# heli-microbench smoke test: every benchmark runs once (tiny --benchmark_min_time) and reports
# sane JSON. No timing thresholds. Only with HELI_BUILD_BENCHMARKS=ON (tests/CMakeLists.txt).
heli_add_test(bench.microbench_smoke SOURCES test_microbench_smoke.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_bench_microbench_smoke heli-microbench)
if(HELI_BUILD_SERVICES)
  # heli-microbench then also holds the serialisation benchmarks (services/bench/CMakeLists.txt).
  target_compile_definitions(test_bench_microbench_smoke PRIVATE HELI_MICROBENCH_SERIALISATION=1)
endif()
