# heli_cli: what the offline command-line tools share (logger, terminal progress bar).
add_library(heli_cli STATIC cli_log.cpp progress.cpp)
target_include_directories(heli_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heli_cli PUBLIC spdlog::spdlog heli_util)
heli_target_warnings(heli_cli)
