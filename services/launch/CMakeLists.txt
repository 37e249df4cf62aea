# heli-launch: starts heli-plant, heli-sensors, heli-controller and heli-supervisor as processes.
add_executable(heli-launch main.cpp launch_app.cpp)
target_link_libraries(heli-launch PRIVATE heli_runtime heli_report heli_cli)
heli_target_warnings(heli-launch)
