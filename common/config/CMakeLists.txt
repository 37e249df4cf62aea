# heli_config: YAML loaders. Parses files with YamlNode, builds the libraries' parameter
# structs and runs their validate(); the only library here that knows yaml-cpp.
file(GLOB heli_config_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(heli_config STATIC ${heli_config_sources})
target_include_directories(heli_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heli_config PUBLIC yaml-cpp heli_model heli_linear_hover heli_control heli_sensors heli_scenario)
target_link_libraries(heli_config PUBLIC heli_run heli_util)
target_compile_definitions(heli_config PRIVATE HELI_DEPLOY_DIR="${HELI_DEPLOY_DIR}")
heli_target_warnings(heli_config)
