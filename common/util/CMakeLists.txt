add_library(heli_util INTERFACE)
target_include_directories(heli_util INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
