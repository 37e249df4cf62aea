#pragma once
// Helpers of the distributed fault tests (integration.distributed.faults and .spof): a scenario
// variant, the pids heli-launch logged, signals that cannot hit a reused pid, and the Fast DDS
// files in /dev/shm a run left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "launch_process.hpp"

namespace heli::test {

const std::string kPaper = kDeploy + "/scenarios/paper.yaml";

/// A fresh, empty folder for the running test: TMP/<prefix><test name>_<pid>.
inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fresh_dir(prefix + std::string(info->name()) + "_" + std::to_string(getpid()));
}

/// Everything a fault test's run in `dir` (launch.txt, out/) wrote, for failure messages.
inline std::string fault_logs(const std::filesystem::path& dir) {
  std::string all;
  for (const char* f :
       {"launch.txt", "out/launch.log", "out/supervisor.log", "out/supervisor.console.log",
        "out/plant.log", "out/sensors.log", "out/controller.log"}) {
    all += std::string("--- ") + f + "\n" + slurp(dir / f);
  }
  return all;
}

/// paper.yaml with `from` replaced by `to` and its relative config paths made absolute, written
/// into `dir`.
inline std::filesystem::path paper_variant(const std::filesystem::path& dir,
                                           const std::string& name, const std::string& from,
                                           const std::string& to) {
  std::string text = slurp(kPaper);
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const std::string rel = "../config/";
  const std::string abs = kDeploy + "/config/";
  for (auto p = text.find(rel); p != std::string::npos; p = text.find(rel, p + abs.size())) {
    text.replace(p, rel.size(), abs);
  }
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

/// True if one line of `text` holds `first` and, after it, `second`.
inline bool line_with_both(const std::string& text, const std::string& first,
                           const std::string& second) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const auto at = line.find(first);
    if (at != std::string::npos && line.find(second, at) != std::string::npos) return true;
    start = end + 1;
  }
  return false;
}

/// The pid heli-launch logged for `service` ("started controller (pid N)"), if any.
inline std::optional<pid_t> service_pid(const std::filesystem::path& launch_log,
                                        const std::string& service) {
  const std::string text = slurp(launch_log);
  // Plain string search: <regex> trips GCC 12's -Wmaybe-uninitialized under the sanitizers.
  const std::string key = "started " + service + " (pid ";
  // The last start: heli-launch starts a run once more when its first start never got under way.
  const auto at = text.rfind(key);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t begin = at + key.size();
  const std::size_t end = text.find_first_not_of("0123456789", begin);
  if (end == begin || end == std::string::npos) return std::nullopt;
  return static_cast<pid_t>(std::stol(text.substr(begin, end - begin)));
}

/// Sends `sig` to `pid` only if it still is heli-<service> (guards against a reused pid).
inline bool kill_service(pid_t pid, const std::string& service, int sig = SIGKILL) {
  std::string comm = slurp("/proc/" + std::to_string(pid) + "/comm");
  while (!comm.empty() && comm.back() == '\n') comm.pop_back();
  // /proc/<pid>/comm is cut at 15 characters: "heli-controller" just fits.
  if (comm != ("heli-" + service).substr(0, 15)) return false;
  return kill(pid, sig) == 0;
}

/// The /dev/shm files some live process has mapped or open (other runs on this machine).
inline std::set<std::string> held_shm_files() {
  std::set<std::string> held;
  std::error_code ec;
  for (const auto& proc : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream maps(slurp(proc.path() / "maps"));
    for (std::string line; std::getline(maps, line);) {
      const auto p = line.find("/dev/shm/");
      if (p != std::string::npos) held.insert(line.substr(p + 9));
    }
    std::error_code fd_ec;
    for (const auto& fd : std::filesystem::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const std::string target = std::filesystem::read_symlink(fd.path(), link_ec).string();
      if (!link_ec && target.rfind("/dev/shm/", 0) == 0) held.insert(target.substr(9));
    }
  }
  return held;
}

// RTPS well-known ports (RTPS 2.2 §9.6.1.1, Fast DDS defaults): port = PB + DG * domain + offset
// with the offsets below DG; the SHM transport names its port files after these numbers.
constexpr long kPortBase = 7400;
constexpr long kDomainGain = 250;

/// For a port file (fastrtps_port<N>..., sem.fastrtps_port<N>_mutex) its domain, else nullopt.
inline std::optional<long> port_file_domain(const std::string& name) {
  std::string rest = name;
  if (rest.rfind("sem.", 0) == 0) rest = rest.substr(4);
  const std::string prefix = "fastrtps_port";
  if (rest.rfind(prefix, 0) != 0) return std::nullopt;
  const std::size_t end = rest.find_first_not_of("0123456789", prefix.size());
  const std::size_t len = (end == std::string::npos ? rest.size() : end) - prefix.size();
  if (len == 0) return std::nullopt;
  return (std::stol(rest.substr(prefix.size(), len)) - kPortBase) / kDomainGain;
}

/// Files that appeared since `before`, that no live process holds, and that can be a test's:
/// port files of its domains [first_domain, last_domain], and unheld segments / data-sharing
/// pools (a live one is always mapped by its owner). Port files of other domains belong to other
/// runs on this machine: their semaphores are not held between uses, so they are never taken for
/// ours.
inline std::vector<std::string> left_behind(const std::set<std::string>& before, long first_domain,
                                            long last_domain) {
  const std::set<std::string> held = held_shm_files();
  std::vector<std::string> out;
  for (const std::string& f : dds_shm_files()) {
    if (before.count(f) != 0U || held.count(f) != 0U) continue;
    const std::optional<long> domain = port_file_domain(f);
    if (domain && (*domain < first_domain || *domain > last_domain)) continue;
    out.push_back(f);
  }
  return out;
}

}  // namespace heli::test
