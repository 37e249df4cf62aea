# heli-launch: starts heli-plant, heli-sensors, heli-controller and heli-supervisor as processes.
# heli_launch_progress: the live line's reading of heartbeats.csv (unit.launch.run_progress).
add_library(heli_launch_progress STATIC run_progress.cpp)
target_include_directories(heli_launch_progress PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heli_launch_progress PUBLIC heli_runtime)
heli_target_warnings(heli_launch_progress)
add_executable(heli-launch main.cpp launch_app.cpp)
target_link_libraries(heli-launch PRIVATE heli_launch_progress heli_runtime heli_report heli_cli)
heli_target_warnings(heli-launch)
