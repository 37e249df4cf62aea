#pragma once
// heli-sensors: the sensors role (run::SensorStage, the IMU / AHRS emulation) as a DDS service.
// On each PlantState(k) it samples the truth once and publishes SensorSample(k); a PlantState(k)
// seen again (the plant's lockstep retransmission) re-publishes the cached SensorSample(k)
// without stepping the stage, so the noise RNG draws exactly once per step.
#include <spdlog/logger.h>

#include <memory>

#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/probe/loop_probe.hpp"
#include "heli/run/sensor_stage.hpp"
#include "heli/runtime/options.hpp"
#include "heli/runtime/service_loop.hpp"
#include "plant_state.h"
#include "plant_statePubSubTypes.h"
#include "sensor_sample.h"
#include "sensor_samplePubSubTypes.h"

namespace heli::services {

struct SensorsCounters {
  std::uint64_t samples{0};      ///< new samples computed and published [-]
  std::uint64_t republished{0};  ///< cached samples sent again for a repeated step [-]
  std::uint64_t rejected{0};     ///< PlantStates refused by validation [-]
  std::uint64_t stale{0};        ///< PlantStates older than the last step, ignored [-]
  std::uint64_t before_run{0};   ///< PlantStates taken before mode=run, ignored [-]
};

class SensorsApp {
 public:
  static constexpr const char* kName = "heli-sensors";
  static constexpr const char* kIdentity = "sensors";  ///< DDS-Security certificate name
  /// --help text.
  static constexpr const char* kHelp =
      "heli-sensors: the IMU (gyro [rad/s], accelerometer [m/s^2]) and AHRS (ZYX Euler [rad])\n"
      "emulation of the scenario's sensor file (noise, bias, decimation, delay, dropouts) as a\n"
      "DDS service. Samples each heli/plant_state once and publishes heli/sensor_sample with\n"
      "the same step; starts in state ready and samples only after mode=run.";

  /// Configures the sensors role from `inputs`. Throws on bad inputs.
  SensorsApp(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& opts,
             const run::RunInputs& inputs, std::shared_ptr<spdlog::logger> log);

  /// Runs until mode=stop or a stop signal; returns the exit code.
  int run();

 private:
  void on_state(const msg::PlantState& m) noexcept;
  bool lifecycle() noexcept;

  runtime::ServiceLoop loop_;
  dds::Reader<msg::PlantState, msg::PlantStatePubSubType> state_reader_;
  dds::Writer<msg::SensorSample, msg::SensorSamplePubSubType> sample_writer_;
  probe::LoopProbe probe_{"sensors"};
  probe::Channel* hop_{nullptr};      // plant_to_sensors [ns]
  probe::Channel* compute_{nullptr};  // sensor_update [ns]
  run::SensorStage sensors_;
  msg::PlantState state_msg_{};
  msg::SensorSample sample_msg_{};
  std::uint64_t last_step_{0};
  bool have_sample_{false};
  bool running_{false};
  std::uint64_t seq_{0};
  std::uint64_t last_state_seq_{0};
  SensorsCounters counters_{};
};

}  // namespace heli::services
