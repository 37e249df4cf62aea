# heli-microbench: Google Benchmark timings of the compute parts (targets:
# ADRC three-channel step <= 200 ns, plant RK4 step <= 5 us, paper scenario >= 200x real time).
find_package(benchmark REQUIRED)
add_executable(heli-microbench micro_compute.cpp)
target_link_libraries(heli-microbench PRIVATE heli_config heli_sim benchmark::benchmark)
target_compile_definitions(heli-microbench PRIVATE HELI_DEPLOY_DIR="${HELI_DEPLOY_DIR}")
heli_target_warnings(heli-microbench)

# --- CDR serialisation microbenchmarks (micro_serialise.cpp) ------------------------------------
# Serialise/deserialise each loop message through its generated PubSubType; they need Fast DDS,
# so they are part of heli-microbench only with the services (heli_dds brings heli_idl).
if(HELI_BUILD_SERVICES)
  target_sources(heli-microbench PRIVATE micro_serialise.cpp)
  target_link_libraries(heli-microbench PRIVATE heli_dds)
endif()
