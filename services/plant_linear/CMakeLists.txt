# heli-plant-linear: a second, independent plant process written against docs/hil-contract.md
# the way a hardware bridge would be: the linear hover model (heli_linear_hover) in place of
# servos and an IMU. The sensors, controller and supervisor run unchanged.
add_executable(heli-plant-linear main.cpp linear_plant_app.cpp)
target_include_directories(heli-plant-linear PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heli-plant-linear PRIVATE heli_runtime heli_run heli_linear_hover heli_config)
target_compile_definitions(heli-plant-linear PRIVATE HELI_DEPLOY_DIR_DEFAULT="${HELI_DEPLOY_DIR}")
heli_target_warnings(heli-plant-linear)
