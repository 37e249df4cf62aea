#include "heli/report/stream.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "heli/report/report.hpp"

namespace heli::report {
namespace {

// A LineFile hands its buffer to write(2) once it holds this much [bytes].
constexpr std::size_t kLineBufferBytes = std::size_t{1} << 18;

}  // namespace

LineFile::LineFile(std::string path) : path_(std::move(path)) {
  fd_ = open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(path_ + ": cannot open for writing: " + std::strerror(errno));
  buf_.reserve(kLineBufferBytes + kCsvRowMax);
}

LineFile::~LineFile() {
  if (fd_ >= 0) close(fd_);
}

void LineFile::append(const char* s, std::size_t n) {
  buf_.append(s, n);
  if (buf_.size() >= kLineBufferBytes) flush();
}

void LineFile::flush() {
  std::size_t done = 0;
  while (done < buf_.size()) {
    const ssize_t w = write(fd_, buf_.data() + done, buf_.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const std::string why = w < 0 ? std::strerror(errno) : "nothing written";
      // A full disk takes part of a buffer (a short write ends mid-line): cut the file back to
      // the last whole line written, so that it stays parseable; the rest is dropped.
      const std::size_t nl = done == 0 ? std::string::npos : buf_.rfind('\n', done - 1U);
      const std::size_t keep = nl == std::string::npos ? 0U : nl + 1U;
      if (ftruncate(fd_, static_cast<off_t>(size_ + keep)) == 0) size_ += keep;
      buf_.clear();
      throw std::runtime_error(path_ + ": write error: " + why);
    }
    done += static_cast<std::size_t>(w);
  }
  size_ += buf_.size();
  buf_.clear();
}

StreamWriter::~StreamWriter() {
  if (thread_.joinable()) finish();
}

void StreamWriter::start() {
  thread_ = std::thread([this] { serve(); });
}

void StreamWriter::wake() noexcept {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    woken_ = true;
  }
  cv_.notify_one();
}

bool StreamWriter::serve_once() noexcept {
  if (failed()) return false;
  try {
    for (StreamSink* s : sinks_) {
      s->drain();
      s->flush();
    }
    return true;
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = e.what();
    failed_.store(true, std::memory_order_release);
    return false;
  }
}

void StreamWriter::serve() {
  const auto period = std::chrono::duration<double>(kFlushPeriodS);
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, period, [this] { return stop_ || woken_; });
      woken_ = false;
      if (stop_) return;
    }
    serve_once();
  }
}

std::string StreamWriter::finish() {
  if (thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_one();
    thread_.join();
  }
  // What came after the thread's last pass, then what completes the files.
  if (serve_once()) {
    try {
      for (StreamSink* s : sinks_) s->close();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
      failed_.store(true, std::memory_order_release);
    }
  }
  return error();
}

std::string StreamWriter::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

TimeseriesSink::TimeseriesSink(const std::string& out_dir, std::size_t capacity,
                               const std::optional<McapOutput>& mcap)
    : ring_(capacity),
      csv_((std::filesystem::path(out_dir) / "timeseries.csv").string()),
      mcap_(mcap ? std::make_unique<McapRecording>(
                       (std::filesystem::path(out_dir) / "recording.mcap").string(), mcap->run_info,
                       mcap->heartbeats)
                 : nullptr),
      spill_(out_dir) {
  csv_.append(csv_header_line());
  csv_.flush();
}

void TimeseriesSink::drain() {
  sim::Row r;
  char line[kCsvRowMax];
  while (ring_.pop(r)) {
    const std::size_t n = format_csv_row(r, line, sizeof line);
    if (n == 0) throw std::runtime_error(csv_.path() + ": a row does not fit kCsvRowMax");
    csv_.append(line, n);
    if (mcap_) mcap_->append(r);
    spill_.append(r);
  }
}

void TimeseriesSink::flush() {
  csv_.flush();
  if (mcap_) mcap_->flush();
  spill_.flush();
}

void TimeseriesSink::close() {
  if (mcap_) mcap_->finish();
}

}  // namespace heli::report
