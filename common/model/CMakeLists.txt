# heli_model: helicopter parameters, force/moment build-up, x_dot = f(x, u), plant stepping,
# trim and scenario disturbances. Pure library: Eigen + standard library + heli_math.
add_library(heli_model STATIC
  src/params.cpp
  src/forces.cpp
  src/dynamics.cpp
  src/trim.cpp
  src/plant.cpp
  src/disturbance.cpp)
target_include_directories(heli_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_model PUBLIC heli_math)
heli_target_warnings(heli_model)
