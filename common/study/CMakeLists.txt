# heli_study: the control study (controllers x cells x Monte Carlo seeds over sim::ClosedLoop,
# in parallel), its aggregation and its report. Offline: allocates and may throw freely.
add_library(heli_study STATIC src/study.cpp src/plan_yaml.cpp src/study_report.cpp)
target_include_directories(heli_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(heli_study PUBLIC heli_sim heli_config heli_report heli_util nlohmann_json::nlohmann_json
                                        Threads::Threads)
target_compile_definitions(heli_study PRIVATE
  HELI_STUDY_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_study.py")
heli_target_warnings(heli_study)
