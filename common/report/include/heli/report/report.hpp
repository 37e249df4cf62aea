#pragma once
// The files of a run: timeseries.csv, summary.json and PNG plots, all in one folder.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "heli/sim/closed_loop.hpp"
#include "heli/sim/summary.hpp"

namespace heli::report {

/// The CSV header: SI units in every column name (angles [rad], rates [rad/s], U [rad/s^2]).
std::vector<std::string> csv_columns();

/// The header line of timeseries.csv, newline included.
std::string csv_header_line();
/// Room one formatted row needs [bytes] (48 numbers of at most 16 characters and a comma).
constexpr std::size_t kCsvRowMax = 1024;
/// Formats one row of timeseries.csv, newline included, into buf[0..n); returns its length, 0
/// if it does not fit. No allocation.
std::size_t format_csv_row(const sim::Row& r, char* buf, std::size_t n) noexcept;

/// Writes rows as CSV. Throws std::runtime_error naming the file if it cannot be written.
void write_csv(const std::string& path, const std::vector<sim::Row>& rows);

/// summary.json content: per channel roll/pitch/yaw metrics and the top-level run figures.
nlohmann::json summary_to_json(const sim::RunSummary& s);
void write_json(const std::string& path, const nlohmann::json& j);

/// Runs the plot script (/usr/bin/python3 with matplotlib) on a run folder. Returns the
/// script's exit code; a missing python or matplotlib gives a non-zero code and a message in
/// `error`, and leaves the CSV and summary untouched.
int write_plots(const std::string& run_dir, std::string& error);

/// Runs /usr/bin/python3 SCRIPT ARGS... without a shell and waits. SCRIPT is the value of the
/// environment variable `env_override` when set and not empty, else `compiled_in`. Returns the
/// exit code (127: no python); `error` says what failed.
int run_python_script(const char* env_override, const std::string& compiled_in,
                      const std::vector<std::string>& args, std::string& error);

}  // namespace heli::report
