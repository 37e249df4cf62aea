# heli_sim: the closed loop (plant + sensors + ADRC + disturbances) and its summary, one step at
# a time. heli-sim drives it in one process; the DDS services call the same pieces in the same
# order, so in-process and distributed runs agree.
add_library(heli_sim STATIC src/closed_loop.cpp src/summary.cpp src/series_spill.cpp)
target_include_directories(heli_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_sim PUBLIC heli_model heli_control heli_sensors heli_scenario heli_metrics)
heli_target_warnings(heli_sim)
