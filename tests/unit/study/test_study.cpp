// The study's runner: statistics, run expansion, per-cell changes, per-run draws, effort
// figures and the parallel runner's agreement with a serial run.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "heli/study/study.hpp"

namespace heli::study {
namespace {

const std::string kDeploy = HELI_DEPLOY_DIR;
const std::string kStepTorque = kDeploy + "/scenarios/study/step_torque.yaml";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

StudyPlan two_controller_plan() {
  StudyPlan p;
  p.name = "test";
  p.seed = 7;
  p.runs_per_cell = 3;
  p.controllers = {{"tuned", kDeploy + "/config/controller/tuned.yaml", ""},
                   {"pid", kDeploy + "/config/controller/pid.yaml", ""}};
  Cell a;
  a.name = "noise_1";
  a.group = "noise";
  a.scenario_file = kStepTorque;
  a.change = Change::kNoiseScale;
  a.value = 1.0;
  a.runs = 3;
  a.flown_by = {true, true};
  Cell b = a;
  b.name = "quiet";
  b.value = 0.0;
  b.runs = 1;
  b.flown_by = {false, true};
  p.cells = {a, b};
  p.targets.tracking_cell = "noise_1";
  p.targets.disturbance_cell = "quiet";
  return p;
}

TEST(Metrics, GivenTheTables_WhenRead_ThenEveryMetricHasANameAndAUnit) {
  // A std::array initialiser one short compiles; a missing entry would be a null string.
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    ASSERT_NE(kMetricNames[m], nullptr) << m;
    ASSERT_NE(kMetricUnits[m], nullptr) << m;
    EXPECT_GT(std::string(kMetricNames[m]).size(), 0u);
  }
}

TEST(Stats, GivenValuesWithNan_WhenSummarised_ThenNanCountedApartAndMomentsHandComputed) {
  // GIVEN 1, 2, 3, 6 and two NaNs
  const Stats s = stats_of({1.0, kNaN, 2.0, 3.0, 6.0, kNaN});
  // THEN n 4, 2 missing, mean 3, sample std sqrt(14/3), range 1..6
  EXPECT_EQ(s.n, 4);
  EXPECT_EQ(s.n_nan, 2);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.std, std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 6.0);
}

