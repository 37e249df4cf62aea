# heli-bench smoke test (domain 116): --quick runs and its JSON is complete and sane.
heli_add_test(integration.bench.heli_bench_quick SOURCES test_heli_bench_quick.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_integration_bench_heli_bench_quick heli-bench heli-launch heli-plant heli-sensors
                 heli-controller heli-supervisor heli_security_material)
set_tests_properties(integration.bench.heli_bench_quick PROPERTIES RESOURCE_LOCK heli_dev_shm)
heli_dds_sanitizer_env()
