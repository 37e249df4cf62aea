// service.loop: heli-plant, heli-sensors and heli-controller as three processes in
// lockstep, this test playing the supervisor's part of the protocol (mode=arm, mode=run, one
// AttitudeReference per PlantState(k), mode=stop). Every ActuatorCommand(k), ControllerTelemetry(k)
// and PlantState(k) the test receives must equal heli-sim's (sim::ClosedLoop) row k EXACTLY: the
// services call the same library functions in the same order. DDS domain 133. Asserts equality
// and counts only, never timing. A second case runs the same in realtime (domain 134) and checks
// completion, exit codes and /dev/shm only.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "actuator_commandPubSubTypes.h"
#include "attitude_referencePubSubTypes.h"
#include "controller_telemetryPubSubTypes.h"
#include "heli/config/run_yaml.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "heli/runtime/mode_follower.hpp"
#include "heli/runtime/process.hpp"
#include "heli/sim/closed_loop.hpp"
#include "plant_statePubSubTypes.h"
#include "service_process.hpp"

namespace heli::test {
namespace {

constexpr int kDomain = 133;          // lockstep
constexpr int kRealtimeDomain = 134;  // realtime
// The paper scenario cut to its first roll step (the step at 1.0 s, then 0.5 s of response).
constexpr const char* kShortDuration = "duration_s: 1.5";
// Safety nets only: a broken loop fails instead of hanging.
constexpr auto kStartTimeout = std::chrono::seconds(30);
constexpr auto kArmTimeout = std::chrono::seconds(10);
constexpr auto kRunTimeout = std::chrono::seconds(120);
constexpr auto kExitTimeout = std::chrono::seconds(30);
constexpr double kWaitSliceS = 0.05;
// Steps the test may miss seeing a command or telemetry of (KEEP_LAST 1, best effort: a sample
// can be replaced before the test takes it, more often on a loaded CI machine); the plant
// itself never misses one in lockstep. The bound proves the comparison ran, not a loss rate.
constexpr double kMinComparedFraction = 0.25;

// The paper scenario with a shorter duration and absolute paths, in a temporary file.
std::string write_short_scenario() {
  std::ifstream in(kPaperScenario);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string dur = "duration_s: 20.0";
  text.replace(text.find(dur), dur.size(), kShortDuration);
  const std::string rel = "../config/";
  const std::string abs = std::string(HELI_DEPLOY_DIR) + "/config/";
  for (std::size_t pos = text.find(rel); pos != std::string::npos; pos = text.find(rel, pos)) {
    text.replace(pos, rel.size(), abs);
    pos += abs.size();
  }
  const std::string path =
      testing::TempDir() + "heli_loop_lockstep_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

template <typename Pred>
bool wait_for(dds::WaitSet& ws, std::chrono::seconds timeout, Pred pred) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    ws.wait(kWaitSliceS);
  }
  return true;
}

struct LoopRun {
  std::vector<std::optional<msg::ActuatorCommand>> commands;
  std::vector<std::optional<msg::ControllerTelemetry>> telemetry;
  std::vector<std::optional<msg::PlantState>> states;
  std::vector<int> exit_codes;
  std::vector<std::string> leftover_shm;
  bool matched{false};
  bool finished{false};
};

// heli-launch's start-up policy (heli/runtime/process.hpp): the services start
// runtime::kStartStagger apart, and a loop that never matched is stopped and started again with
// fresh participants.
using runtime::kStartAttempts;
using runtime::kStartStagger;

LoopRun run_loop_once(const sim::ClosedLoop& loop, const std::string& scenario, int domain,
                      const std::string& clock_name, dds::ClockMode clock);

// Starts the three services with `mode`, plays the supervisor until PlantState(total) and stops
// them with mode=stop.
LoopRun run_loop(const sim::ClosedLoop& loop, const std::string& scenario, int domain,
                 const std::string& clock_name, dds::ClockMode clock) {
  LoopRun run;
  for (int attempt = 1; attempt <= kStartAttempts; ++attempt) {
    run = run_loop_once(loop, scenario, domain, clock_name, clock);
    if (run.matched) break;
    std::fprintf(stderr, "service.loop: attempt %d of %d never matched\n", attempt, kStartAttempts);
  }
  return run;
}

LoopRun run_loop_once(const sim::ClosedLoop& loop, const std::string& scenario, int domain,
                      const std::string& clock_name, dds::ClockMode clock) {
  const std::uint64_t total = loop.total_steps();
  const double dt = 1.0 / loop.inputs().scenario.plant_rate_hz;
  LoopRun run;
  run.commands.resize(total + 1);
  run.telemetry.resize(total + 1);
  run.states.resize(total + 1);
  auto& commands = run.commands;
  auto& telemetry = run.telemetry;
  auto& states = run.states;
  auto& exit_codes = run.exit_codes;
  const std::set<std::string> shm_before = dds_shm_files();
  {
    dds::WaitSet ws;
    dds::Participant p(test_participant(domain));
    runtime::ModeWriter mode_writer(p, dds::kTopicModeCommand, dds::kQosLatched);
    dds::Writer<msg::AttitudeReference, msg::AttitudeReferencePubSubType> ref_writer(
        p, dds::kTopicAttitudeReference, dds::kQosLoopStream);
    dds::Reader<msg::PlantState, msg::PlantStatePubSubType> state_reader(p, dds::kTopicPlantState,
                                                                         dds::kQosLoopStream);
    dds::Reader<msg::ActuatorCommand, msg::ActuatorCommandPubSubType> cmd_reader(
        p, dds::kTopicActuatorCommand, dds::kQosLoopStream);
    dds::Reader<msg::ControllerTelemetry, msg::ControllerTelemetryPubSubType> tel_reader(
        p, dds::kTopicControllerTelemetry, dds::kQosLoopStream);
    runtime::HeartbeatReader hb_plant(p, dds::kTopicHeartbeatPlant, dds::kQosHeartbeat);
    runtime::HeartbeatReader hb_sensors(p, dds::kTopicHeartbeatSensors, dds::kQosHeartbeat);
    runtime::HeartbeatReader hb_controller(p, dds::kTopicHeartbeatController, dds::kQosHeartbeat);
    ws.attach(state_reader);
    ws.attach(cmd_reader);
    ws.attach(tel_reader);

    std::vector<std::string> args = service_args(domain, clock_name);
    args[1] = scenario;
    std::vector<pid_t> pids;
    for (const char* name : {"heli-plant", "heli-sensors", "heli-controller"}) {
      if (!pids.empty()) std::this_thread::sleep_for(kStartStagger);
      pids.push_back(spawn_process(service_binary(name), args));
      if (pids.back() <= 0) return run;
    }

    // WHEN all three are matched, the test commands mode=run (lockstep) ...
    run.matched = wait_for(ws, kStartTimeout, [&] {
      return mode_writer.matched() >= 3 && ref_writer.matched() >= 1 &&
             state_reader.matched() >= 1 && cmd_reader.matched() >= 1 &&
             tel_reader.matched() >= 1 && hb_plant.matched() >= 1 && hb_sensors.matched() >= 1 &&
             hb_controller.matched() >= 1;
    });
    msg::ModeCommand mode;
    mode.clock(static_cast<std::uint8_t>(clock));
    mode.run_id(1);
    // ... mode=arm, and mode=run once every service says armed: a service arms only when its
    // own inputs are matched, which the test's matches alone do not prove (a handshake between
    // two services can be lost too, as heli-launch's second start covers)
    if (run.matched) {
      mode.mode(static_cast<std::uint8_t>(dds::Mode::kArm));
      dds::stamp(mode, 1);
      mode_writer.write(mode);
      bool armed[3] = {false, false, false};
      runtime::HeartbeatReader* heartbeats[3] = {&hb_plant, &hb_sensors, &hb_controller};
      msg::Heartbeat hb;  // heartbeats are polled (10 Hz and on each state change)
      run.matched = wait_for(ws, kArmTimeout, [&] {
        for (int i = 0; i < 3; ++i) {
          while (heartbeats[i]->take_next(hb)) {
            armed[i] =
                armed[i] || hb.state() == static_cast<std::uint8_t>(dds::ServiceState::kArmed);
          }
        }
        return armed[0] && armed[1] && armed[2];
      });
    }
    if (!run.matched) {
      for (const pid_t pid : pids) kill(pid, SIGTERM);
      for (const pid_t pid : pids) exit_codes.push_back(wait_process(pid, kExitTimeout));
      return run;
    }
    mode.mode(static_cast<std::uint8_t>(dds::Mode::kRun));
    dds::stamp(mode, 2);
    mode_writer.write(mode);

    // ... and answers every PlantState(k) with AttitudeReference(k) until PlantState(total)
    msg::PlantState s;
    msg::ActuatorCommand c;
    msg::ControllerTelemetry t;
    msg::AttitudeReference ref;
    std::uint64_t ref_seq = 0;
    run.finished = wait_for(ws, kRunTimeout, [&] {
      while (cmd_reader.take_next(c)) {
        if (c.step() <= total && !commands[c.step()]) commands[c.step()] = c;
      }
      while (tel_reader.take_next(t)) {
        if (t.step() <= total && !telemetry[t.step()]) telemetry[t.step()] = t;
      }
      while (state_reader.take_next(s)) {
        if (s.step() > total) continue;
        if (!states[s.step()]) states[s.step()] = s;
        const double tk = static_cast<double>(s.step()) * dt;
        dds::to_msg(loop.references().at(tk), tk, ref);
        ref.step(s.step());
        dds::stamp(ref, ++ref_seq);
        ref_writer.write(ref);  // a repeated step gets the same reference again
      }
      return states[total].has_value();
    });
    mode.mode(static_cast<std::uint8_t>(dds::Mode::kStop));
    dds::stamp(mode, 3);
    mode_writer.write(mode);
    for (const pid_t pid : pids) {
      exit_codes.push_back(wait_process(pid, kExitTimeout));
    }
  }

  run.leftover_shm = new_files(shm_before, dds_shm_files());
  return run;
}

TEST(LoopLockstep, GivenThreeServicesInLockstep_WhenRunToTheEnd_ThenEveryStepEqualsHeliSim) {
  // GIVEN the reference run of heli-sim's closed loop on the short paper scenario
  const std::string scenario = write_short_scenario();
  sim::ClosedLoop loop;
  loop.configure(config::load_run_inputs(scenario));
  while (loop.step()) {
  }
  ASSERT_EQ(loop.status(), sim::RunStatus::kCompleted);
  const std::uint64_t total = loop.total_steps();
  ASSERT_EQ(loop.rows().size(), total);

  // ... and the three services started in lockstep on their own domain, the test as supervisor
  // WHEN the test commands mode=run (lockstep), answers every PlantState(k) with
  // AttitudeReference(k) until PlantState(total), then commands mode=stop
  const LoopRun run = run_loop(loop, scenario, kDomain, "lockstep", dds::ClockMode::kLockstep);
  const auto& commands = run.commands;
  const auto& telemetry = run.telemetry;
  const auto& states = run.states;
  EXPECT_TRUE(run.matched);
  EXPECT_TRUE(run.finished);
  // THEN every service stopped with 0 on mode=stop and left no shared memory behind
  ASSERT_EQ(run.exit_codes.size(), 3U);
  for (const int rc : run.exit_codes) EXPECT_EQ(rc, 0);
  EXPECT_TRUE(run.leftover_shm.empty());
  std::remove(scenario.c_str());

  // ... and each step the test saw equals heli-sim's row bit for bit
  std::uint64_t compared = 0;
  std::uint64_t state_compared = 0;
  for (std::uint64_t k = 0; k < total; ++k) {
    const sim::Row& row = loop.rows()[k];
    if (states[k]) {
      ++state_compared;
      for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(states[k]->euler_rad()[i], row.angle[i]) << "step " << k << " angle " << i;
      }
    }
    if (!commands[k] || !telemetry[k]) continue;
    ++compared;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(commands[k]->blade_pitch_rad()[i], row.command[i]) << "step " << k;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(telemetry[k]->angle_est()[i], row.angle_est[i]) << "step " << k;
      EXPECT_EQ(telemetry[k]->disturbance_est()[i], row.disturbance_est[i]) << "step " << k;
      EXPECT_EQ(telemetry[k]->u()[i], row.u[i]) << "step " << k;
    }
    if (HasFailure()) break;  // one step's report is enough
  }
  std::printf("compared %llu of %llu steps bit for bit (plant states: %llu)\n",
              static_cast<unsigned long long>(compared), static_cast<unsigned long long>(total),
              static_cast<unsigned long long>(state_compared));
  EXPECT_EQ(state_compared, total);  // the plant re-sends until the step is answered
  EXPECT_GE(static_cast<double>(compared), kMinComparedFraction * static_cast<double>(total));
}

TEST(LoopRealtime, GivenThreeServicesInRealtime_WhenRunToTheEnd_ThenCompletesAndStopsCleanly) {
  // GIVEN the short paper scenario and the three services started in realtime mode
  const std::string scenario = write_short_scenario();
  sim::ClosedLoop loop;
  loop.configure(config::load_run_inputs(scenario));
  // WHEN the test plays the supervisor until PlantState(total), then commands mode=stop
  const LoopRun run =
      run_loop(loop, scenario, kRealtimeDomain, "realtime", dds::ClockMode::kRealtime);
  std::remove(scenario.c_str());
  // THEN the plant reached the last step, the controller answered, every service exited 0 and
  // no shared memory was left behind (counts only: realtime timing is not asserted)
  EXPECT_TRUE(run.matched);
  EXPECT_TRUE(run.finished);
  std::uint64_t commands = 0;
  for (const auto& c : run.commands) commands += c.has_value() ? 1U : 0U;
  EXPECT_GT(commands, 0U);
  ASSERT_EQ(run.exit_codes.size(), 3U);
  for (const int rc : run.exit_codes) EXPECT_EQ(rc, 0);
  EXPECT_TRUE(run.leftover_shm.empty());
}

}  // namespace
}  // namespace heli::test
