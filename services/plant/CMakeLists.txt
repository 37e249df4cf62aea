# heli-plant: the simulated helicopter as a DDS service.
add_executable(heli-plant main.cpp plant_app.cpp)
target_include_directories(heli-plant PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heli-plant PRIVATE heli_runtime heli_run)
heli_target_warnings(heli-plant)
