# heli_sensors: IMU (gyro, accelerometer) and AHRS (attitude) emulation with noise, bias,
# quantisation, saturation, sample-and-hold, delay and dropout. Eigen + heli_math only.
add_library(heli_sensors STATIC
  src/noise.cpp
  src/sensor_config.cpp
  src/sensor_suite.cpp)
target_include_directories(heli_sensors PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_sensors PUBLIC heli_math)
heli_target_warnings(heli_sensors)
