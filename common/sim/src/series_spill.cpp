#include "heli/sim/series_spill.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace heli::sim {
namespace {

// Samples read per fread() in the replay [-]: 640 kB, a few syscalls per second of run.
constexpr std::size_t kReplayChunk = 8192;

// An anonymous file in `dir`: O_TMPFILE where the file system has it, else a named file
// unlinked at once.
int open_anonymous(const std::string& dir) {
  int fd = open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
  std::string tmpl = (std::filesystem::path(dir) / ".series-XXXXXX").string();
  fd = mkostemp(tmpl.data(), O_CLOEXEC);
  if (fd >= 0) unlink(tmpl.c_str());
  return fd;
}

}  // namespace

SeriesSpill::SeriesSpill(const std::string& dir) : dir_(dir), file_(nullptr, &std::fclose) {
  const int fd = open_anonymous(dir);
  if (fd < 0) {
    throw std::runtime_error(
        dir + ": cannot create the summary's temporary file: " + std::strerror(errno));
  }
  file_.reset(fdopen(fd, "w+b"));
  if (!file_) {
    close(fd);
    throw std::runtime_error(dir + ": cannot open the summary's temporary file");
  }
}

void SeriesSpill::append(const Row& r) {
  const MetricSample m = metric_sample(r);
  if (std::fwrite(&m, sizeof m, 1, file_.get()) != 1) {
    throw std::runtime_error(
        dir_ + ": write error in the summary's temporary file: " + std::strerror(errno));
  }
  if (count_ == 0) t_first_ = r.t_s;
  if (count_ == 1) t_second_ = r.t_s;
  t_last_ = r.t_s;
  ++count_;
}

void SeriesSpill::flush() {
  if (std::fflush(file_.get()) != 0 || std::ferror(file_.get()) != 0) {
    throw std::runtime_error(
        dir_ + ": write error in the summary's temporary file: " + std::strerror(errno));
  }
}

SeriesView SeriesSpill::view() {
  flush();
  SeriesView v;
  v.count = count_;
  v.t_first_s = t_first_;
  v.t_second_s = count_ > 1 ? t_second_ : t_first_;
  v.t_last_s = t_last_;
  std::FILE* f = file_.get();
  const std::string dir = dir_;
  const std::size_t count = count_;
  v.replay = [f, dir, count](const std::function<void(const MetricSample&)>& fn) {
    std::rewind(f);
    std::vector<MetricSample> chunk(kReplayChunk);
    std::size_t left = count;
    while (left > 0) {
      const std::size_t want = std::min(left, kReplayChunk);
      if (std::fread(chunk.data(), sizeof(MetricSample), want, f) != want) {
        throw std::runtime_error(dir + ": read error in the summary's temporary file");
      }
      for (std::size_t i = 0; i < want; ++i) fn(chunk[i]);
      left -= want;
    }
  };
  return v;
}

}  // namespace heli::sim
