#pragma once
// What a service loop measures about itself, for the latency benchmarks:
//  - channels: one sample per message or tick, a latency or period [ns] on the steady clock,
//    kept in buffers preallocated before the run, so record() is O(1), noexcept and allocates
//    nothing (a full channel counts the sample as dropped instead of growing);
//  - the cost of the run phase: CPU time / wall time (getrusage), peak RSS, and heap
//    allocations after a warm-up (process-wide and on the loop thread, heli_alloc_counter);
//  - named counters the service sets at the end (deadline misses, rejected inputs, ...).
// write() then puts a JSON summary (percentiles and histogram per channel) and a CSV of every
// sample (channel,t_ns,value_ns; t since the run start) on disk.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "heli/metrics/latency.hpp"

namespace heli::probe {

/// Samples per channel never exceed this (16 MiB of (t, value) pairs); pages are touched only
/// as samples arrive, so an unused capacity costs no resident memory.
constexpr std::size_t kMaxChannelCapacity = std::size_t{1} << 20;
/// Loop iterations after the run start that may still allocate (first samples, lazy set-up in
/// the middleware); allocations are counted from the end of this warm-up to the last
/// iteration() (what follows the last iteration, e.g. taking the stop command, is lifecycle).
constexpr std::uint64_t kWarmupIterations = 100;

/// One measured quantity: (time, value) pairs [ns] in preallocated storage.
class Channel {
 public:
  /// Reserves min(capacity, kMaxChannelCapacity) samples (allocates).
  Channel(std::string name, std::string description, std::size_t capacity);

  /// Records value_ns [ns] taken at steady time now_ns [ns]. No allocation; when full the
  /// sample is only counted in dropped().
  void record(std::int64_t now_ns, std::int64_t value_ns) noexcept {
    if (value_ns_.size() < value_ns_.capacity()) {
      t_ns_.push_back(now_ns);
      value_ns_.push_back(value_ns);
    } else {
      ++dropped_;
    }
  }

  const std::string& name() const noexcept { return name_; }
  const std::string& description() const noexcept { return description_; }
  std::size_t size() const noexcept { return value_ns_.size(); }
  std::uint64_t dropped() const noexcept { return dropped_; }
  const std::vector<std::int64_t>& times_ns() const noexcept { return t_ns_; }
  const std::vector<std::int64_t>& values_ns() const noexcept { return value_ns_; }
  /// Percentiles and histogram of the values [us] (allocates: call after the run).
  metrics::LatencySummary summary() const;

 private:
  std::string name_;
  std::string description_;
  std::vector<std::int64_t> t_ns_;
  std::vector<std::int64_t> value_ns_;
  std::uint64_t dropped_{0};
};

/// CPU time and memory of this process so far (getrusage(RUSAGE_SELF)).
struct ResourceSnapshot {
  std::int64_t wall_ns{0};   ///< steady clock [ns]
  double cpu_s{0.0};         ///< user + system CPU time [s]
  double peak_rss_mib{0.0};  ///< largest resident set so far [MiB]
  std::int64_t process_allocations{0};
  std::int64_t thread_allocations{0};
};
ResourceSnapshot snapshot(std::int64_t now_ns) noexcept;

class LoopProbe {
 public:
  /// `service`: the name written into the JSON (plant, sensors, controller, supervisor).
  explicit LoopProbe(std::string service);

  /// Adds a channel; before the run only (allocates). The reference stays valid.
  Channel& add_channel(std::string name, std::string description, std::size_t capacity);

  /// Start of the run phase, from the loop thread: snapshots CPU time and allocations.
  void start_run(std::int64_t now_ns) noexcept;
  /// Once per loop iteration of the run phase (loop thread): counts it and, at the end of the
  /// warm-up, snapshots the allocation counters.
  void iteration() noexcept;
  /// End of the run phase (loop thread). Idempotent; a probe never started stays empty.
  void end_run(std::int64_t now_ns) noexcept;

  /// A counter to report (after the run; allocates).
  void set_counter(const std::string& name, std::uint64_t value);
  bool started() const noexcept { return started_; }
  std::uint64_t iterations() const noexcept { return iterations_; }

  /// The summary: {"service", "channels": {name: {"description", "samples", "dropped",
  /// "latency_us": summary}}, "cost": {...}, "counters": {...}}.
  nlohmann::json to_json() const;
  /// Writes to_json() to json_path and every sample to csv_path. Throws std::runtime_error
  /// naming the file that could not be written.
  void write(const std::string& json_path, const std::string& csv_path) const;

 private:
  std::string service_;
  std::deque<Channel> channels_;  // deque: references stay valid as channels are added
  std::map<std::string, std::uint64_t> counters_;
  ResourceSnapshot at_start_{}, at_warm_{}, at_end_{};
  std::uint64_t iterations_{0};
  bool started_{false};
  bool warm_{false};
  bool ended_{false};
  std::int64_t last_thread_allocations_{0};  // at the last iteration()
  std::int64_t last_process_allocations_{0};
};

/// The CSV next to a stats JSON: "plant.stats.json" -> "plant.samples.csv" (a name without
/// ".stats.json" gets ".samples.csv" appended).
std::string samples_csv_path(const std::string& stats_json_path);

}  // namespace heli::probe
