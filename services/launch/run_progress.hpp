#pragma once
// heli-launch's live line: what the supervisor's heartbeats.csv says of a run in flight, read
// as the file grows (the supervisor's writer thread appends it every flush period), so the
// line costs the loop nothing.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace heli::launch {

class RunProgress {
 public:
  /// `heartbeats_csv`: OUT/heartbeats.csv (may not exist yet); `duration_s`: the scenario's.
  RunProgress(std::string heartbeats_csv, double duration_s);

  /// Takes the whole lines added since the last call; false when there were none.
  bool read_new();

  /// "t = 12.3 of 20.0 s (62 %), 4.5x real time | plant running, sensors running, controller
  /// holding | deadline misses 3 | failsafe holds 1"; "" before the first heartbeat.
  std::string line() const;

  /// The plant's simulated time [s] (NaN before its first heartbeat).
  double sim_time_s() const noexcept { return sim_time_s_; }
  /// How many times a service went into its failsafe hold (state holding).
  std::uint64_t holds() const noexcept { return holds_; }

 private:
  struct Service {
    std::string name;
    std::string state;
    std::uint64_t deadline_missed{0};
  };
  void take(const std::string& line);
  Service& service(const std::string& name);

  std::string path_;
  double duration_s_;
  std::uint64_t offset_{0};
  std::string partial_;
  std::vector<Service> services_;
  double sim_time_s_{std::numeric_limits<double>::quiet_NaN()};
  /// The plant's first running heartbeat and its latest one: (receive time, sim time) [s].
  double t0_s_{std::numeric_limits<double>::quiet_NaN()}, sim0_s_{0.0};
  double t_last_s_{0.0};
  std::uint64_t holds_{0};
};

}  // namespace heli::launch
