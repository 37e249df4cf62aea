#pragma once
// The output folder of a tool (--out): checked writable before anything runs, and cleared of
// the files the tool itself writes, so that a run which fails part-way cannot leave an earlier
// run's summary.json (and its "pass") beside its own log. Files the tools do not write are
// never touched.
#include <stdexcept>
#include <string>
#include <vector>

namespace heli::report {

/// An output that cannot be written; the message names the path and the OS error.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates `dir` (and its parents) if missing and proves this process can write into it by
/// creating and removing a probe file. Throws OutputError "DIR: cannot create folder: <OS
/// error>" or "DIR: not writable: <OS error>" (not a directory, read-only file system,
/// permission denied, ...).
void ensure_writable_dir(const std::string& dir);

/// Removes from `dir` the regular files (and symlinks) whose names match an entry of `owned`:
/// a file name, or a pattern with one '*' standing for any text (e.g. "eso_*.png"). Nothing
/// else is touched. Throws OutputError naming the file that could not be removed.
void remove_owned_files(const std::string& dir, const std::vector<std::string>& owned);

/// ensure_writable_dir(dir), then remove_owned_files(dir, owned).
void prepare_out_dir(const std::string& dir, const std::vector<std::string>& owned);

/// The files of one run's results in its folder (heli-sim, heli-supervisor): timeseries.csv,
/// summary.json, heartbeats.csv and the plots of plot_run.py (tracking.png, actuators.png,
/// eso_roll.png, eso_pitch.png, eso_yaw.png).
const std::vector<std::string>& run_result_files();

/// The entries of `names` (plain file names) that exist as regular files in `dir`, joined by
/// ", " ("" if none): what a tool may say it wrote.
std::string existing_files(const std::string& dir, const std::vector<std::string>& names);

}  // namespace heli::report
