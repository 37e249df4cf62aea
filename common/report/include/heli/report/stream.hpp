#pragma once
// Recording to disk while a run flies: the loop thread hands each row to a preallocated
// single-producer / single-consumer ring (no lock, no allocation, no syscall), and one writer
// thread formats what is there and appends it to the files every kFlushPeriodS. Files are
// written in whole lines only (write(2) of complete lines), so a process killed at any moment
// leaves a parseable CSV holding every row up to about kFlushPeriodS before the kill. A write
// error (full disk) is kept and reported to the loop, which stops the run (exit 4).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "heli/report/mcap_recording.hpp"
#include "heli/sim/closed_loop.hpp"
#include "heli/sim/series_spill.hpp"

namespace heli::report {

/// The writer thread's period [s]: rows reach the file at most this late (and at least once a
/// second, as the recording's contract says).
constexpr double kFlushPeriodS = 0.2;

/// Fixed-capacity lock-free ring of one producer thread and one consumer thread.
template <typename T>
class SpscRing {
 public:
  explicit SpscRing(std::size_t capacity) : slots_(capacity + 1U) {}
  /// Producer: false when full (nothing is overwritten).
  bool push(const T& v) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1U) % slots_.size();
    if (next == tail_.load(std::memory_order_acquire)) return false;
    slots_[head] = v;
    head_.store(next, std::memory_order_release);
    return true;
  }
  /// Consumer: false when empty.
  bool pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail];
    tail_.store((tail + 1U) % slots_.size(), std::memory_order_release);
    return true;
  }
  bool empty() const noexcept {
    return tail_.load(std::memory_order_acquire) == head_.load(std::memory_order_acquire);
  }

 private:
  std::vector<T> slots_;
  std::atomic<std::size_t> head_{0};
  std::atomic<std::size_t> tail_{0};
};

/// A text file appended in whole lines: append() buffers complete lines, flush() hands them
/// to write(2); after a failed write (full disk) the file is cut back to its last whole line.
/// Throws std::runtime_error naming the file on any error.
class LineFile {
 public:
  /// Creates or truncates `path`.
  explicit LineFile(std::string path);
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  /// Appends whole lines (s ends with '\n').
  void append(const char* s, std::size_t n);
  void append(const std::string& s) { append(s.data(), s.size()); }
  void flush();
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  int fd_{-1};
  std::size_t size_{0};  ///< bytes of whole lines in the file
  std::string buf_;
};

/// What the writer thread serves: each period it calls drain() (take what the producer
/// queued, append it) then flush(); either may throw std::runtime_error.
class StreamSink {
 public:
  virtual ~StreamSink() = default;
  virtual void drain() = 0;
  virtual void flush() = 0;
  /// Once, after the last drain() and flush() of a run that wrote without error: whatever
  /// completes the files (an index).
  virtual void close() {}
};

/// The writer thread.
class StreamWriter {
 public:
  StreamWriter() = default;
  ~StreamWriter();
  StreamWriter(const StreamWriter&) = delete;
  StreamWriter& operator=(const StreamWriter&) = delete;

  /// Before start(): the sinks served, in order.
  void add(StreamSink& s) { sinks_.push_back(&s); }
  void start();
  /// Wakes the thread before its period ends (a ring filling up).
  void wake() noexcept;
  /// Drains and flushes everything one last time and joins the thread. Returns the first
  /// error seen (also an earlier one), "" when all was written.
  std::string finish();
  /// True once a write failed (the loop polls this; the thread then stops writing).
  bool failed() const noexcept { return failed_.load(std::memory_order_acquire); }
  /// The first error, once failed() (read it after finish() or once failed() is true).
  std::string error() const;

 private:
  void serve();
  bool serve_once() noexcept;  // false after an error

  std::vector<StreamSink*> sinks_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_{false};
  bool woken_{false};
  std::atomic<bool> failed_{false};
  std::string error_;
};

/// What goes into recording.mcap besides the rows.
struct McapOutput {
  McapMap run_info;        ///< the "run" metadata record (scenario, preset, seed, ...)
  bool heartbeats{false};  ///< a heli/heartbeat channel too (McapRecording::append)
};

/// timeseries.csv (every row as report::write_csv writes it), optionally the same rows as
/// recording.mcap (report::McapRecording), plus the summary's SeriesSpill.
class TimeseriesSink : public StreamSink {
 public:
  /// Creates OUT/timeseries.csv with its header, OUT/recording.mcap when `mcap` is given, and
  /// the spill in `out_dir`; `capacity` rows can wait in the ring. Throws std::runtime_error
  /// naming the file.
  TimeseriesSink(const std::string& out_dir, std::size_t capacity,
                 const std::optional<McapOutput>& mcap = std::nullopt);

  /// Loop thread: queues a row; false when the ring is full.
  bool push(const sim::Row& r) noexcept { return ring_.push(r); }
  bool empty() const noexcept { return ring_.empty(); }
  void drain() override;
  void flush() override;
  void close() override;
  /// After StreamWriter::finish(): the rows written, for sim::summarise().
  sim::SeriesView series() { return spill_.view(); }
  /// recording.mcap, for another sink of the same writer thread; null without one.
  McapRecording* mcap() noexcept { return mcap_.get(); }
  std::size_t rows_written() const noexcept { return spill_.size(); }

 private:
  SpscRing<sim::Row> ring_;
  LineFile csv_;
  std::unique_ptr<McapRecording> mcap_;  ///< null: no recording.mcap
  sim::SeriesSpill spill_;
};

}  // namespace heli::report
