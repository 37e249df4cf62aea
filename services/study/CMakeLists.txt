# heli-study: the control-quality study (controllers x scenarios x seeds) and its report.
add_executable(heli-study main.cpp)
target_link_libraries(heli-study PRIVATE heli_study heli_report heli_cli CLI11::CLI11)
target_compile_definitions(heli-study PRIVATE HELI_DEPLOY_DIR="${HELI_DEPLOY_DIR}")
heli_target_warnings(heli-study)
