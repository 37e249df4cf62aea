// integration.distributed.hil_linear_plant: the plant contract (docs/hil-contract.md) proven by
// replacing the plant. heli-plant-linear (the linear hover model, written against the contract
// like a hardware bridge, realtime only) runs with the unchanged heli-sensors, heli-controller
// and heli-supervisor on deploy/scenarios/hil_linear.yaml (domains 142-144).
//
// A realtime run on a shared 2-core machine can be hit by scheduling hiccups, so the bounds here
// are generous (every first step settles within 3 s, overshoot < 15 %, steady-state error
// < 0.5 deg) and the scenario's tighter criteria (overshoot <= 10 %, settling <= 1.5 s roll and
// pitch, 2 s yaw) may fail (exit 3) without failing the test. Measured on an idle machine: roll
// 2.4 % / 0.93 s, pitch 2.2 % / 0.73 s, yaw 0.5 % / 0.64 s; under a parallel test load pitch
// settling once took 1.74 s. Nothing here asserts on timing.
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

TEST_F(HilLinearPlant,
       GivenLinearPlantInPlaceOfHeliPlant_WhenRealtimeRun_ThenTracksWithinCriteria) {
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
  // ... and the recorded steps were tracked: every step of every channel measured and bounded
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s.at("status"), "completed") << s.dump(2);
  EXPECT_EQ(code == 0, s.at("pass").get<bool>()) << s.dump(2);
  for (const char* ch : {"roll", "pitch", "yaw"}) {
    const nlohmann::json& c = s.at(ch);
    ASSERT_TRUE(c.at("overshoot_pct").is_number()) << ch << " " << c.dump(2);
    ASSERT_TRUE(c.at("settling_time_s").is_number()) << ch << " did not settle: " << c.dump(2);
    EXPECT_LT(c.at("overshoot_pct").get<double>(), 15.0) << ch;
    EXPECT_LT(c.at("settling_time_s").get<double>(), 3.0) << ch;
    EXPECT_LT(c.at("steady_state_error_deg").get<double>(), 0.5) << ch;
  }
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

TEST_F(HilLinearPlant, GivenLinearPlant_WhenLockstepRequested_ThenPlantRefusesNamingRealtime) {
  // GIVEN the linear plant, which like a hardware bridge has no lockstep
  const fs::path out = dir_ / "out";
  // WHEN a lockstep run is launched
  const int code = run_launch({"--plant", "heli-plant-linear", "--scenario", kScenario, "--mode",
                               "lockstep", "--domain", "143", "--out", out.string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN the run fails and the plant says why (exit 1, "realtime only")
  EXPECT_NE(code, 0) << logs();
  const std::string plant = slurp(out / "plant.log");
  EXPECT_TRUE(contains(plant, "realtime only")) << logs();
  EXPECT_TRUE(contains(plant, "heli-plant-linear: exit 1")) << logs();
  EXPECT_TRUE(contains(slurp(out / "launch.log"), "plant exited with code 1")) << logs();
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
