#pragma once
// The supervisor's record of the heartbeat topics: every valid heartbeat it took, with the
// steady-clock time it was taken, streamed to OUT/heartbeats.csv while the run goes on (the
// loop topics go to timeseries.csv; this is the rest of what flowed during the run). add() only
// queues the heartbeat in a preallocated ring; the writer thread (report::StreamWriter) formats
// and appends it.
#include <cstdint>
#include <string>

#include "heartbeat.h"
#include "heli/report/stream.hpp"

namespace heli::supervisor {

class HeartbeatLog : public report::StreamSink {
 public:
  /// Creates `path` with its header line; up to `capacity` heartbeats can wait for the writer.
  /// Throws std::runtime_error naming the file.
  HeartbeatLog(const std::string& path, std::size_t capacity);

  /// Queues `hb` of `service` (a static string) taken at steady-clock `taken_ns` [ns]; false
  /// when the ring is full (counted in dropped()).
  bool add(const char* service, const msg::Heartbeat& hb, std::int64_t taken_ns) noexcept;

  /// Writer thread: the CSV lines: t_s (since the first heartbeat recorded), service, the
  /// heartbeat's fields, and latency_us (taken - published, both steady clock of this host).
  void drain() override;
  void flush() override { file_.flush(); }
  /// Before the writer starts: each heartbeat also goes to `mcap` (its heartbeat channel), which
  /// the same writer thread serves.
  void record_to(report::McapRecording* mcap) noexcept { mcap_ = mcap; }

  std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  struct Row {
    const char* service{""};
    msg::Heartbeat hb{};
    std::int64_t taken_ns{0};
  };
  report::SpscRing<Row> ring_;
  report::LineFile file_;
  report::McapRecording* mcap_{nullptr};
  std::int64_t t0_ns_{-1};
  std::uint64_t dropped_{0};
};

}  // namespace heli::supervisor
