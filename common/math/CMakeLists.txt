add_library(heli_math INTERFACE)
target_include_directories(heli_math INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_math INTERFACE Eigen3::Eigen)
