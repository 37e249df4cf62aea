#pragma once
// heli-plant: the plant role (run::PlantStage) as a DDS service. Publishes PlantState(k) for the
// state x_k (k = 0: the hover trim), applies ActuatorCommands and steps the stage once per k.
//   lockstep: steps k only once the ActuatorCommand with step == k arrived; re-publishes
//             PlantState(k) when none came within dds::kLockstepRetransmitS.
//   realtime: a Pacer at plant_rate_hz; between ticks the plant waits on the wait-set and takes
//             commands as they arrive (their arrival time ends the hop), each tick applies the
//             newest valid command.
// Loop probe (--stats): controller_to_plant and sensor_to_actuator latency per command,
// loop_round (PlantState(k) published -> its command arrived), plant_period, and in realtime
// plant_tick_lateness against the pacer's plan.
#include <spdlog/logger.h>

#include <array>
#include <memory>

#include "actuator_command.h"
#include "actuator_commandPubSubTypes.h"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/probe/loop_probe.hpp"
#include "heli/run/plant_stage.hpp"
#include "heli/run/timing.hpp"
#include "heli/runtime/options.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/runtime/service_loop.hpp"
#include "plant_state.h"
#include "plant_statePubSubTypes.h"

namespace heli::services {

/// Realtime: command deadlines (max(2 periods, 5 ms) of the controller rate, as the command
/// topic's deadline QoS) without a valid command after which the plant flags failsafe on its
/// own: it keeps flying the last valid command (held, as between any two commands), reports
/// heartbeat `holding` and logs it, until commands come back. 5 deadlines = 25 ms at 1 kHz, the
/// controller's own sensor failsafe. Armed by the first command; not in lockstep (not paced).
constexpr int kCommandTimeoutDeadlines = 5;

struct PlantCounters {
  std::uint64_t steps{0};              ///< RK4 steps done [-]
  std::uint64_t retransmits{0};        ///< PlantState(k) sent again (lockstep) [-]
  std::uint64_t rejected_commands{0};  ///< commands refused by validation [-]
  std::uint64_t other_step{0};         ///< lockstep commands for another step, ignored [-]
  std::uint64_t commands_applied{0};   ///< valid commands taken [-]
  std::uint64_t command_timeouts{0};   ///< realtime failsafe entries: no command in time [-]
};

class PlantApp {
 public:
  static constexpr const char* kName = "heli-plant";
  static constexpr const char* kIdentity = "plant";  ///< DDS-Security certificate name
  /// --help text.
  static constexpr const char* kHelp =
      "heli-plant: the 'true' helicopter (6-DOF rigid body, flapping, servos; RK4 at the\n"
      "scenario's plant_rate_hz [Hz]) under the scenario's disturbances, as a DDS service.\n"
      "Publishes heli/plant_state (SI units: m, m/s, rad, rad/s, N·m), applies\n"
      "heli/actuator_command (blade pitch [rad]). Starts in state ready and steps only after\n"
      "mode=run from the supervisor; lockstep steps k only when the command for step k came,\n"
      "realtime runs on steady_clock at plant_rate_hz.";

  /// Configures the plant role from `inputs`. Throws on bad inputs.
  PlantApp(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& opts,
           const run::RunInputs& inputs, std::shared_ptr<spdlog::logger> log);

  /// Runs until mode=stop or a stop signal; returns the exit code.
  int run();

  const PlantCounters& counters() const noexcept { return counters_; }

 private:
  void publish_state() noexcept;
  void advance(const model::ActuatorCommand& u) noexcept;
  void finish_if_done() noexcept;
  bool take_commands(bool lockstep, model::ActuatorCommand& out) noexcept;
  void record_command(std::int64_t arrival_ns, bool lockstep) noexcept;
  void tick_period(std::int64_t now_ns) noexcept;
  int run_lockstep();
  int run_realtime();
  /// Waits on the wait-set until the pacer's next tick is near, taking commands as they come;
  /// false when the run is to stop.
  bool wait_for_tick(const runtime::Pacer& pacer) noexcept;
  /// Realtime: enters or leaves the command-timeout failsafe (kCommandTimeoutDeadlines).
  void check_command_timeout(std::int64_t now_ns) noexcept;
  int stop() noexcept;
  bool service_lifecycle() noexcept;  // false: leave the loop (stop)
  void heartbeat() noexcept;

  runtime::ServiceLoop loop_;
  dds::Writer<msg::PlantState, msg::PlantStatePubSubType> state_writer_;
  dds::Reader<msg::ActuatorCommand, msg::ActuatorCommandPubSubType> command_reader_;
  probe::LoopProbe probe_{"plant"};
  probe::Channel* hop_{nullptr};       // controller_to_plant [ns]
  probe::Channel* e2e_{nullptr};       // sensor_to_actuator [ns]
  probe::Channel* round_{nullptr};     // loop_round [ns]
  probe::Channel* period_{nullptr};    // plant_period [ns]
  probe::Channel* lateness_{nullptr};  // plant_tick_lateness [ns] (realtime)
  /// Publish stamps [ns] of the last PlantStates by step (step % size), for loop_round.
  static constexpr std::size_t kPublishRing = 256;
  std::array<std::int64_t, kPublishRing> published_ns_{};
  std::array<std::uint64_t, kPublishRing> published_step_{};
  std::int64_t last_period_ns_{-1};
  std::uint64_t pacer_missed_{0};

  run::RunTiming timing_;
  run::PlantStage plant_;
  model::ActuatorCommand command_{};
  msg::PlantState state_msg_{};
  msg::ActuatorCommand command_msg_{};
  double command_timeout_s_{0.025};  // kCommandTimeoutDeadlines command deadlines [s]
  std::uint64_t seq_{0};
  std::uint64_t last_command_seq_{0};
  std::int64_t last_command_ns_{-1};  // steady time the last valid command was taken [ns]
  bool command_failsafe_{false};
  bool done_{false};
  bool stop_{false};
  PlantCounters counters_{};
};

}  // namespace heli::services
