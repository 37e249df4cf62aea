# heli_metrics: offline metrics of recorded signals (RMS, percentiles, step response,
# disturbance recovery, IAE). Standard library + heli_math only.
add_library(heli_metrics STATIC
  src/statistics.cpp
  src/step_metrics.cpp
  src/latency.cpp)
target_include_directories(heli_metrics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_metrics PUBLIC heli_math)
heli_target_warnings(heli_metrics)
