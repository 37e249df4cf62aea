# heli_run: one run and its four roles (plant, sensors, controller, reference), each configured
# once from the run's inputs and stepped per plant step. heli-sim composes the four in one
# process; each DDS service wraps exactly one of them, so both fly the same objects.
file(GLOB heli_run_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(heli_run STATIC ${heli_run_sources})
target_include_directories(heli_run PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_run PUBLIC heli_model heli_control heli_sensors heli_scenario)
heli_target_warnings(heli_run)
