# heli_scenario: what a run asks for (duration, rates, references, disturbances, mismatch,
# pass criteria) and the reference-signal generator. Pure data + math, no I/O.
add_library(heli_scenario STATIC src/reference.cpp src/scenario.cpp)
target_include_directories(heli_scenario PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_scenario PUBLIC heli_math heli_util)
heli_target_warnings(heli_scenario)
