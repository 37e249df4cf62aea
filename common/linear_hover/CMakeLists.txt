# heli_linear_hover: a second, independent plant model — the helicopter's attitude dynamics
# linearised about hover, with its own parameter set. It shares no code with heli_model (only
# heli_math), so a run that flies it proves that sensors, controller and supervisor depend on
# the plant contract (docs/hil-contract.md) and not on the nonlinear model.
add_library(heli_linear_hover STATIC src/linear_hover.cpp)
target_include_directories(heli_linear_hover PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_linear_hover PUBLIC heli_math)
heli_target_warnings(heli_linear_hover)
