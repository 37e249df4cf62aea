# heli-controller: the three-channel ADRC as a DDS service.
add_executable(heli-controller main.cpp controller_app.cpp)
target_include_directories(heli-controller PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heli-controller PRIVATE heli_runtime heli_run)
heli_target_warnings(heli-controller)
