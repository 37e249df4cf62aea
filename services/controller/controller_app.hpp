#pragma once
// heli-controller: the controller role (run::ControllerStage: the three-channel ADRC, or a
// baseline its preset names) as a DDS service.
//   lockstep: when it holds SensorSample(k) and AttitudeReference(k) of the same step k, it
//             answers with ActuatorCommand(k) and ControllerTelemetry(k) (once per k: a repeated
//             k re-publishes the cached answer, the controller does not run twice).
//   realtime: on each new SensorSample, with the newest reference.
// The stage knows only the controller's own belief (nominal file, mismatch, preset); before its
// first update, and in the failsafe hold, the command is the nominal trim.
//
// Failsafe (realtime, armed by the first valid sample): no valid SensorSample for more than
// kFailsafeDeadlines deadlines -> the nominal trim command with kCommandFlagFailsafeHold,
// heartbeat state holding, until valid data returns. Invalid samples are counted and never
// flown.
#include <spdlog/logger.h>

#include <array>
#include <memory>

#include "actuator_command.h"
#include "actuator_commandPubSubTypes.h"
#include "attitude_reference.h"
#include "attitude_referencePubSubTypes.h"
#include "controller_telemetry.h"
#include "controller_telemetryPubSubTypes.h"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/probe/loop_probe.hpp"
#include "heli/run/controller_stage.hpp"
#include "heli/runtime/options.hpp"
#include "heli/runtime/service_loop.hpp"
#include "sensor_sample.h"
#include "sensor_samplePubSubTypes.h"

namespace heli::services {

/// Deadlines without a valid sample before the realtime failsafe holds trim.
constexpr double kFailsafeDeadlines = 5.0;

struct ControllerCounters {
  std::uint64_t updates{0};              ///< controller updates [-]
  std::uint64_t commands{0};             ///< commands published (new steps) [-]
  std::uint64_t republished{0};          ///< cached answers re-sent for a repeated step [-]
  std::uint64_t rejected_samples{0};     ///< SensorSamples refused by validation [-]
  std::uint64_t rejected_references{0};  ///< AttitudeReferences refused by validation [-]
  std::uint64_t failsafe_entries{0};     ///< times the failsafe hold began [-]
  std::uint64_t failsafe_commands{0};    ///< hold commands published [-]
  std::uint64_t before_run{0};           ///< samples taken before mode=run, ignored [-]
};

class ControllerApp {
 public:
  static constexpr const char* kName = "heli-controller";
  static constexpr const char* kIdentity = "controller";  ///< DDS-Security certificate name
  /// --help text.
  static constexpr const char* kHelp =
      "heli-controller: the three-channel ADRC attitude controller (TD, ESO, NLSEF per channel,\n"
      "decoupled by G(x)^-1, paper eqs 20-24) as a DDS service. Reads heli/sensor_sample\n"
      "(gyro [rad/s], attitude [rad]) and heli/attitude_reference [rad], publishes\n"
      "heli/actuator_command (blade pitch [rad]) and heli/controller_telemetry. Uses only the\n"
      "nominal helicopter file (+ the scenario's mismatch); the ADRC starts from its first\n"
      "measured attitude. Realtime failsafe: no valid sample for 5 deadlines -> nominal trim.";

  /// Configures the controller role from `inputs` (throws std::invalid_argument when the preset
  /// does not fit the scenario or a component refuses its parameters).
  ControllerApp(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& opts,
                const run::RunInputs& inputs, std::shared_ptr<spdlog::logger> log);

  /// Runs until mode=stop or a stop signal; returns the exit code.
  int run();

 private:
  bool lifecycle() noexcept;
  void on_sample(bool lockstep) noexcept;
  void on_reference(bool lockstep) noexcept;
  void try_answer_lockstep(bool new_sample) noexcept;
  void answer(std::uint64_t k) noexcept;  // new step k from sample_ and reference_
  void republish() noexcept;
  void publish_hold() noexcept;
  void check_failsafe(std::int64_t now_ns) noexcept;
  /// The reference of plant step k if one came (its own message or the previous one's
  /// look-ahead), else nullptr.
  const math::Euler* reference_for(std::uint64_t k) const noexcept;
  void store_reference(std::uint64_t k, const math::Euler& e) noexcept;

  runtime::ServiceLoop loop_;
  dds::Reader<msg::SensorSample, msg::SensorSamplePubSubType> sample_reader_;
  dds::Reader<msg::AttitudeReference, msg::AttitudeReferencePubSubType> reference_reader_;
  dds::Writer<msg::ActuatorCommand, msg::ActuatorCommandPubSubType> command_writer_;
  dds::Writer<msg::ControllerTelemetry, msg::ControllerTelemetryPubSubType> telemetry_writer_;
  probe::LoopProbe probe_{"controller"};
  probe::Channel* sample_hop_{nullptr};     // sensors_to_controller [ns]
  probe::Channel* reference_hop_{nullptr};  // supervisor_to_controller [ns]
  probe::Channel* compute_{nullptr};        // controller_update [ns]

  run::ControllerStage controller_;
  double deadline_s_{0.005};  // of the sensor stream [s]

  msg::SensorSample scratch_sample_{};
  msg::SensorSample sample_{};
  msg::AttitudeReference scratch_reference_{};
  msg::AttitudeReference reference_{};  // the newest valid one
  /// References by plant step (look-ahead: AttitudeReference.next_euler_rad), slot k % size.
  static constexpr std::size_t kReferenceRing = 8;
  struct StepReference {
    std::uint64_t step{0};
    math::Euler euler{};
    bool valid{false};
  };
  std::array<StepReference, kReferenceRing> references_by_step_{};
  msg::ActuatorCommand command_msg_{};
  msg::ControllerTelemetry telemetry_msg_{};
  bool have_sample_{false};
  bool have_reference_{false};
  bool have_answer_{false};
  bool references_wake_{true};  // the reference reader wakes the loop (until look-ahead serves)
  bool running_{false};
  bool holding_{false};
  std::uint64_t answered_step_{0};
  std::uint64_t last_step_{0};  // the scenario's last plant step (duration * plant rate) [-]
  std::uint64_t command_seq_{0};
  std::uint64_t telemetry_seq_{0};
  std::uint64_t last_sample_seq_{0};
  std::int64_t last_valid_sample_ns_{0};
  ControllerCounters counters_{};
};

}  // namespace heli::services
