# heli_control: Han's fhan/fal, tracking differentiator, extended state observers, NLSEF and the
# three-channel ADRC of the reference paper (eqs 11-24), and the cascaded PID baseline behind the
# same AttitudeController interface. Pure library: Eigen + heli_math only;
# the controller's nominal helicopter model is its own struct, so this does not link heli_model.
add_library(heli_control STATIC
  src/han.cpp
  src/td.cpp
  src/eso.cpp
  src/nlsef.cpp
  src/adrc_channel.cpp
  src/controller_io.cpp
  src/adrc.cpp
  src/cascaded_pid.cpp
  src/controller.cpp
  src/presets.cpp
  src/validate_util.cpp)
target_include_directories(heli_control PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_control PUBLIC heli_math heli_util)
heli_target_warnings(heli_control)
