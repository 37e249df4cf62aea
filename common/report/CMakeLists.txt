# heli_report: writes a run's recording (CSV), its summary (summary.json) and its plots.
add_library(heli_report STATIC src/csv_writer.cpp src/summary_json.cpp src/plots.cpp src/stream.cpp
  src/out_dir.cpp src/results_table.cpp)
target_include_directories(heli_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_report PUBLIC heli_sim nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(heli_report PRIVATE
  HELI_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_run.py")
heli_target_warnings(heli_report)
