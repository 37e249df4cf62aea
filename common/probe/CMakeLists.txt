# heli_alloc_counter: replaces the global operator new / delete with counting versions, so it
# ends up in executables only (the services, heli-bench, the tests that prove a loop allocates
# nothing); a program gets one definition because it is one static library.
add_library(heli_alloc_counter STATIC src/alloc_counter.cpp)
target_include_directories(heli_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
heli_target_warnings(heli_alloc_counter)

# heli_probe: loop instrumentation of the services and benchmarks, without DDS: preallocated
# latency sample channels, process cost (CPU time, peak RSS, allocations) and their JSON / CSV.
add_library(heli_probe STATIC src/loop_probe.cpp src/latency_json.cpp)
target_include_directories(heli_probe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_probe PUBLIC heli_metrics heli_alloc_counter nlohmann_json::nlohmann_json)
heli_target_warnings(heli_probe)
