# heli-sim: plant + sensors + ADRC in one process, deterministic, as fast as the machine allows.
add_executable(heli-sim main.cpp progress.cpp)
target_link_libraries(heli-sim PRIVATE heli_config heli_report CLI11::CLI11 spdlog::spdlog)
heli_target_warnings(heli-sim)
