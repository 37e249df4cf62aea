#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_progress.hpp"

namespace heli::launch {
namespace {
namespace fs = std::filesystem;

constexpr const char* kHeader =
    "t_s,service,seq,state,sim_time_s,loop_count,deadline_missed,rejected_inputs,seq_gaps,"
    "period_p50_us,period_p99_us,period_max_us,latency_us\n";

/// A heartbeats.csv line as the supervisor writes it (state: 2 running, 3 holding, 5 armed).
std::string row(double t_s, const char* service, int state, double sim_s, int missed) {
  return std::to_string(t_s) + "," + service + ",1," + std::to_string(state) + "," +
         std::to_string(sim_s) + ",10," + std::to_string(missed) + ",0,0,1.0,2.0,3.0,4.0\n";
}

class RunProgressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::path(testing::TempDir()) / "run_progress_heartbeats.csv";
    fs::remove(path_);
  }
  void append(const std::string& text) { std::ofstream(path_, std::ios::app) << text; }
  fs::path path_;
};

TEST_F(RunProgressTest, GivenNoFileYet_WhenRead_ThenNothingAndAnEmptyLine) {
  // GIVEN no heartbeats.csv  WHEN read  THEN nothing new and nothing to show
  RunProgress p(path_.string(), 20.0);
  EXPECT_FALSE(p.read_new());
  EXPECT_EQ(p.line(), "");
}

TEST_F(RunProgressTest, GivenRunningHeartbeats_WhenRead_ThenTimeRateStatesAndMisses) {
  // GIVEN the plant running from t = 1 s (sim 0) to t = 3 s (sim 10 s), the others running
  append(kHeader);
  append(row(0.5, "controller", 5, 0.0, 0));
  append(row(1.0, "plant", 2, 0.0, 0));
  append(row(2.0, "sensors", 2, 5.0, 1));
  append(row(3.0, "plant", 2, 10.0, 2));
  RunProgress p(path_.string(), 20.0);
  // WHEN read
  ASSERT_TRUE(p.read_new());
  // THEN the line gives the time of 20 s, the rate 10 s sim in 2 s wall, the states in the
  // loop's order and the sum of the latest deadline misses
  EXPECT_EQ(p.line(),
            "t = 10.0 of 20.0 s (50 %), 5.0x real time | plant running, sensors running, "
            "controller armed | deadline misses 3");
  EXPECT_DOUBLE_EQ(p.sim_time_s(), 10.0);
}

TEST_F(RunProgressTest, GivenAPartLine_WhenRead_ThenTakenOnlyOnceWhole) {
  // GIVEN a heartbeat line written in two parts
  append(kHeader);
  const std::string line = row(1.0, "plant", 2, 4.0, 0);
  append(line.substr(0, 10));
  RunProgress p(path_.string(), 20.0);
  // WHEN read before and after its end arrives
  EXPECT_TRUE(p.read_new());  // the header
  EXPECT_EQ(p.line(), "");
  append(line.substr(10));
  EXPECT_TRUE(p.read_new());
  // THEN the whole line counts, once
  EXPECT_DOUBLE_EQ(p.sim_time_s(), 4.0);
  EXPECT_FALSE(p.read_new());
}

TEST_F(RunProgressTest, GivenAHoldEnteredTwice_WhenRead_ThenTwoFailsafeHoldsCounted) {
  // GIVEN the controller holding, running, holding (each state change one heartbeat)
  append(kHeader);
  append(row(1.0, "plant", 2, 1.0, 0));
  append(row(1.1, "controller", 3, 1.0, 0));
  append(row(1.2, "controller", 3, 1.1, 0));
  append(row(1.3, "controller", 2, 1.2, 0));
  append(row(1.4, "controller", 3, 1.3, 0));
  RunProgress p(path_.string(), 20.0);
  // WHEN read  THEN two holds, shown with the controller's state
  p.read_new();
  EXPECT_EQ(p.holds(), 2U);
  EXPECT_NE(p.line().find("controller holding"), std::string::npos) << p.line();
  EXPECT_NE(p.line().find("failsafe holds 2"), std::string::npos) << p.line();
}

TEST_F(RunProgressTest, GivenMalformedLines_WhenRead_ThenIgnored) {
  // GIVEN a line with too few columns, an unknown state, a NaN time, a state that is no
  // number and a time with trailing text
  append(kHeader);
  append("1.0,plant,1,2\n");
  append(row(1.0, "plant", 99, 1.0, 0));
  append("nan,plant,1,2,5.0,10,0,0,0,1,2,3,4\n");
  append("1.0,plant,1,x,5.0,10,0,0,0,1,2,3,4\n");
  append("1.0s,plant,1,2,5.0,10,0,0,0,1,2,3,4\n");
  RunProgress p(path_.string(), 20.0);
  // WHEN read  THEN nothing is shown
  p.read_new();
  EXPECT_EQ(p.line(), "");
}

}  // namespace
}  // namespace heli::launch