TEST(Stats, GivenOneOrNoFiniteValue_WhenSummarised_ThenStdZeroOrAllNan) {
  const Stats one = stats_of({4.5});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 4.5);
  EXPECT_DOUBLE_EQ(one.std, 0.0);
  const Stats none = stats_of({kNaN, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(none.n, 0);
  EXPECT_EQ(none.n_nan, 2);
  EXPECT_TRUE(std::isnan(none.mean));
}

TEST(Expand, GivenTwoControllersAndPartlyFlownCells_WhenExpanded_ThenOrderedAndSameSeeds) {
  // GIVEN tuned flying only the 3-run cell, pid flying both
  const StudyPlan plan = two_controller_plan();
  // WHEN expanded
  const std::vector<RunSpec> specs = expand(plan);
  // THEN 3 + (3 + 1) runs, controller-major, and run i has the same seed for each controller
  ASSERT_EQ(specs.size(), 7u);
  EXPECT_EQ(specs[0].controller, 0u);
  EXPECT_EQ(specs[2].run, 2);
  EXPECT_EQ(specs[3].controller, 1u);
  EXPECT_EQ(specs[6].cell, 1u);
  for (int r = 0; r < 3; ++r)
    EXPECT_EQ(specs[static_cast<std::size_t>(r)].seed, specs[static_cast<std::size_t>(3 + r)].seed);
  EXPECT_NE(specs[0].seed, specs[1].seed);
}

TEST(Prepare, GivenEachChange_WhenPrepared_ThenOnlyThatInputMoves) {
  StudyPlan plan = two_controller_plan();
  const run::RunInputs base = prepare(plan, 0, 1);  // noise 0: a plain copy otherwise
  auto with = [&](Change c, double v) {
    plan.cells[0].change = c;
    plan.cells[0].value = v;
    return prepare(plan, 0, 0);
  };
  // noise: the scenario's scale multiplied (the file's is 1)
  EXPECT_DOUBLE_EQ(with(Change::kNoiseScale, 1.0).scenario.sensor_noise_scale, 1.0);
  EXPECT_DOUBLE_EQ(with(Change::kNoiseScale, 3.0).scenario.sensor_noise_scale, 3.0);
  EXPECT_DOUBLE_EQ(base.scenario.sensor_noise_scale, 0.0);
  // delay: added to gyro and AHRS, not to the accelerometer
  const run::RunInputs d = with(Change::kSensorDelayMs, 20.0);
  EXPECT_NEAR(d.sensors.gyro.delay_s, base.sensors.gyro.delay_s + 0.020, 1e-15);
  EXPECT_NEAR(d.sensors.attitude.delay_s, base.sensors.attitude.delay_s + 0.020, 1e-15);
  EXPECT_DOUBLE_EQ(d.sensors.accel.delay_s, base.sensors.accel.delay_s);
  // inertia and mass: the true helicopter's, the controller's model untouched
  const run::RunInputs i = with(Change::kInertiaScale, 1.3);
  EXPECT_NEAR(i.plant.inertia_kgm2(1), 1.3 * base.plant.inertia_kgm2(1), 1e-15);
  EXPECT_DOUBLE_EQ(i.nominal.inertia_kgm2(1), base.nominal.inertia_kgm2(1));
  const run::RunInputs m = with(Change::kMassScale, 0.8);
  EXPECT_NEAR(m.plant.mass_kg, 0.8 * base.plant.mass_kg, 1e-12);
  EXPECT_DOUBLE_EQ(m.nominal.mass_kg, base.nominal.mass_kg);
  // cyclic travel: lon and lat halved about mid-travel on plant and model, pedal kept
  const run::RunInputs t = with(Change::kCyclicTravel, 0.5);
  for (const model::HelicopterParams* p : {&t.plant, &t.nominal}) {
    EXPECT_NEAR(p->limits.lat_cyclic.max_rad - p->limits.lat_cyclic.min_rad,
                0.5 * (base.plant.limits.lat_cyclic.max_rad - base.plant.limits.lat_cyclic.min_rad),
                1e-15);
    EXPECT_NEAR(p->limits.lon_cyclic.max_rad + p->limits.lon_cyclic.min_rad,
                base.plant.limits.lon_cyclic.max_rad + base.plant.limits.lon_cyclic.min_rad, 1e-15);
    EXPECT_DOUBLE_EQ(p->limits.pedal.max_rad, base.plant.limits.pedal.max_rad);
  }
}

TEST(IsRandom, GivenNoiseTurbulenceOrDraws_WhenAsked_ThenRandomOnlyWithOne) {
  StudyPlan plan = two_controller_plan();
  const run::RunInputs noisy = prepare(plan, 0, 0);
  const run::RunInputs quiet = prepare(plan, 1, 1);
  EXPECT_TRUE(is_random(noisy, plan.cells[0]));
  EXPECT_FALSE(is_random(quiet, plan.cells[1]));
  // a Dryden disturbance makes even a noise-free run random
  run::RunInputs windy = quiet;
  scenario::DisturbanceSpec dryden;
  dryden.kind = scenario::DisturbanceKind::kDryden;
  windy.scenario.disturbances.push_back(dryden);
  EXPECT_TRUE(is_random(windy, plan.cells[1]));
  // and so do sensor dropouts, whatever the noise scale
  run::RunInputs lossy = quiet;
  lossy.sensors.attitude.dropout_probability = 0.01;
  EXPECT_TRUE(is_random(lossy, plan.cells[1]));
  // and so does a random mismatch draw
  Cell draw = plan.cells[1];
  draw.change = Change::kRandomMismatch;
  EXPECT_TRUE(is_random(quiet, draw));
}

TEST(InputsForRun, GivenRandomMismatch_WhenDrawn_ThenWithinSpreadReproducibleAndSeedDependent) {
  StudyPlan plan = two_controller_plan();
  Cell cell = plan.cells[0];
  cell.change = Change::kRandomMismatch;
  cell.value = 0.3;
  const run::RunInputs base = prepare(plan, 0, 0);
  // WHEN 200 seeds are drawn
  double lo = 10.0, hi = 0.0, mlo = 10.0, mhi = 0.0;
  for (std::uint64_t s = 0; s < 200; ++s) {
    const run::RunInputs in = inputs_for_run(base, cell, s);
    for (int a = 0; a < 3; ++a) {
      const double r = in.plant.inertia_kgm2(a) / base.plant.inertia_kgm2(a);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    const double m = in.plant.mass_kg / base.plant.mass_kg;
    mlo = std::min(mlo, m);
    mhi = std::max(mhi, m);
    EXPECT_DOUBLE_EQ(in.nominal.inertia_kgm2(0), base.nominal.inertia_kgm2(0));
  }
  // THEN inertia spans most of 0.7..1.3 and stays inside it, mass inside 0.8..1.2
  EXPECT_GE(lo, 0.7);
  EXPECT_LE(hi, 1.3);
  EXPECT_LT(lo, 0.75);
  EXPECT_GT(hi, 1.25);
  EXPECT_GE(mlo, 0.8);
  EXPECT_LE(mhi, 1.2);
  EXPECT_LT(mlo, 0.85);
  // the same seed draws the same helicopter and sensor seed; another seed does not
  const run::RunInputs a = inputs_for_run(base, cell, 5);
  const run::RunInputs b = inputs_for_run(base, cell, 5);
  const run::RunInputs c = inputs_for_run(base, cell, 6);
  EXPECT_EQ(a.plant.inertia_kgm2, b.plant.inertia_kgm2);
  EXPECT_EQ(a.sensors.seed, b.sensors.seed);
  EXPECT_NE(a.plant.inertia_kgm2, c.plant.inertia_kgm2);
  EXPECT_NE(a.sensors.seed, c.sensors.seed);
}

TEST(RunOne, GivenShortStepRun_WhenRun_ThenStepAndEffortFiguresExistDisturbanceOnesDoNot) {
  // GIVEN the sweep scenario cut to 2.5 s: the roll step only, no torque yet
  StudyPlan plan = two_controller_plan();
  run::RunInputs in = prepare(plan, 1, 0);
  in.scenario.duration_s = 2.5;
  // WHEN run
  const RunRecord r = run_one(in, RunSpec{1, 0, 0, 1});
  // THEN it completed, the roll step has figures and an effort, no disturbance figures
  ASSERT_TRUE(r.completed) << r.divergence_reason;
  const ChannelMetrics& roll = r.channels[0];
  EXPECT_TRUE(std::isfinite(roll[kOvershootPct]));
  EXPECT_TRUE(std::isfinite(roll[kRiseTimeS]));
  EXPECT_GT(roll[kEffortRmsDeg], 0.0);
  EXPECT_GE(roll[kSaturationTimeS], 0.0);
  EXPECT_TRUE(std::isnan(roll[kDistIaeDegS]));
  EXPECT_TRUE(std::isnan(r.channels[2][kOvershootPct]));  // yaw steps at 5.5 s
  EXPECT_LT(r.channels[0][kFinalErrorDeg], 1.0);
}

TEST(FinalError, GivenRowsWithYawAcrossPi_WhenMeasured_ThenLastHalfSecondShortWayRound) {
  // GIVEN 1 s of rows at 100 Hz: roll 1 deg off until 0.5 s, then 0.2 deg off; yaw at +179 deg
  // against a reference of -179 deg (2 deg the short way)
  std::vector<sim::Row> rows;
  const double deg = math::kRadPerDeg;
  for (int i = 0; i <= 100; ++i) {
    sim::Row r;
    r.t_s = 0.01 * i;
    r.angle = {(r.t_s < 0.5 ? 1.0 : 0.2) * deg, 0.0, 179.0 * deg};
    r.reference = {0.0, 0.0, -179.0 * deg};
    rows.push_back(r);
  }
  RunRecord rec;
  // WHEN the final error is taken
  add_final_error(rows, rec);
  // THEN it is the last 0.5 s only, and yaw's is 2 deg, not 358
  EXPECT_NEAR(rec.channels[0][kFinalErrorDeg], 0.2, 1e-9);
  EXPECT_NEAR(rec.channels[1][kFinalErrorDeg], 0.0, 1e-12);
  EXPECT_NEAR(rec.channels[2][kFinalErrorDeg], 2.0, 1e-9);
}

TEST(RunOne, GivenQuarterCyclicTravel_WhenStepped_ThenSaturationTimeCounted) {
  // GIVEN cyclic travel cut to a quarter
  StudyPlan plan = two_controller_plan();
  plan.cells[0].change = Change::kCyclicTravel;
  plan.cells[0].value = 0.25;
  run::RunInputs narrow = prepare(plan, 1, 0);
  narrow.scenario.duration_s = 2.5;
  run::RunInputs wide = narrow;
  wide.plant = prepare(plan, 1, 1).plant;
  wide.nominal = prepare(plan, 1, 1).nominal;
  // WHEN the roll step is flown with both
  const RunRecord rn = run_one(narrow, RunSpec{});
  const RunRecord rw = run_one(wide, RunSpec{});
  // THEN the narrow travel sat at its limit for a while, the full travel less
  EXPECT_GT(rn.channels[0][kSaturationTimeS], 0.01);
  EXPECT_LT(rw.channels[0][kSaturationTimeS], rn.channels[0][kSaturationTimeS]);
}

TEST(PrepareAll, GivenCellWithoutHoverTrim_WhenPrepared_ThenRefusedNamingTheCell) {
  // GIVEN a cell whose true helicopter is three times as heavy as the design (no trim within
  // the collective's travel)
  StudyPlan plan = two_controller_plan();
  plan.cells[0].change = Change::kMassScale;
  plan.cells[0].value = 3.0;
  plan.cells[0].name = "mass_3";
  // WHEN prepared THEN it is refused before any run, naming the cell and the controller
  try {
    prepare_all(plan);
    ADD_FAILURE() << "accepted a cell that cannot trim";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cell 'mass_3'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'tuned'"), std::string::npos) << e.what();
  }
}

/// prepare_all(plan) with every run cut to `duration_s` [s]: the runner's tests need no more.
std::vector<std::vector<run::RunInputs>> prepared_cut_to(StudyPlan& plan, double duration_s) {
  std::vector<std::vector<run::RunInputs>> prepared = prepare_all(plan);
  for (auto& per_controller : prepared) {
    for (auto& in : per_controller) in.scenario.duration_s = duration_s;
  }
  return prepared;
}

TEST(RunAll, GivenARunThatCannotStart_WhenRun_ThenThrowsNamingPairAndRun) {
  // GIVEN prepared inputs of which one pair has a controller preset for another rate
  StudyPlan plan = two_controller_plan();
  std::vector<std::vector<run::RunInputs>> prepared = prepared_cut_to(plan, 0.5);
  prepared[1][1].scenario.controller_rate_hz = 500.0;
  std::vector<std::vector<std::vector<sim::Row>>> examples;
  // WHEN run THEN run_all stops and names controller, cell and run
  try {
    run_all(plan, prepared, expand(plan), 2, examples, nullptr);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("pid x quiet run 0"), std::string::npos) << e.what();
  }
}

TEST(RunAll, GivenStopRaisedAfterTheFirstRun_WhenRunOnOneThread_ThenOnlyThatRunIsReturned) {
  // GIVEN the plan cut short and a stop flag the first finished run raises
  StudyPlan plan = two_controller_plan();
  std::vector<std::vector<run::RunInputs>> prepared = prepared_cut_to(plan, 0.5);
  const std::vector<RunSpec> specs = expand(plan);
  ASSERT_GT(specs.size(), 2U);
  std::atomic<bool> stop{false};
  RunControl control;
  control.stop = &stop;
  std::vector<std::vector<std::vector<sim::Row>>> examples;
  // WHEN run on one thread
  const std::vector<RunRecord> records = run_all(
      plan, prepared, specs, 1, examples,
      [&](const RunRecord&, std::size_t, std::size_t) { stop.store(true); }, control);
  // THEN the run under way when the flag rose is kept, and no other began
  ASSERT_EQ(records.size(), 1U);
  EXPECT_EQ(records[0].spec.seed, specs[0].seed);
}

TEST(RunAll, GivenSkippedSpecs_WhenRun_ThenOnlyTheOthersFlownInSpecOrder) {
  // GIVEN every other spec marked done already
  StudyPlan plan = two_controller_plan();
  std::vector<std::vector<run::RunInputs>> prepared = prepared_cut_to(plan, 0.5);
  const std::vector<RunSpec> specs = expand(plan);
  RunControl control;
  control.skip.assign(specs.size(), false);
  for (std::size_t i = 0; i < specs.size(); i += 2) control.skip[i] = true;
  std::vector<std::vector<std::vector<sim::Row>>> examples;
  std::size_t total_seen = 0;
  // WHEN run on two threads
  const std::vector<RunRecord> records = run_all(
      plan, prepared, specs, 2, examples,
      [&](const RunRecord&, std::size_t, std::size_t total) { total_seen = total; }, control);
  // THEN the odd specs were flown, in their order, and progress counted only those
  ASSERT_EQ(records.size(), specs.size() / 2);
  for (std::size_t k = 0; k < records.size(); ++k) {
    const RunSpec& s = specs[2 * k + 1];
    EXPECT_EQ(records[k].spec.controller, s.controller);
    EXPECT_EQ(records[k].spec.cell, s.cell);
    EXPECT_EQ(records[k].spec.run, s.run);
  }
  EXPECT_EQ(total_seen, records.size());
  // AND a skip list of the wrong length is refused
  control.skip.pop_back();
  EXPECT_THROW(run_all(plan, prepared, specs, 2, examples, nullptr, control),
               std::invalid_argument);
}

TEST(RunAll, GivenTwoThreads_WhenRun_ThenEachRecordEqualsItsSerialRun) {
  // GIVEN the plan cut short (2.5 s runs)
  StudyPlan plan = two_controller_plan();
  std::vector<std::vector<run::RunInputs>> prepared = prepared_cut_to(plan, 2.5);
  const std::vector<RunSpec> specs = expand(plan);
  std::vector<std::vector<std::vector<sim::Row>>> examples;
  std::size_t calls = 0;
  // WHEN run on two threads
  const std::vector<RunRecord> records =
      run_all(plan, prepared, specs, 2, examples,
              [&](const RunRecord&, std::size_t, std::size_t) { ++calls; });
  // THEN every record equals the serial run of its spec, progress came once per run, and only
  // run 0 of each flown pair of the figures' cells kept its recording
  ASSERT_EQ(records.size(), specs.size());
  EXPECT_EQ(calls, specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const RunSpec& s = specs[i];
    const RunRecord serial =
        run_one(inputs_for_run(prepared[s.controller][s.cell], plan.cells[s.cell], s.seed), s);
    EXPECT_EQ(records[i].spec.seed, s.seed);
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t m = 0; m < kMetricCount; ++m) {
        const double a = records[i].channels[c][m];
        const double b = serial.channels[c][m];
        EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i << " " << kMetricNames[m];
      }
    }
  }
  EXPECT_FALSE(examples[0][0].empty());
  EXPECT_TRUE(examples[0][1].empty());  // tuned does not fly the quiet cell
  EXPECT_FALSE(examples[1][1].empty());
}

}  // namespace
}  // namespace heli::study
