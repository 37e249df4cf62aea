// sim::SeriesSpill: a recording kept in an unnamed temporary file and summarised from it gives
// the same summary, bit for bit, as the rows in memory; nothing is left in the folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "heli/sim/series_spill.hpp"
#include "heli/sim/summary.hpp"

namespace heli::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kDt = 0.001;

// Same bits (NaN included, which == would call different).
bool same(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// A response with overshoot, noise-like wiggle and a disturbance bump: every metric has work.
std::vector<Row> wiggly_rows(const scenario::Scenario& sc) {
  std::vector<Row> rows;
  for (int k = 0; k < static_cast<int>(sc.duration_s / kDt); ++k) {
    Row r;
    r.t_s = k * kDt;
    for (std::size_t c = 0; c < 3; ++c) {
      const double target = sc.references[c].value(r.t_s);
      const double t = std::max(0.0, r.t_s - 1.0);
      r.reference[c] = target;
      r.angle[c] = target * (1.0 - std::exp(-t / 0.1) * std::cos(20.0 * t)) +
                   1e-4 * std::sin(1e3 * r.t_s + static_cast<double>(c)) +
                   (r.t_s > 3.0 && r.t_s < 3.5 ? 0.01 : 0.0);
      r.angle_est[c] = r.angle[c] + 1e-5 * std::cos(77.0 * r.t_s);
      r.ref_shaped[c] = target;
    }
    rows.push_back(r);
  }
  return rows;
}

TEST(SeriesSpill, GivenRecording_WhenSummarisedFromTheSpill_ThenBitIdenticalToRowsInMemory) {
  // GIVEN a scenario with steps on two channels and a torque disturbance, and its rows
  scenario::Scenario sc;
  sc.duration_s = 6.0;
  scenario::ReferenceSegment roll;
  roll.type = scenario::SignalType::kStep;
  roll.t_start_s = 1.0;
  roll.amplitude_rad = 0.1;
  sc.references[0].segments = {roll};
  roll.amplitude_rad = -0.05;
  sc.references[1].segments = {roll};
  scenario::DisturbanceSpec d;
  d.kind = scenario::DisturbanceKind::kTorque;
  d.t_start_s = 3.0;
  d.vector = math::Vec3(0.5, 0.0, 0.2);
  sc.disturbances = {d};
  const std::vector<Row> rows = wiggly_rows(sc);
  RunOutcome o;
  o.steps = rows.size();
  const fs::path dir = fs::temp_directory_path() / ("heli_spill_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // WHEN the rows go through a spill and both are summarised
  RunSummary from_spill;
  {
    SeriesSpill spill(dir.string());
    for (const Row& r : rows) spill.append(r);
    from_spill = summarise(sc, "test", spill.view(), o);
  }
  const RunSummary from_rows = summarise(sc, "test", rows, o);
  // THEN every figure is the same double, and the spill left no file behind
  for (std::size_t c = 0; c < 3; ++c) {
    const ChannelSummary& a = from_spill.channels[c];
    const ChannelSummary& b = from_rows.channels[c];
    EXPECT_TRUE(same(a.rms_error_deg, b.rms_error_deg)) << c;
    EXPECT_TRUE(same(a.max_error_deg, b.max_error_deg)) << c;
    EXPECT_TRUE(same(a.eso_rms_error_deg, b.eso_rms_error_deg)) << c;
    ASSERT_EQ(a.steps.size(), b.steps.size()) << c;
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
      const StepResult& x = a.steps[i];
      const StepResult& y = b.steps[i];
      EXPECT_TRUE(same(x.overshoot_pct, y.overshoot_pct) && same(x.rise_time_s, y.rise_time_s) &&
                  same(x.settling_time_s, y.settling_time_s) &&
                  same(x.steady_state_error_deg, y.steady_state_error_deg) &&
                  x.settled == y.settled)
          << c << " " << i;
    }
    ASSERT_EQ(a.disturbances.size(), b.disturbances.size()) << c;
    for (std::size_t i = 0; i < a.disturbances.size(); ++i) {
      const DisturbanceResult& x = a.disturbances[i];
      const DisturbanceResult& y = b.disturbances[i];
      EXPECT_TRUE(same(x.iae_deg_s, y.iae_deg_s) &&
                  same(x.peak_deviation_deg, y.peak_deviation_deg) &&
                  same(x.recovery_time_s, y.recovery_time_s) && x.recovered == y.recovered)
          << c << " " << i;
    }
  }
  EXPECT_TRUE(from_rows.channels[0].has_step);
  EXPECT_FALSE(from_rows.channels[0].disturbances.empty());
  EXPECT_TRUE(fs::is_empty(dir)) << "the spill has no name";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace heli::sim
