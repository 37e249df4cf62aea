# heli-sim: plant + sensors + ADRC in one process, deterministic, as fast as the machine allows.
add_executable(heli-sim main.cpp)
target_link_libraries(heli-sim PRIVATE heli_config heli_report heli_cli CLI11::CLI11)
heli_target_warnings(heli-sim)
