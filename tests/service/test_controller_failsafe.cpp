// service.controller.failsafe: heli-controller alone in realtime, this test feeding it
// SensorSamples and references. When the samples stop, the controller must command the nominal
// trim with kCommandFlagFailsafeHold and report state holding; when they return, it must fly
// again (no hold flag, state running). Non-finite samples are counted, never flown. DDS domain
// 135. Asserts what is eventually seen (safety timeouts only), never how fast.
#include <gtest/gtest.h>

#include <csignal>
#include <limits>

#include "actuator_commandPubSubTypes.h"
#include "attitude_referencePubSubTypes.h"
#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "heli/runtime/mode_follower.hpp"
#include "sensor_samplePubSubTypes.h"
#include "service_process.hpp"

namespace heli::test {
namespace {

constexpr int kDomain = 135;
constexpr auto kTimeout = std::chrono::seconds(30);  // safety net only
constexpr double kSliceS = 0.001;                    // the test's sample period [s]

struct Seen {
  bool hold_command{false};
  bool flying_command{false};
  bool holding_state{false};
  bool running_state{false};
  std::uint64_t rejected_inputs{0};
};

TEST(ControllerFailsafe, GivenRealtimeController_WhenSamplesStopThenReturn_ThenHoldsTrimThenFlies) {
  // GIVEN heli-controller in realtime, commanded to run, fed valid samples and references
  const std::set<std::string> shm_before = dds_shm_files();
  int exit_code = -2;
  Seen corrupt, before_gap, during_gap, after_gap;
  {
    dds::WaitSet ws;
    // The test is sensors and supervisor at once, which no single identity may be: plain DDS.
    dds::Participant p(test_participant(kDomain, /*secure=*/false));
    runtime::ModeWriter mode_writer(p, dds::kTopicModeCommand, dds::kQosLatched);
    dds::Writer<msg::SensorSample, msg::SensorSamplePubSubType> sample_writer(
        p, dds::kTopicSensorSample, dds::kQosLoopStream);
    dds::Writer<msg::AttitudeReference, msg::AttitudeReferencePubSubType> ref_writer(
        p, dds::kTopicAttitudeReference, dds::kQosLoopStream);
    dds::Reader<msg::ActuatorCommand, msg::ActuatorCommandPubSubType> cmd_reader(
        p, dds::kTopicActuatorCommand, dds::kQosLoopStream);
    runtime::HeartbeatReader hb(p, dds::kTopicHeartbeatController, dds::kQosHeartbeat);
    ws.attach(cmd_reader);
    ws.attach(hb);
    std::vector<std::string> args = service_args(kDomain, "realtime");
    args.insert(args.end(), {"--security", "off"});
    const pid_t pid = spawn_process(service_binary("heli-controller"), args);
    ASSERT_GT(pid, 0);
    const auto until = [&](auto pred) {
      const auto end = std::chrono::steady_clock::now() + kTimeout;
      while (!pred() && std::chrono::steady_clock::now() < end) ws.wait(kSliceS);
      return pred();
    };
    EXPECT_TRUE(until([&] {
      return mode_writer.matched() > 0 && sample_writer.matched() > 0 && ref_writer.matched() > 0 &&
             cmd_reader.matched() > 0 && hb.matched() > 0;
    }));
    msg::ModeCommand mode;
    mode.mode(static_cast<std::uint8_t>(dds::Mode::kRun));
    mode.clock(static_cast<std::uint8_t>(dds::ClockMode::kRealtime));
    mode.run_id(1);
    dds::stamp(mode, 1);
    mode_writer.write(mode);

    std::uint64_t k = 0;
    msg::SensorSample sample;
    msg::AttitudeReference ref;
    const auto send = [&](bool non_finite) {
      sensors::SensorSample s;
      s.t_s = static_cast<double>(k) * kSliceS;
      s.seq = k;
      s.gyro_fresh = s.accel_fresh = s.attitude_fresh = true;
      s.accel_mps2 = math::Vec3(0.0, 0.0, -9.80665);
      dds::to_msg(s, sample);
      sample.step(k);
      if (non_finite) sample.attitude_rad()[0] = std::numeric_limits<double>::quiet_NaN();
      dds::stamp(sample, k + 1);
      dds::to_msg(math::Euler{}, s.t_s, ref);
      ref.step(k);
      dds::stamp(ref, k + 1);
      ref_writer.write(ref);
      sample_writer.write(sample);
      ++k;
    };
    const auto observe = [&](Seen& seen) {
      msg::ActuatorCommand c;
      while (cmd_reader.take_next(c)) {
        if ((c.flags() & dds::kCommandFlagFailsafeHold) != 0) {
          seen.hold_command = true;
        } else {
          seen.flying_command = true;
        }
      }
      msg::Heartbeat h;
      while (hb.take_next(h)) {
        seen.holding_state |= h.state() == static_cast<std::uint8_t>(dds::ServiceState::kHolding);
        seen.running_state |= h.state() == static_cast<std::uint8_t>(dds::ServiceState::kRunning);
        seen.rejected_inputs = h.rejected_inputs();
      }
    };
    // WHEN non-finite samples come first, then valid ones, then none, then valid ones again
    EXPECT_TRUE(until([&] {
      send(true);
      observe(corrupt);
      return corrupt.rejected_inputs >= 1;
    }));
    EXPECT_TRUE(until([&] {
      send(false);
      observe(before_gap);
      return before_gap.flying_command && before_gap.running_state;
    }));
    EXPECT_TRUE(until([&] {
      observe(during_gap);
      return during_gap.hold_command && during_gap.holding_state;
    }));
    EXPECT_TRUE(until([&] {
      send(false);
      observe(after_gap);
      return after_gap.flying_command && after_gap.running_state;
    }));
    kill(pid, SIGTERM);
    exit_code = wait_process(pid, kTimeout);
  }
  // THEN it flew on valid data, counted the non-finite samples, held trim (flag + state holding)
  // while data was missing, flew again once data returned, and stopped cleanly
  EXPECT_GE(corrupt.rejected_inputs, 1U);
  EXPECT_FALSE(corrupt.flying_command);  // nothing was flown on a non-finite sample
  EXPECT_TRUE(before_gap.flying_command);
  EXPECT_FALSE(before_gap.hold_command);
  EXPECT_TRUE(during_gap.hold_command);
  EXPECT_TRUE(during_gap.holding_state);
  EXPECT_TRUE(after_gap.flying_command);
  EXPECT_TRUE(after_gap.running_state);
  EXPECT_EQ(exit_code, 0);
  EXPECT_TRUE(new_files(shm_before, dds_shm_files()).empty());
}

}  // namespace
}  // namespace heli::test
