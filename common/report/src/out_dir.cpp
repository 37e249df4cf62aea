#include "heli/report/out_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace heli::report {
namespace fs = std::filesystem;
namespace {

bool matches(const std::string& name, const std::string& pattern) {
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return name == pattern;
  const std::string head = pattern.substr(0, star);
  const std::string tail = pattern.substr(star + 1);
  return name.size() >= head.size() + tail.size() && name.compare(0, head.size(), head) == 0 &&
         name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

void ensure_writable_dir(const std::string& dir) {
  if (dir.empty()) throw OutputError("'': not a folder path");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!ec && !fs::is_directory(dir, ec)) ec = std::make_error_code(std::errc::not_a_directory);
  if (ec) throw OutputError(dir + ": cannot create folder: " + ec.message());
  // Permissions alone do not tell (a read-only mount, an ACL, root on a root-squashed share):
  // only creating a file does.
  const std::string probe =
      (fs::path(dir) / (".heli-write-probe-" + std::to_string(getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw OutputError(dir + ": not writable: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

void remove_owned_files(const std::string& dir, const std::vector<std::string>& owned) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec || !(fs::is_regular_file(st) || fs::is_symlink(st))) continue;
    const std::string name = it->path().filename().string();
    bool ours = false;
    for (const std::string& p : owned) ours = ours || matches(name, p);
    if (!ours) continue;
    std::error_code rm;
    fs::remove(it->path(), rm);
    if (rm) {
      throw OutputError(it->path().string() +
                        ": cannot remove the earlier run's file: " + rm.message());
    }
  }
  if (ec) throw OutputError(dir + ": cannot list folder: " + ec.message());
}

void prepare_out_dir(const std::string& dir, const std::vector<std::string>& owned) {
  ensure_writable_dir(dir);
  remove_owned_files(dir, owned);
}

const std::vector<std::string>& run_result_files() {
  static const std::vector<std::string> kFiles{"timeseries.csv", "recording.mcap", "summary.json",
                                               "heartbeats.csv", "tracking.png",   "actuators.png",
                                               "eso_roll.png",   "eso_pitch.png",  "eso_yaw.png"};
  return kFiles;
}

std::string existing_files(const std::string& dir, const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    std::error_code ec;
    if (!fs::is_regular_file(fs::path(dir) / n, ec)) continue;
    out += out.empty() ? "" : ", ";
    out += n;
  }
  return out;
}

}  // namespace heli::report
