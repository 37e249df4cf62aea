add_library(heli_math INTERFACE)
target_include_directories(heli_math INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_math INTERFACE Eigen3::Eigen)
