// summarise() on synthetic recordings with known answers: which window each metric sees,
// yaw across +-180 deg, disturbances per axis, criteria and run status.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "heli/sim/summary.hpp"

namespace heli::sim {
namespace {

constexpr double kDt = 0.001;
constexpr double kTau = 0.2;  // first-order response time constant [s]

scenario::ReferenceSegment step(double t0, double amp_rad) {
  scenario::ReferenceSegment s;
  s.type = scenario::SignalType::kStep;
  s.t_start_s = t0;
  s.amplitude_rad = amp_rad;
  return s;
}

// Rows where every channel follows a first-order lag of its own reference (trim + scenario),
// with time constant tau_s(t) [s].
std::vector<Row> first_order_rows(
    const scenario::Scenario& sc, const math::Euler& trim,
    double (*tau_s)(double) = [](double) { return kTau; }) {
  std::vector<Row> rows;
  const scenario::ReferenceGenerator gen(sc.references, trim);
  double y[3] = {0.0, 0.0, 0.0};  // response relative to trim
  for (int k = 0; k < static_cast<int>(sc.duration_s / kDt); ++k) {
    Row r;
    r.t_s = k * kDt;
    const math::Euler ref = gen.at(r.t_s);
    r.reference = {ref.roll_rad, ref.pitch_rad, ref.yaw_rad};
    const double base[3] = {trim.roll_rad, trim.pitch_rad, trim.yaw_rad};
    for (std::size_t c = 0; c < 3; ++c) {
      const double target = sc.references[c].value(r.t_s);
      r.angle[c] = math::wrap_pi(base[c] + y[c]);
      r.angle_est[c] = r.angle[c];
      r.ref_shaped[c] = r.reference[c];
      y[c] += kDt / tau_s(r.t_s) * (target - y[c]);
    }
    rows.push_back(r);
  }
  return rows;
}

// 10 deg roll steps at 1 s and back at 3 s, 6 s long, with these criteria.
scenario::Scenario two_roll_steps(std::vector<scenario::PassCriterion> criteria) {
  scenario::Scenario sc;
  sc.duration_s = 6.0;
  sc.references[0].segments = {step(1.0, 10.0 * math::kRadPerDeg),
                               step(3.0, -10.0 * math::kRadPerDeg)};
  sc.criteria = std::move(criteria);
  return sc;
}

// A body-torque step of torque_nm [N·m, body axes] from t0 [s].
scenario::DisturbanceSpec torque_at(double t0, const math::Vec3& torque_nm) {
  scenario::DisturbanceSpec d;
  d.t_start_s = t0;
  d.vector = torque_nm;
  return d;
}

RunOutcome completed(std::size_t rows) {
  RunOutcome o;
  o.steps = rows;
  return o;
}

TEST(Summary, GivenFirstOrderStep_WhenSummarised_ThenTextbookStepMetrics) {
  // GIVEN a 10 deg roll step at 1 s followed by a first-order response (tau = 0.2 s)
  scenario::Scenario sc;
  sc.duration_s = 5.0;
  sc.references[0].segments = {step(1.0, 10.0 * math::kRadPerDeg)};
  const auto rows = first_order_rows(sc, math::Euler{});
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN rise = tau ln 9, settling = tau ln 50, no overshoot, no steady error (one-step
  // Euler discretisation: within two samples)
  const ChannelSummary& roll = s.channels[0];
  ASSERT_TRUE(roll.has_step);
  EXPECT_NEAR(roll.first_step.amplitude_deg, 10.0, 1e-9);
  EXPECT_NEAR(roll.first_step.rise_time_s, kTau * std::log(9.0), 2 * kDt);
  EXPECT_NEAR(roll.first_step.settling_time_s, kTau * std::log(50.0), 2 * kDt);
  EXPECT_DOUBLE_EQ(roll.first_step.overshoot_pct, 0.0);
  EXPECT_LT(roll.first_step.steady_state_error_deg, 1e-3);
  EXPECT_EQ(roll.eso_rms_error_deg, 0.0);  // z1 was set to the angle
  EXPECT_FALSE(s.channels[1].has_step);
  EXPECT_EQ(s.status, "completed");
  EXPECT_TRUE(s.pass);
  EXPECT_DOUBLE_EQ(s.sim_time_s, 5.0);
}

TEST(Summary, GivenYawStepAcrossPi_WhenSummarised_ThenNoSpuriousTurnError) {
  // GIVEN a trim yaw of 179 deg and a +4 deg step: the reference and the angle wrap to -177
  scenario::Scenario sc;
  sc.duration_s = 4.0;
  sc.references[2].segments = {step(1.0, 4.0 * math::kRadPerDeg)};
  const auto rows = first_order_rows(sc, math::Euler{0.0, 0.0, 179.0 * math::kRadPerDeg});
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN the errors are those of a 4 deg step, not of a 360 deg jump
  const ChannelSummary& yaw = s.channels[2];
  EXPECT_LE(yaw.max_error_deg, 4.0 + 1e-9);
  EXPECT_NEAR(yaw.first_step.amplitude_deg, 4.0, 1e-9);
  EXPECT_NEAR(yaw.first_step.settling_time_s, kTau * std::log(50.0), 2 * kDt);
}

TEST(Summary, GivenStepThenDisturbance_WhenSummarised_ThenStepWindowEndsAtDisturbance) {
  // GIVEN a pitch step at 1 s, then at 3 s a y-torque during which the angle sags 2 deg
  scenario::Scenario sc;
  sc.duration_s = 6.0;
  sc.references[1].segments = {step(1.0, 5.0 * math::kRadPerDeg)};
  sc.disturbances = {torque_at(3.0, {0.0, 1.0, 0.0})};
  auto rows = first_order_rows(sc, math::Euler{});
  for (auto& r : rows) {
    if (r.t_s >= 3.0 && r.t_s < 3.5) r.angle[1] -= 2.0 * math::kRadPerDeg;
  }
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN the step metrics do not see the sag, the disturbance metrics do, on pitch only
  const ChannelSummary& pitch = s.channels[1];
  EXPECT_TRUE(pitch.first_step.settled);
  EXPECT_LT(pitch.first_step.steady_state_error_deg, 1e-3);
  ASSERT_EQ(pitch.disturbances.size(), 1u);
  EXPECT_NEAR(pitch.disturbances[0].peak_deviation_deg, 2.0, 1e-3);
  EXPECT_TRUE(pitch.disturbances[0].recovered);
  EXPECT_NEAR(pitch.disturbances[0].recovery_time_s, 0.5, 2 * kDt);
  EXPECT_NEAR(pitch.disturbances[0].iae_deg_s, 2.0 * 0.5, 0.01);
  EXPECT_TRUE(s.channels[0].disturbances.empty());
  EXPECT_TRUE(s.channels[2].disturbances.empty());
}

TEST(Summary, GivenOffsetBeforeTorque_WhenSummarised_ThenIaeCountsOnlyWhatTheTorqueAdded) {
  // GIVEN a hover whose pitch sits 0.3 deg off its reference all run (a sensor bias held), and
  //       a y-torque at 2 s that adds 1 deg for 0.4 s
  scenario::Scenario sc;
  sc.duration_s = 5.0;
  sc.disturbances = {torque_at(2.0, {0.0, 1.0, 0.0})};
  auto rows = first_order_rows(sc, math::Euler{});
  for (auto& r : rows) {
    r.angle[1] -= 0.3 * math::kRadPerDeg;
    if (r.t_s >= 2.0 && r.t_s < 2.4) r.angle[1] -= 1.0 * math::kRadPerDeg;
  }
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN the IAE is the added 1 deg x 0.4 s, not also the 0.3 deg x 3 s the channel already had
  ASSERT_EQ(s.channels[1].disturbances.size(), 1u);
  EXPECT_NEAR(s.channels[1].disturbances[0].iae_deg_s, 0.4, 0.01);
  //      while peak and recovery stay against the reference (1.3 deg, back within 0.5 deg)
  EXPECT_NEAR(s.channels[1].disturbances[0].peak_deviation_deg, 1.3, 1e-3);
  EXPECT_NEAR(s.channels[1].disturbances[0].recovery_time_s, 0.4, 2 * kDt);
}

TEST(Summary, GivenCriteria_WhenSummarised_ThenUnmeasurableFailsAndPassNeedsAll) {
  scenario::Scenario sc;
  sc.duration_s = 4.0;
  sc.references[0].segments = {step(1.0, 10.0 * math::kRadPerDeg)};
  sc.criteria = {{"roll", "settling_time_s", 1.0}, {"yaw", "overshoot_pct", 5.0}};
  const auto rows = first_order_rows(sc, math::Euler{});
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  ASSERT_EQ(s.criteria.size(), 2u);
  EXPECT_TRUE(s.criteria[0].pass);   // 0.78 s <= 1.0 s
  EXPECT_FALSE(s.criteria[1].pass);  // yaw has no step: NaN is not a pass
  EXPECT_TRUE(std::isnan(s.criteria[1].value.value));
  EXPECT_FALSE(s.pass);
}

TEST(Summary, GivenDisturbanceWithEmptyWindow_WhenCriterionChecked_ThenNaNAndFail) {
  // GIVEN two torque steps less than half a sample apart: the first one's window is empty
  scenario::Scenario sc;
  sc.duration_s = 3.0;
  const scenario::DisturbanceSpec roll_torque = torque_at(1.0, {5.0, 0.0, 0.0});
  const scenario::DisturbanceSpec yaw_torque = torque_at(1.0002, {0.0, 0.0, 0.1});
  sc.disturbances = {roll_torque, yaw_torque};
  sc.criteria = {{"roll", "disturbance_peak_deg", 0.01}};
  auto rows = first_order_rows(sc, math::Euler{});
  for (auto& r : rows) {
    if (r.t_s > 1.0) r.angle[0] = 8.0 * math::kRadPerDeg;  // a large roll error
  }
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN the unmeasured peak is NaN and the criterion fails instead of passing with 0
  ASSERT_EQ(s.criteria.size(), 1u);
  EXPECT_TRUE(std::isnan(s.criteria[0].value.value));
  EXPECT_FALSE(s.criteria[0].pass);
  EXPECT_FALSE(s.pass);
}

TEST(Summary, GivenSecondStepSlower_WhenCriterionChecked_ThenWorstStepJudgedAndNamed) {
  // GIVEN two roll steps, the first answered with tau = 0.2 s (settles in 0.78 s), the second
  // with tau = 0.5 s (settles in 0.5 ln 50 = 1.96 s), and a 1 s settling criterion
  const scenario::Scenario sc =
      two_roll_steps({{"roll", "settling_time_s", 1.0}, {"roll", "overshoot_pct", 1.0}});
  const auto rows =
      first_order_rows(sc, math::Euler{}, [](double t) { return t < 3.0 ? kTau : 0.5; });
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN the criterion sees the second step, names it, and fails although the first passes
  const ChannelSummary& roll = s.channels[0];
  ASSERT_EQ(roll.steps.size(), 2u);
  EXPECT_LE(roll.first_step.settling_time_s, 1.0);
  ASSERT_EQ(s.criteria.size(), 2u);
  EXPECT_NEAR(s.criteria[0].value.value, 0.5 * std::log(50.0), 2 * kDt);
  EXPECT_DOUBLE_EQ(s.criteria[0].value.event_t_s, 3.0);
  EXPECT_EQ(s.criteria[0].value.event, "step");
  EXPECT_FALSE(s.criteria[0].pass);
  EXPECT_TRUE(s.criteria[1].pass);  // neither step overshoots
  EXPECT_FALSE(s.pass);
}

TEST(Summary, GivenStepNeverSettling_WhenCriterionChecked_ThenThatStepFailsIt) {
  // GIVEN two roll steps, the second one's response frozen 1 deg short of the target
  const scenario::Scenario sc = two_roll_steps({{"roll", "settling_time_s", 5.0}});
  auto rows = first_order_rows(sc, math::Euler{});
  for (auto& r : rows) {
    if (r.t_s >= 3.5) r.angle[0] = 1.0 * math::kRadPerDeg;
  }
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN the unsettled step makes the worst settling NaN: the criterion fails, naming 3 s
  ASSERT_EQ(s.criteria.size(), 1u);
  EXPECT_TRUE(std::isnan(s.criteria[0].value.value));
  EXPECT_DOUBLE_EQ(s.criteria[0].value.event_t_s, 3.0);
  EXPECT_FALSE(s.criteria[0].pass);
}

TEST(Summary, GivenPitchStepPushingRoll_WhenSummarised_ThenCouplingFoundWithItsEvent) {
  // GIVEN a roll step at 1 s, then a 10 deg pitch step at 3 s during which roll swings 0.3 deg
  // off its reference (a triangle peaking at 3.4 s) and comes back
  scenario::Scenario sc;
  sc.duration_s = 5.0;
  sc.references[0].segments = {step(1.0, 10.0 * math::kRadPerDeg)};
  sc.references[1].segments = {step(3.0, 10.0 * math::kRadPerDeg)};
  sc.criteria = {{"roll", "coupling_pct", 2.0}, {"pitch", "coupling_pct", 2.0}};
  auto rows = first_order_rows(sc, math::Euler{});
  for (auto& r : rows) {
    const double bump = std::max(0.0, 1.0 - std::fabs(r.t_s - 3.4) / 0.2);
    r.angle[0] += 0.3 * math::kRadPerDeg * bump;
  }
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN roll's coupling from the pitch step is 0.3 / 10 = 3 % and fails a 2 % criterion,
  // named by its event; pitch felt nothing of the roll step ...
  const ChannelSummary& roll = s.channels[0];
  ASSERT_EQ(roll.couplings.size(), 1u);
  EXPECT_EQ(roll.couplings[0].from, 1u);
  EXPECT_DOUBLE_EQ(roll.couplings[0].t_s, 3.0);
  EXPECT_NEAR(roll.couplings[0].coupling_pct, 3.0, 0.01);
  ASSERT_EQ(s.criteria.size(), 2u);
  EXPECT_NEAR(s.criteria[0].value.value, 3.0, 0.01);
  EXPECT_EQ(s.criteria[0].value.event, "coupling from pitch");
  EXPECT_DOUBLE_EQ(s.criteria[0].value.event_t_s, 3.0);
  EXPECT_FALSE(s.criteria[0].pass);
  EXPECT_NEAR(s.criteria[1].value.value, 0.0, 1e-9);
  EXPECT_TRUE(s.criteria[1].pass);
  // ... and the roll step's own window ended at the pitch step: its settling is its own
  EXPECT_TRUE(roll.first_step.settled);
  EXPECT_NEAR(roll.first_step.settling_time_s, kTau * std::log(50.0), 2 * kDt);
}

TEST(Summary, GivenOtherChannelRamp_WhenSummarised_ThenStepWindowRunsThrough) {
  // GIVEN a roll step at 1 s and a yaw ramp from 2 s, roll leaving its band at 3 s
  scenario::Scenario sc;
  sc.duration_s = 5.0;
  sc.references[0].segments = {step(1.0, 10.0 * math::kRadPerDeg)};
  scenario::ReferenceSegment ramp;
  ramp.type = scenario::SignalType::kRamp;
  ramp.t_start_s = 2.0;
  ramp.amplitude_rad = 20.0 * math::kRadPerDeg;
  ramp.duration_s = 2.0;
  sc.references[2].segments = {ramp};
  auto rows = first_order_rows(sc, math::Euler{});
  for (auto& r : rows) {
    if (r.t_s >= 3.0 && r.t_s < 3.5) r.angle[0] += 0.5 * math::kRadPerDeg;
  }
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN a ramp is no jump: the roll step is judged through it and settles only after 3.5 s,
  // and no coupling is recorded
  const ChannelSummary& roll = s.channels[0];
  ASSERT_TRUE(roll.first_step.settled);
  EXPECT_GT(roll.first_step.settling_time_s, 2.4);
  EXPECT_TRUE(roll.couplings.empty());
}

TEST(Summary, GivenSimultaneousSteps_WhenSummarised_ThenNoCouplingBetweenThem) {
  // GIVEN roll and pitch stepping together at 1 s, pitch alone at 3 s
  scenario::Scenario sc;
  sc.duration_s = 5.0;
  sc.references[0].segments = {step(1.0, 10.0 * math::kRadPerDeg)};
  sc.references[1].segments = {step(1.0, 10.0 * math::kRadPerDeg),
                               step(3.0, -10.0 * math::kRadPerDeg)};
  const auto rows = first_order_rows(sc, math::Euler{});
  // WHEN summarised
  const RunSummary s = summarise(sc, "test", rows, completed(rows.size()));
  // THEN roll's own step at 1 s is not pitch's coupling (only the 3 s jump is one), and pitch
  // records none from roll
  ASSERT_EQ(s.channels[0].couplings.size(), 1u);
  EXPECT_DOUBLE_EQ(s.channels[0].couplings[0].t_s, 3.0);
  EXPECT_NEAR(s.channels[0].couplings[0].coupling_pct, 0.0, 0.01);  // its own tail: 0.004 %
  EXPECT_TRUE(s.channels[1].couplings.empty());
  EXPECT_EQ(s.channels[2].couplings.size(), 3u);  // yaw: roll and pitch at 1 s, pitch at 3 s
}

TEST(Summary, GivenDivergedRun_WhenSummarised_ThenNotAPassAndReasonKept) {
  scenario::Scenario sc;
  sc.duration_s = 2.0;
  const auto rows = first_order_rows(sc, math::Euler{});
  RunOutcome o = completed(rows.size());
  o.status = RunStatus::kDiverged;
  o.divergence_reason = "roll or pitch beyond 90 deg";
  o.divergence_time_s = 1.5;
  const RunSummary s = summarise(sc, "test", rows, o);
  EXPECT_EQ(s.status, "diverged");
  EXPECT_EQ(s.divergence_reason, "roll or pitch beyond 90 deg");
  EXPECT_FALSE(s.pass);
}

}  // namespace
}  // namespace heli::sim
