# heli_sim: the closed loop of heli/run's four roles in one process, and a run's summary. The DDS
# services wrap the same roles one each, so in-process and distributed runs agree.
add_library(heli_sim STATIC src/closed_loop.cpp src/summary.cpp src/series_spill.cpp)
target_include_directories(heli_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_sim PUBLIC heli_run heli_metrics PRIVATE heli_util)
heli_target_warnings(heli_sim)
