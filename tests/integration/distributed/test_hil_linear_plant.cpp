// integration.distributed.hil_linear_plant: the plant contract (docs/hil-contract.md) proven by
// replacing the plant. heli-plant-linear (the linear hover model, written against the contract
// like a hardware bridge) runs with the unchanged heli-sensors, heli-controller and
// heli-supervisor on deploy/scenarios/hil_linear.yaml (domains 142-144).
//
// The scenario's criteria (overshoot <= 10 %, settling <= 1.5 s roll and pitch, 2 s yaw) are
// judged on a lockstep run, where timing cannot move them. The realtime
// run proves what a bridge lives by (its clock, the exit codes, every step followed, failsafe
// holds released); how fast its steps settle depends on the machine (under AddressSanitizer on a
// 2-core machine one pitch step once missed its 2 % band for 2.5 s), so it is not asserted.
// Measured on an idle machine, realtime: roll 3.4 % / 0.63 s, pitch 1.9 % / 0.73 s, yaw 0.5 % /
// 0.64 s; lockstep: 3.7 % / 0.63 s, 1.9 % / 0.73 s, 0.6 % / 0.64 s.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "launch_process.hpp"

namespace heli::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = kDeploy + "/scenarios/hil_linear.yaml";

class HilLinearPlant : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("heli_hil_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string logs() const { return run_logs(dir_ / "launch.txt", dir_ / "out"); }

  fs::path dir_;
};

// Every step of every channel in `s`, with the channel's name.
template <typename F>
void for_each_step(const nlohmann::json& s, F&& f) {
  for (const char* ch : {"roll", "pitch", "yaw"}) {
    for (const nlohmann::json& step : s.at(ch).at("steps")) f(std::string(ch), step);
  }
}

TEST_F(HilLinearPlant, GivenLinearPlantInPlaceOfHeliPlant_WhenLockstepRun_ThenPassesItsCriteria) {
  // GIVEN heli-launch with --plant heli-plant-linear, lockstep, the hil_linear scenario
  const fs::path out = dir_ / "out";
  // WHEN the run is launched
  const int code = run_launch({"--plant", "heli-plant-linear", "--scenario", kScenario, "--mode",
                               "lockstep", "--domain", "143", "--out", out.string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN it passes the scenario's own criteria (exit 0, "pass": true) with the linear model as
  // the plant ...
  ASSERT_EQ(code, 0) << logs();
  EXPECT_TRUE(contains(slurp(out / "plant.log"), "plant-linear: linear hover model")) << logs();
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s.at("status"), "completed") << s.dump(2);
  EXPECT_TRUE(s.at("pass").get<bool>()) << s.dump(2);
  // ... judged on every step: each criterion names the step its value came from, and every
  // step settled before the run ended.
  for (const nlohmann::json& c : s.at("criteria")) {
    EXPECT_EQ(c.at("event"), "step") << c.dump();
    EXPECT_TRUE(c.at("event_t_s").is_number()) << c.dump();
  }
  std::size_t judged = 0;
  for_each_step(s, [&](const std::string& ch, const nlohmann::json& step) {
    ++judged;
    EXPECT_TRUE(step.at("settled").get<bool>()) << ch << " " << step.dump(2);
  });
  EXPECT_EQ(judged, 5u) << "hil_linear.yaml has two roll, two pitch and one yaw step";
}

TEST_F(HilLinearPlant,
       GivenLinearPlantInPlaceOfHeliPlant_WhenRealtimeRun_ThenContractHoldsAndEveryStepIsFollowed) {
  // GIVEN heli-launch with --plant heli-plant-linear, realtime, the hil_linear scenario
  const fs::path out = dir_ / "out";
  // WHEN the run is launched
  const int code = run_launch({"--plant", "heli-plant-linear", "--scenario", kScenario, "--mode",
                               "realtime", "--domain", "142", "--out", out.string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN the run completes (exit 0, or 3 if a hiccup broke a tight criterion) and every
  // service exits 0 ...
  EXPECT_TRUE(code == 0 || code == 3) << "exit " << code << "\n" << logs();
  const std::string launch = slurp(out / "launch.log");
  for (const char* svc : {"plant", "sensors", "controller"}) {
    EXPECT_TRUE(contains(launch, std::string(svc) + " exited with code 0")) << svc << "\n"
                                                                            << logs();
  }
  // ... the plant really was the linear model (not heli-plant) ...
  EXPECT_TRUE(contains(launch, "/heli-plant-linear)")) << logs();
  EXPECT_TRUE(contains(slurp(out / "plant.log"), "plant-linear: linear hover model")) << logs();
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s.at("status"), "completed") << s.dump(2);
  EXPECT_EQ(code == 0, s.at("pass").get<bool>()) << s.dump(2);
  // ... every step was followed: it rose to 90 % and ended its window near the reference. How
  // fast it settled is the lockstep test's to judge: here it depends on the machine's timing.
  std::size_t followed = 0;
  for_each_step(s, [&](const std::string& ch, const nlohmann::json& step) {
    ++followed;
    EXPECT_TRUE(step.at("rise_time_s").is_number()) << ch << " " << step.dump(2);
    EXPECT_LT(step.at("steady_state_error_deg").get<double>(), 0.5) << ch << " " << step.dump(2);
  });
  EXPECT_EQ(followed, 5u);
  // ... and the controller's failsafe hold, if a scheduling hiccup of a shared machine ever
  // starves it of sensor samples for 25 ms (a test building a container image next to it can),
  // was released every time it was entered: a count, not a timing.
  const std::string ctl = slurp(out / "controller.log");
  std::size_t entered = 0;
  std::size_t released = 0;
  for (std::size_t at = ctl.find("FAILSAFE"); at != std::string::npos;
       at = ctl.find("FAILSAFE", at + 1)) {
    ++entered;
  }
  for (std::size_t at = ctl.find("failsafe hold released"); at != std::string::npos;
       at = ctl.find("failsafe hold released", at + 1)) {
    ++released;
  }
  EXPECT_EQ(entered, released) << logs();
  EXPECT_LE(entered, 3u) << "the linear plant starved the controller repeatedly\n" << logs();
}

TEST_F(HilLinearPlant, GivenUnknownPlantProgram_WhenLaunched_ThenExit1NamingPlantAndNothingStarts) {
  // GIVEN --plant naming no program  WHEN launched
  const fs::path out = dir_ / "out";
  const int code = run_launch({"--plant", "heli-plant-nonexistent", "--scenario", kScenario,
                               "--domain", "144", "--out", out.string()},
                              dir_ / "launch.txt");
  // THEN exit 1, the message names --plant and the value, and no service was started
  EXPECT_EQ(code, 1) << logs();
  const std::string text = slurp(out / "launch.log");
  EXPECT_TRUE(contains(text, "--plant: got 'heli-plant-nonexistent'")) << logs();
  EXPECT_FALSE(fs::exists(out / "supervisor.log")) << logs();
}

}  // namespace
}  // namespace heli::test
