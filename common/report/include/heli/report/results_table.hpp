#pragma once
// The few lines a run ends with on the terminal: per channel the figures an engineer looks at
// first, each criterion's pass or FAIL, the verdict, how the run ended and where its files are.
// Read from summary.json (heli-sim's or heli-supervisor's), so the table says exactly what the
// file says.
#include <nlohmann/json.hpp>
#include <string>

namespace heli::report {

/// Decimals a table cell shows for a metric by its unit: [%] 2, [s] and [deg] 3.
int table_decimals(const std::string& metric);

/// The results table of the run whose summary.json is `summary` and whose files are in
/// `out_dir`. Rows: overshoot [%], 2 % settling [s], steady-state error [deg], ESO rms error
/// [deg], then every other metric the scenario has criteria on; columns roll, pitch, yaw. A cell
/// with a criterion reads "VALUE (<=MAX) pass" (or FAIL); "-" where the figure does not exist (no
/// step, never settled). Then the verdict (each missed criterion with the event it came from),
/// the status (completed; diverged or aborted with the reason), the loop's counters, and the
/// plots and logs present in out_dir. Never throws on a summary with fields missing: what is
/// missing shows as "-".
std::string results_table(const nlohmann::json& summary, const std::string& out_dir);

/// The same from OUT/summary.json; a one-line explanation instead when it cannot be read.
std::string results_table_of(const std::string& out_dir);

}  // namespace heli::report
