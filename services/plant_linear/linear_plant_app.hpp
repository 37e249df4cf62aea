#pragma once
// heli-plant-linear: the plant contract of docs/hil-contract.md served by the linear hover model
// instead of hardware. It is written as a bridge would be: it talks only through the IDL types
// (msg::PlantState is filled field by field, no conversion from the nonlinear model's state),
// and in realtime runs on the steady clock at the scenario's plant rate.
//   Realtime, each tick: apply the newest valid ActuatorCommand (else the last one holds; before
//   the first, the trim command), advance the model one RK4 step, publish PlantState(step).
//   Lockstep (a simulated plant may; hardware cannot): after PlantState(k), wait for the command
//   of step k, then step; PlantState(k) again after dds::kLockstepRetransmitS without it.
// Scenario disturbances are not applied (a bench cannot apply them either); a warning says so.
#include <spdlog/logger.h>

#include <memory>

#include "actuator_command.h"
#include "actuator_commandPubSubTypes.h"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/linear_hover/linear_hover.hpp"
#include "heli/run/plant_stage.hpp"
#include "heli/run/timing.hpp"
#include "heli/runtime/options.hpp"
#include "heli/runtime/service_loop.hpp"
#include "plant_state.h"
#include "plant_statePubSubTypes.h"

namespace heli::services {

class LinearPlantApp {
 public:
  /// `model` comes validated from the linear hover file; the scenario gives rate and duration.
  LinearPlantApp(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& opts,
                 const run::RunInputs& inputs, const linear_hover::Params& model,
                 std::shared_ptr<spdlog::logger> log);

  /// Runs until mode=stop or a stop signal, in the supervisor's clock mode; returns the exit
  /// code.
  int run();

 private:
  bool lifecycle() noexcept;                   // false: leave (stop)
  bool take_commands(bool lockstep) noexcept;  // true: a command for this step was applied
  void run_lockstep();
  void run_realtime();
  void advance() noexcept;
  void publish_state() noexcept;
  void heartbeat() noexcept;
  int stop(int code) noexcept;

  runtime::ServiceLoop loop_;
  dds::Writer<msg::PlantState, msg::PlantStatePubSubType> state_writer_;
  dds::Reader<msg::ActuatorCommand, msg::ActuatorCommandPubSubType> command_reader_;

  linear_hover::Plant plant_;
  linear_hover::Command command_{linear_hover::Command::Zero()};
  msg::PlantState state_msg_{};
  msg::ActuatorCommand command_msg_{};
  run::RunTiming timing_;
  std::uint64_t k_{0};
  std::uint64_t seq_{0};
  std::uint64_t last_command_seq_{0};
  std::uint64_t commands_applied_{0};
  std::uint64_t rejected_commands_{0};
  bool done_{false};
};

}  // namespace heli::services
