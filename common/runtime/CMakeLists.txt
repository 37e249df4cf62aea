# heli_runtime: what every DDS service process shares (HELI_BUILD_SERVICES=ON only): the common
# command line, logger set-up, heartbeat publishing, loop period statistics, a realtime pacer,
# the mode-command follower and the --stats output of the loop probe. Service layer: may use
# CLI11, spdlog and Fast DDS (via heli_dds).
add_library(heli_runtime STATIC
  src/options.cpp
  src/logging.cpp
  src/heartbeat.cpp
  src/loop_stats.cpp
  src/pacer.cpp
  src/mode_follower.cpp
  src/single_writer.cpp
  src/service_loop.cpp
  src/service_main.cpp
  src/stats.cpp
  src/process.cpp
  src/security_material.cpp)
target_include_directories(heli_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_runtime PUBLIC heli_dds heli_config heli_probe heli_report heli_util CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(heli_runtime PRIVATE HELI_DEPLOY_DIR_DEFAULT="${HELI_DEPLOY_DIR}"
                           HELI_SECURITY_DIR_DEFAULT="${HELI_SECURITY_DIR}")
heli_target_warnings(heli_runtime)
