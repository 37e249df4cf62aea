# heli_report: writes a run's recording (CSV and MCAP), its summary (summary.json) and its plots.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(heli_report STATIC src/csv_writer.cpp src/summary_json.cpp src/plots.cpp src/stream.cpp
  src/out_dir.cpp src/results_table.cpp src/mcap_writer.cpp src/mcap_recording.cpp)
target_include_directories(heli_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heli_report PUBLIC heli_sim nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::ZSTD)
target_compile_definitions(heli_report PRIVATE
  HELI_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_run.py")
heli_target_warnings(heli_report)
