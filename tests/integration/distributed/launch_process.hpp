#pragma once
// Helpers of the distributed tests: start heli-launch as a child process with its output in a
// file, wait for it with a safety timeout, read what it wrote. The timeouts are safety nets only
// (a broken service fails the test instead of hanging it); no test asserts on timing.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "process.hpp"

namespace heli::test {

inline const std::string kBin = std::string(HELI_BIN_DIR);
inline const std::string kDeploy = std::string(HELI_DEPLOY_DIR);

/// A whole heli-launch run on a loaded machine may take this long (safety net).
constexpr std::chrono::seconds kLaunchTimeout{240};
constexpr std::chrono::milliseconds kPollPeriod{20};
/// heli-launch's own SIGTERM handling stops its services within its kTermGraceS.
constexpr std::chrono::seconds kTermGrace{15};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// An empty folder TMP/<name>, emptied first if it exists.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

/// Starts heli-launch with `args`, its stdout+stderr to `out`; -1 on failure.
inline pid_t spawn_launch(std::vector<std::string> args, const std::filesystem::path& out) {
  return spawn_process(kBin + "/heli-launch", std::move(args), out);
}

/// heli-launch's exit code; after `timeout` it gets SIGTERM (forwarded to its services) and
/// kTermGrace, then SIGKILL, and -1 is returned.
inline int wait_launch(pid_t pid, std::chrono::seconds timeout) {
  return wait_process(pid, timeout, kTermGrace);
}

/// Runs `exe` to its end (bounded by kLaunchTimeout); its exit code, or -1.
inline int run_program(const std::string& exe, std::vector<std::string> args,
                       const std::filesystem::path& out) {
  const pid_t pid = spawn_process(exe, std::move(args), out);
  return pid < 0 ? -1 : wait_launch(pid, kLaunchTimeout);
}

/// Runs heli-launch to its end; its exit code, or -1.
inline int run_launch(std::vector<std::string> args, const std::filesystem::path& out) {
  return run_program(kBin + "/heli-launch", std::move(args), out);
}

/// Polls `file` until it contains `what`; false after `timeout` or if `pid` has exited.
inline bool wait_for_text(const std::filesystem::path& file, const std::string& what, pid_t pid,
                          std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (contains(slurp(file), what)) return true;
    if (kill(pid, 0) != 0) return false;
    std::this_thread::sleep_for(kPollPeriod);
  }
  return false;
}

/// Every log a heli-launch run into `out` wrote, plus its own output `launch_txt`, for failure
/// messages.
inline std::string run_logs(const std::filesystem::path& launch_txt,
                            const std::filesystem::path& out) {
  std::string all = "--- " + launch_txt.string() + "\n" + slurp(launch_txt);
  for (const char* f :
       {"launch.log", "supervisor.log", "plant.log", "sensors.log", "controller.log"}) {
    all += std::string("--- ") + f + "\n" + slurp(out / f);
  }
  return all;
}

/// Two recordings (timeseries.csv) row by row, keyed by their first column (t_s). A supervisor
/// starved of CPU leaves rows out (logged as incomplete), which is not a difference in what was
/// flown; a difference in any row both hold is.
struct RowComparison {
  std::size_t rows_a{0};     ///< data rows of a
  std::size_t rows_b{0};     ///< data rows of b
  std::size_t common{0};     ///< rows with the same t_s in both
  std::size_t differing{0};  ///< of those, rows whose text differs
  std::string first_difference;
};

inline RowComparison compare_rows(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto rows = [](const std::filesystem::path& p) {
    std::map<std::string, std::string> by_key;
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);  // header
    by_key.emplace("header", line);
    while (std::getline(in, line)) by_key.emplace(line.substr(0, line.find(',')), line);
    return by_key;
  };
  const auto ra = rows(a);
  const auto rb = rows(b);
  RowComparison c;
  c.rows_a = ra.size() - 1;
  c.rows_b = rb.size() - 1;
  for (const auto& [key, line] : ra) {
    const auto it = rb.find(key);
    if (it == rb.end()) continue;
    ++c.common;
    if (it->second != line) {
      if (c.differing++ == 0) c.first_difference = "a: " + line + "\nb: " + it->second;
    }
  }
  return c;
}

}  // namespace heli::test
