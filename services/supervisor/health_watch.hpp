#pragma once
// The supervisor's watch of the run's health: the heartbeat of each watched service (seen,
// state, liveliness changes as logged, silence on the steady clock) and the requested-deadline
// totals of the loop topics that time the loop. It logs what it sees as it sees it (liveliness
// lost: error, regained: info; a growing deadline total at most once per kDeadlineLogIntervalS)
// and says which services failed, all of them, not only the first (also those lost just after
// the failsafe: lost_liveliness()).
#include <spdlog/logger.h>

#include <array>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "heartbeat_log.hpp"
#include "heli/dds/codes.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "recorder.hpp"

namespace heli::supervisor {

/// Shortest gap between two deadline-missed log lines of one topic [s]: a stalled 1 kHz stream
/// misses its 5 ms deadline 200 times a second, one line each would drown the log.
constexpr double kDeadlineLogIntervalS = 1.0;

/// Seconds [s] on the steady clock since `t`.
inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

class HealthWatch {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::array<dds::ServiceId, 3> kWatched{
      dds::ServiceId::kPlant, dds::ServiceId::kSensors, dds::ServiceId::kController};

  /// One heartbeat reader per watched service (one reader per topic: docs/fastdds-notes.md §5),
  /// attached to `ws`; heartbeats taken go to `heartbeats` as well.
  HealthWatch(dds::Participant& p, dds::WaitSet& ws, spdlog::logger& log, HeartbeatLog& heartbeats,
              double silence_s);

  /// A loop topic whose reader requests a deadline (its counters outlive the watch).
  void add_deadline_topic(LoopTopic t, const char* dds_topic, const dds::ReaderCounters& c);

  /// Takes every pending heartbeat and logs liveliness changes.
  void poll();
  bool all_seen() const;
  /// "plant, sensors" of the services not seen yet.
  std::string not_seen() const;
  /// True once every watched service reports armed (or running).
  bool all_armed() const;
  /// "plant (state ready), ..." of the services not armed yet.
  std::string not_armed() const;
  /// True once the plant's heartbeat said stopping.
  bool plant_stopping() const;

  /// The run starts: liveliness losses and deadline misses before now are not the run's.
  void start_run();
  /// Logs the deadline totals that grew; `flush` ignores the rate limit.
  void log_deadline_misses(bool flush);
  /// The writers fall silent after the last step by design: later misses are not the run's.
  void freeze_deadlines();
  /// Every watched service whose heartbeat liveliness was lost in the run or that was silent
  /// longer than silence_s: "plant: heartbeat liveliness lost; ..."; nullopt when none.
  std::optional<std::string> failure() const;
  /// Every watched service whose liveliness was lost in the run and whose last heartbeat did
  /// not say stopping, in kWatched order. A service that stops on the supervisor's command is
  /// not lost, whatever its writer does after.
  std::vector<std::string> lost_liveliness() const;
  /// The run ended: final deadline totals into `recorder`, liveliness losses counted.
  void end_run(Recorder& recorder);

  /// summary.json's timing.services: each service's last heartbeat figures.
  nlohmann::json services_json() const;

 private:
  struct Watch {
    dds::ServiceId id{};
    std::unique_ptr<runtime::HeartbeatReader> reader;
    bool seen{false};
    Clock::time_point last{};
    msg::Heartbeat last_msg{};
    std::uint64_t rejected{0};
    // Liveliness changes as poll() last saw (and logged) them: the failsafe acts on these, so
    // that every liveliness stop is preceded by its log line.
    std::uint64_t alive_seen{0};
    std::uint64_t not_alive_seen{0};
    std::uint64_t not_alive_baseline{0};  ///< not_alive_seen at run start
    std::uint64_t not_alive_at_end{0};    ///< not_alive_seen at run end
  };
  struct DeadlineLog {
    LoopTopic topic{};
    const char* dds_topic{""};
    const dds::ReaderCounters* counters{nullptr};
    std::uint64_t logged{0};
    std::optional<Clock::time_point> logged_at;
  };
  void log_liveliness(Watch& w);
  static bool armed(const Watch& w);

  spdlog::logger& log_;
  HeartbeatLog& heartbeats_;
  double silence_s_;
  std::array<Watch, kWatched.size()> watches_{};
  std::array<DeadlineLog, 3> deadlines_{};
  std::size_t deadline_count_{0};
  bool deadlines_frozen_{false};
};

}  // namespace heli::supervisor
