#pragma once
// The supervisor's record of the heartbeat topics: every valid heartbeat it took, with the
// steady-clock time it was taken, written to OUT/heartbeats.csv at the end of the run (the loop
// topics go to timeseries.csv; this is the rest of what flowed during the run).
#include <cstdint>
#include <string>
#include <vector>

#include "heartbeat.h"

namespace heli::supervisor {

class HeartbeatLog {
 public:
  /// Reserves room for `expected` heartbeats (more are kept too, at an allocation).
  explicit HeartbeatLog(std::size_t expected) { rows_.reserve(expected); }

  /// Records `hb` of `service` taken at steady-clock `taken_ns` [ns].
  void add(const char* service, const msg::Heartbeat& hb, std::int64_t taken_ns);

  /// Writes the CSV: t_s (since the first heartbeat recorded), service, the heartbeat's fields,
  /// and latency_us (taken - published, both steady clock of this host). Throws
  /// std::runtime_error naming the file if it cannot be written completely.
  void write_csv(const std::string& path) const;

  std::size_t size() const noexcept { return rows_.size(); }

 private:
  struct Row {
    const char* service;
    msg::Heartbeat hb;
    std::int64_t taken_ns;
  };
  std::vector<Row> rows_;
};

}  // namespace heli::supervisor
