# heli-sensors: the IMU / AHRS emulation as a DDS service.
add_executable(heli-sensors main.cpp sensors_app.cpp)
target_include_directories(heli-sensors PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heli-sensors PRIVATE heli_runtime heli_run)
heli_target_warnings(heli-sensors)
