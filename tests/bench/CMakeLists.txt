# heli-microbench smoke test: every benchmark runs once (tiny --benchmark_min_time) and reports
# sane JSON. No timing thresholds. Only with HELI_BUILD_BENCHMARKS=ON, which the sanitizer builds
# leave off: timings under a sanitizer mean nothing, and the code it times runs there in the unit
# tests. The two script tests below need nothing built and run in every build.
if(HELI_BUILD_BENCHMARKS)
  heli_add_test(bench.microbench_smoke SOURCES test_microbench_smoke.cpp
                LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_bench_microbench_smoke heli-microbench)
  if(HELI_BUILD_SERVICES)
    # heli-microbench then also holds the serialisation benchmarks (services/bench/CMakeLists.txt).
    target_compile_definitions(test_bench_microbench_smoke PRIVATE HELI_MICROBENCH_SERIALISATION=1)
  endif()
endif()

# heli-bench's figure script (services/latency_bench/plot_bench.py) on a synthetic output folder
# its generator writes: three PNGs, and exit 1 naming a broken bench.json. Python, run by
# Debian's /usr/bin/python3 as heli-bench runs it; skipped (77) if that lacks matplotlib.
add_test(NAME bench.plot_bench
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_bench_test.py
                 ${CMAKE_SOURCE_DIR}/services/latency_bench/plot_bench.py)
set_tests_properties(bench.plot_bench PROPERTIES TIMEOUT 600 LABELS "bench.plot_bench"
                                                 SKIP_RETURN_CODE 77)

# The per-thread cost script (services/latency_bench/thread_cost.py, README Benchmarks) against
# stand-in processes named like the services: a spinning one reads as CPU, a sleeping one not.
add_test(NAME bench.thread_cost
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/thread_cost_test.py
                 ${CMAKE_SOURCE_DIR}/services/latency_bench/thread_cost.py)
set_tests_properties(bench.thread_cost PROPERTIES TIMEOUT 300 LABELS "bench.thread_cost")
