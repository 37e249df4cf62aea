// Three-channel ADRC with decoupling (eq 24) on an exactly-known plant:
// [phi'', theta'', psi''] = G(phi, theta) (u - u_trim) + d, G from the same NominalModel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "heli/control/adrc.hpp"
#include "heli/control/presets.hpp"
#include "heli/probe/alloc_counter.hpp"
#include "nominal_fixture.hpp"

namespace heli::control {
namespace {

constexpr double kH = 0.001;

using testing::test_model;
using testing::wide_limits;

AdrcParams tuned_like() {
  AdrcParams p;
  p.preset_name = "test";
  p.h_s = kH;
  p.roll = linear_channel(kH, 8.0, 60.0, 10.0, 200.0);
  p.pitch = linear_channel(kH, 8.0, 60.0, 10.0, 200.0);
  p.yaw = linear_channel(kH, 4.0, 40.0, 5.0, 100.0);
  return p;
}

struct Plant {
  NominalModel model;
  Vec3 d{Vec3(1.5, -2.0, 0.7)};  // [rad/s^2] disturbance unknown to the controller
  Vec3 angle{Vec3::Zero()};      // continuous [phi, theta, psi] [rad]
  Vec3 rate{Vec3::Zero()};
  void step(const Vec3& u) {
    const Vec3 acc = decoupling_matrix(model, angle(0), angle(1)) * (u - model.trim_input_rad) + d;
    angle += kH * rate + 0.5 * kH * kH * acc;
    rate += kH * acc;
  }
  Euler measured() const { return Euler{angle(0), angle(1), heli::math::wrap_pi(angle(2))}; }
};

ControllerInput input(const Euler& ref, const Euler& meas) {
  ControllerInput in;
  in.reference = ref;
  in.measured = meas;
  in.dt_s = kH;
  return in;
}

TEST(ControllerInput, GivenNoRatesGiven_WhenConstructedOverGarbage_ThenRatesAreZero) {
  // GIVEN memory full of garbage, as a stack slot may be
  alignas(ControllerInput) unsigned char raw[sizeof(ControllerInput)];
  std::memset(raw, 0x7f, sizeof raw);
  // WHEN an input is made there without rates (Eigen's default constructor leaves a vector
  // as it finds it)
  auto* in = new (raw) ControllerInput{};
  // THEN the rates are zero, not the garbage
  EXPECT_TRUE(in->measured_rates_radps.isZero()) << in->measured_rates_radps.transpose();
  in->~ControllerInput();
}

TEST(ThreeChannelAdrc, GivenKnownPlant_WhenSteppedOnAllAxes_ThenConverges) {
  // GIVEN the exact plant with a constant disturbance on all three axes
  ThreeChannelAdrc adrc;
  adrc.configure(tuned_like(), test_model(), wide_limits());
  Plant plant;
  plant.model = test_model();
  adrc.reset(plant.measured());
  const Euler ref{0.2, -0.1, 0.5};
  ControllerOutput out;
  // WHEN stepped for 5 s
  for (int k = 0; k < 5000; ++k) {
    out = adrc.update(input(ref, plant.measured()));
    ASSERT_TRUE(out.input_valid);
    plant.step(out.u_rad);
  }
  // THEN all angles settle and z3 equals each axis's disturbance
  EXPECT_NEAR(plant.angle(0), 0.2, 1e-3);
  EXPECT_NEAR(plant.angle(1), -0.1, 1e-3);
  EXPECT_NEAR(plant.angle(2), 0.5, 1e-3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(out.channel[static_cast<std::size_t>(i)].disturbance_est, plant.d(i), 0.05)
        << "axis " << i;
  }
  EXPECT_DOUBLE_EQ(out.collective_rad, 0.09);
  EXPECT_FALSE(out.saturated);
  EXPECT_EQ(adrc.rejected_inputs(), 0U);
}

TEST(ThreeChannelAdrc, GivenTightLimits_WhenSaturated_ThenEsoSeesAppliedAndNoWindUp) {
  // GIVEN lon cyclic limited to trim +- 0.004 rad (theta'' authority ~ +-3.3 rad/s^2, 2 of which
  //       the disturbance eats) and a fast TD so a 1 rad pitch step saturates for a while
  AdrcParams p = tuned_like();
  p.pitch.td.r = 1000.0;
  InputLimits l = wide_limits();
  l.min_rad(1) = 0.006;
  l.max_rad(1) = 0.014;
  ThreeChannelAdrc adrc;
  adrc.configure(p, test_model(), l);
  Plant plant;
  plant.model = test_model();
  adrc.reset(plant.measured());
  double max_z3_err_sat = 0.0;
  int saturated_steps = 0;
  double pitch_max = 0.0;
  // WHEN stepped to pitch 1 rad for 6 s
  for (int k = 0; k < 6000; ++k) {
    const ControllerOutput out = adrc.update(input(Euler{0.0, 1.0, 0.0}, plant.measured()));
    if (out.saturated && k > 300) {
      ++saturated_steps;
      max_z3_err_sat =
          std::max(max_z3_err_sat, std::fabs(out.channel[1].disturbance_est - plant.d(1)));
    }
    plant.step(out.u_rad);
    pitch_max = std::max(pitch_max, plant.angle(1));
  }
  // THEN it did saturate; z3 kept tracking the real disturbance; no large overshoot on release
  EXPECT_GT(saturated_steps, 500);
  RecordProperty("saturated_steps", saturated_steps);
  RecordProperty("pitch_overshoot_rad", std::to_string(pitch_max - 1.0));
  EXPECT_LT(max_z3_err_sat, 1.0);
  EXPECT_LT(pitch_max, 1.05);
  EXPECT_NEAR(plant.angle(1), 1.0, 2e-3);
}

TEST(ThreeChannelAdrc, GivenNanMeasurement_WhenUpdated_ThenOutputHeldAndStateUntouched) {
  // GIVEN two identical controllers after 200 identical steps
  ThreeChannelAdrc a;
  ThreeChannelAdrc b;
  a.configure(tuned_like(), test_model(), wide_limits());
  b.configure(tuned_like(), test_model(), wide_limits());
  Plant plant;
  plant.model = test_model();
  const Euler ref{0.1, 0.05, -0.2};
  ControllerOutput last;
  for (int k = 0; k < 200; ++k) {
    last = a.update(input(ref, plant.measured()));
    b.update(input(ref, plant.measured()));
    plant.step(last.u_rad);
  }
  // WHEN controller a gets a NaN roll measurement
  Euler bad = plant.measured();
  bad.roll_rad = std::nan("");
  const ControllerOutput held = a.update(input(ref, bad));
  // THEN it holds the last output, flags it, counts it
  EXPECT_FALSE(held.input_valid);
  EXPECT_EQ(held.u_rad, last.u_rad);
  EXPECT_EQ(a.rejected_inputs(), 1U);
  // AND the next valid input continues exactly as if the NaN had never arrived
  const ControllerOutput next_a = a.update(input(ref, plant.measured()));
  const ControllerOutput next_b = b.update(input(ref, plant.measured()));
  EXPECT_TRUE(next_a.input_valid);
  EXPECT_EQ(next_a.u_rad, next_b.u_rad);
  EXPECT_DOUBLE_EQ(next_a.channel[0].disturbance_est, next_b.channel[0].disturbance_est);
  // AND a NaN reference is rejected too
  Euler bad_ref = ref;
  bad_ref.yaw_rad = std::nan("");
  EXPECT_FALSE(a.update(input(bad_ref, plant.measured())).input_valid);
  EXPECT_EQ(a.rejected_inputs(), 2U);
}

TEST(ThreeChannelAdrc, GivenBadDt_WhenUpdated_ThenRejected) {
  // GIVEN a configured controller
  ThreeChannelAdrc adrc;
  adrc.configure(tuned_like(), test_model(), wide_limits());
  ControllerInput in = input(Euler{0.1, 0.0, 0.0}, Euler{});
  // WHEN dt = 0, dt < 0, dt = 10 h, NaN
  for (double dt : {0.0, -kH, 10.0 * kH, std::nan("")}) {
    in.dt_s = dt;
    EXPECT_FALSE(adrc.update(in).input_valid) << "dt " << dt;
  }
  // THEN each one is counted, and a good dt is accepted again
  EXPECT_EQ(adrc.rejected_inputs(), 4U);
  in.dt_s = 1.1 * kH;
  EXPECT_TRUE(adrc.update(in).input_valid);
}

TEST(ThreeChannelAdrc, GivenConfigured_WhenUpdated_ThenNoHeapAllocation) {
  // GIVEN a configured, reset controller
  ThreeChannelAdrc adrc;
  adrc.configure(tuned_like(), test_model(), wide_limits());
  Plant plant;
  plant.model = test_model();
  adrc.reset(plant.measured());
  const Euler ref{0.2, -0.1, 3.0};
  Euler bad;
  bad.pitch_rad = std::nan("");
  // WHEN 2000 updates run (valid and rejected inputs)
  const std::int64_t before = heli::probe::process_allocation_count();
  for (int k = 0; k < 2000; ++k) {
    const ControllerOutput out = adrc.update(input(ref, k % 500 == 7 ? bad : plant.measured()));
    plant.step(out.u_rad);
  }
  const std::int64_t after = heli::probe::process_allocation_count();
  // THEN no operator new was called (and the counter itself works)
  EXPECT_EQ(after - before, 0);
  auto* probe = new int(3);
  EXPECT_GT(heli::probe::process_allocation_count(), after);
  delete probe;
}

TEST(ThreeChannelAdrc, GivenYawCrossingPi_WhenTracked_ThenShortWayAndNoJumpInU) {
  // GIVEN yaw at 3.0 rad and a reference of 3.2 rad given wrapped as 3.2 - 2 pi = -3.083
  ThreeChannelAdrc adrc;
  adrc.configure(tuned_like(), test_model(), wide_limits());
  Plant plant;
  plant.model = test_model();
  plant.d = Vec3::Zero();
  plant.angle(2) = 3.0;
  adrc.reset(plant.measured());
  const Euler ref{0.0, 0.0, heli::math::wrap_pi(3.2)};
  ASSERT_LT(ref.yaw_rad, 0.0);
  double yaw_min = 10.0;
  double max_du = 0.0;
  Vec3 u_prev = test_model().trim_input_rad;
  bool crossed = false;
  // WHEN tracked for 5 s (the measurement jumps from +pi to -pi on the way)
  for (int k = 0; k < 5000; ++k) {
    const ControllerOutput out = adrc.update(input(ref, plant.measured()));
    if (k > 0) max_du = std::max(max_du, (out.u_rad - u_prev).cwiseAbs().maxCoeff());
    u_prev = out.u_rad;
    plant.step(out.u_rad);
    yaw_min = std::min(yaw_min, plant.angle(2));
    if (plant.measured().yaw_rad < 0.0) crossed = true;
  }
  // THEN the helicopter turns +0.2 rad (not -6.08), the crossing causes no kick in u
  EXPECT_TRUE(crossed);
  EXPECT_NEAR(plant.angle(2), 3.2, 1e-3);
  EXPECT_GT(yaw_min, 2.99);
  EXPECT_LT(max_du, 1e-3);
  EXPECT_NEAR(adrc.unwrapped_yaw_rad(), plant.angle(2), 1e-9);
}

TEST(ThreeChannelAdrc, GivenBadConfiguration_WhenConfigured_ThenThrowsNamingField) {
  ThreeChannelAdrc adrc;
  // GIVEN a NaN delta in the roll channel of the paper preset
  AdrcParams p = paper_preset(kH);
  p.roll.eso.delta = std::nan("");
  try {
    adrc.configure(p, test_model(), wide_limits());
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("roll.eso.delta: got nan"), std::string::npos) << e.what();
  }
  // GIVEN h <= 0
  p = tuned_like();
  p.h_s = 0.0;
  EXPECT_THROW(adrc.configure(p, test_model(), wide_limits()), std::invalid_argument);
  // GIVEN a singular control matrix (no yaw authority)
  NominalModel m = test_model();
  m.control_moment_nm_per_rad.row(2).setZero();
  try {
    adrc.configure(tuned_like(), m, wide_limits());
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nominal.control_moment_nm_per_rad"), std::string::npos)
        << e.what();
  }
  // GIVEN a negative inertia, then a trim outside the limits
  m = test_model();
  m.inertia_kgm2(1) = -0.34;
  EXPECT_THROW(adrc.configure(tuned_like(), m, wide_limits()), std::invalid_argument);
  m = test_model();
  m.trim_input_rad(0) = 0.9;
  try {
    adrc.configure(tuned_like(), m, wide_limits());
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nominal.trim_input_rad[0]: got 0.9"), std::string::npos)
        << e.what();
  }
}

// ---- rotor_rate_compensation: u = u_trim + R (omega + lead W^-1 eta_ddot_est) + G^-1 U ----

// Rows [pedal, lon, lat], columns [p, q, r] [rad per rad/s]: the X-Cell-like diagonal
// tau_e / B_lat = 0.1 / 4.2 and tau_e / A_lon, plus small cross terms so every entry is exercised.
Mat3 test_rate_to_input() {
  Mat3 r;
  r << 0.001, 0.002, 0.003,  //
      0.004, 0.0238, 0.005,  //
      0.0238, 0.006, 0.007;
  return r;
}

NominalModel rate_model(double rate_lead_s) {
  NominalModel m = test_model();
  m.rate_to_input_rad_per_radps = test_rate_to_input();
  m.rate_lead_s = rate_lead_s;
  return m;
}

AdrcParams with_rate_compensation(bool enabled) {
  AdrcParams p = tuned_like();
  p.rotor_rate_compensation = enabled;
  return p;
}

TEST(ThreeChannelAdrc, GivenRateCompensation_WhenOnlyRollRateMeasured_ThenLatDiffersByRTimesP) {
  // GIVEN two controllers with the same nominal model (R set, lead 0.025 s), one compensating
  ThreeChannelAdrc with;
  ThreeChannelAdrc without;
  with.configure(with_rate_compensation(true), rate_model(0.025), wide_limits());
  without.configure(with_rate_compensation(false), rate_model(0.025), wide_limits());
  // WHEN both see reference = measurement = level, at rest, except a measured p = 0.5 rad/s
  ControllerInput in = input(Euler{}, Euler{});
  in.measured_rates_radps = Vec3(0.5, 0.0, 0.0);
  const ControllerOutput a = with.update(in);
  const ControllerOutput b = without.update(in);
  // THEN (first update: the channels' U and acceleration estimates are 0, so the lead adds
  //      nothing) the output differs by R * [0.5, 0, 0]: lat by R(2,0) * 0.5
  ASSERT_TRUE(a.input_valid);
  ASSERT_TRUE(b.input_valid);
  const Mat3 r = test_rate_to_input();
  EXPECT_NEAR(a.u_rad(2) - b.u_rad(2), r(2, 0) * 0.5, 1e-9);
  EXPECT_NEAR(a.u_rad(1) - b.u_rad(1), r(1, 0) * 0.5, 1e-9);
  EXPECT_NEAR(a.u_rad(0) - b.u_rad(0), r(0, 0) * 0.5, 1e-9);
  EXPECT_NEAR(b.u_rad(2), test_model().trim_input_rad(2), 1e-12);  // uncompensated: trim
  EXPECT_FALSE(a.saturated);
}

TEST(ThreeChannelAdrc, GivenRateCompensationWithLead_WhenTracking_ThenRateTermUsesPredictedRate) {
  // GIVEN the same pair of controllers, tilted (roll 0.1, pitch 0.05 rad: W != I), tracking a
  //       step with a varying measured body rate; unsaturated, so both ESOs observe the same U
  constexpr double kLeadS = 0.025;
  ThreeChannelAdrc with;
  ThreeChannelAdrc without;
  with.configure(with_rate_compensation(true), rate_model(kLeadS), wide_limits());
  without.configure(with_rate_compensation(false), rate_model(kLeadS), wide_limits());
  const Euler meas0{0.1, 0.05, 0.0};
  with.reset(meas0);
  without.reset(meas0);
  const Euler ref{0.15, 0.0, 0.1};
  const Mat3 r = test_rate_to_input();
  double max_err = 0.0;
  double max_lead_part = 0.0;
  // WHEN 300 updates run on an open-loop measurement sequence (identical for both)
  for (int k = 0; k < 300; ++k) {
    const double t = k * kH;
    const Euler meas{0.1 + 0.02 * t, 0.05 - 0.01 * t, 0.03 * t};
    ControllerInput in = input(ref, meas);
    in.measured_rates_radps = Vec3(0.2 + std::sin(10.0 * t), -0.1, 0.3 * std::cos(5.0 * t));
    const ControllerOutput a = with.update(in);
    const ControllerOutput b = without.update(in);
    ASSERT_TRUE(a.input_valid && b.input_valid) << "k " << k;
    ASSERT_FALSE(a.saturated || b.saturated) << "k " << k;
    // The channels' acceleration estimates (no input lag): z3 + b0 U, from the telemetry.
    Vec3 eta_ddot;
    for (int i = 0; i < 3; ++i) {
      const ChannelTelemetry& c = a.channel[static_cast<std::size_t>(i)];
      eta_ddot(i) = c.disturbance_est + c.u;  // b0 = 1 in tuned_like()
    }
    const Mat3 w = heli::math::euler_rate_matrix(meas.roll_rad, meas.pitch_rad);
    const Vec3 lead_part = kLeadS * (w.inverse() * eta_ddot);
    const Vec3 expected = r * (in.measured_rates_radps + lead_part);
    // THEN the difference is exactly R (omega + lead W^-1 eta_ddot_est)
    max_err = std::max(max_err, (a.u_rad - b.u_rad - expected).cwiseAbs().maxCoeff());
    max_lead_part = std::max(max_lead_part, (r * lead_part).cwiseAbs().maxCoeff());
    // AND the channels are unaffected by the compensation (the ESO sees G (u - trim - u_rate))
    EXPECT_NEAR(a.channel[0].disturbance_est, b.channel[0].disturbance_est, 1e-9) << "k " << k;
  }
  EXPECT_LT(max_err, 1e-9);
  EXPECT_GT(max_lead_part, 1e-4);  // the lead did contribute, so the check above tests it
  RecordProperty("max_lead_part_rad", std::to_string(max_lead_part));
}

AdrcParams keeping_rotor_damping() {
  AdrcParams p = with_rate_compensation(true);
  p.keep_rotor_damping = true;
  return p;
}

// Two compensating controllers, one keeping the rotor's damping, one cancelling it.
struct KeepAndCancel {
  ThreeChannelAdrc keep;
  ThreeChannelAdrc cancel;
  explicit KeepAndCancel(double rate_lead_s) {
    keep.configure(keeping_rotor_damping(), rate_model(rate_lead_s), wide_limits());
    cancel.configure(with_rate_compensation(true), rate_model(rate_lead_s), wide_limits());
  }
};

// Level reference and measurement, at rest except a measured roll rate p [rad/s].
ControllerInput level_with_roll_rate(double p_radps) {
  ControllerInput in = input(Euler{}, Euler{});
  in.measured_rates_radps = Vec3(p_radps, 0.0, 0.0);
  return in;
}

TEST(ThreeChannelAdrc, GivenKeptRotorDamping_WhenOnlyRollRateMeasured_ThenNoRateTermCommanded) {
  // GIVEN a compensating controller that keeps the rotor's damping, and one that cancels it
  KeepAndCancel pair(0.025);
  // WHEN both see reference = measurement = level, at rest, except a measured p = 0.5 rad/s
  const ControllerInput in = level_with_roll_rate(0.5);
  const ControllerOutput a = pair.keep.update(in);
  const ControllerOutput b = pair.cancel.update(in);
  // THEN the reference asks for no rate, so the first command is the trim itself (channel U = 0),
  //      while cancelling adds R [0.5, 0, 0]
  ASSERT_TRUE(a.input_valid && b.input_valid);
  EXPECT_LT((a.u_rad - test_model().trim_input_rad).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(b.u_rad(2) - a.u_rad(2), test_rate_to_input()(2, 0) * 0.5, 1e-12);
}

TEST(ThreeChannelAdrc, GivenKeptRotorDamping_WhenRateMeasured_ThenEsoToldTheDampingActs) {
  // GIVEN the same pair, without lead
  KeepAndCancel pair(0.0);
  const ControllerInput in = level_with_roll_rate(0.5);
  // WHEN two steps run on the same level measurement (the second advances the ESOs with what
  //      the first applied)
  pair.keep.update(in);
  pair.cancel.update(in);
  const ControllerOutput a = pair.keep.update(in);
  const ControllerOutput b = pair.cancel.update(in);
  // THEN cancelling applied no net channel input (z2 stays 0); keeping applied G (u - trim -
  //      R omega) = -G R omega, which the roll ESO integrated once: z2 = h b0 (-G R omega)_roll
  const NominalModel m = rate_model(0.0);
  const Mat3 g = decoupling_matrix(m, 0.0, 0.0);
  const Vec3 applied = -(g * (test_rate_to_input() * Vec3(0.5, 0.0, 0.0)));
  EXPECT_NEAR(b.channel[0].rate_est, 0.0, 1e-12);
  EXPECT_NEAR(a.channel[0].rate_est, kH * applied(0), 1e-12);
  EXPECT_GT(std::fabs(applied(0)), 1e-3);  // the check above is not 0 == 0
}

TEST(ThreeChannelAdrc, GivenKeptRotorDampingWithoutCompensation_WhenConfigured_ThenRefused) {
  // GIVEN keep_rotor_damping without rotor_rate_compensation
  AdrcParams p = tuned_like();
  p.keep_rotor_damping = true;
  // WHEN validated or configured  THEN refused, naming the field and what it needs
  ThreeChannelAdrc adrc;
  try {
    adrc.configure(p, rate_model(0.025), wide_limits());
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keep_rotor_damping: got true"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("rotor_rate_compensation: true"), std::string::npos);
  }
  EXPECT_THROW(validate(p), std::invalid_argument);
}

TEST(ThreeChannelAdrc, GivenRateCompensation_WhenRateIsNan_ThenRejectedAndHeld) {
  // GIVEN two identical compensating controllers after 100 identical steps
  ThreeChannelAdrc a;
  ThreeChannelAdrc b;
  a.configure(with_rate_compensation(true), rate_model(0.025), wide_limits());
  b.configure(with_rate_compensation(true), rate_model(0.025), wide_limits());
  const Euler ref{0.1, 0.0, 0.0};
  ControllerInput in = input(ref, Euler{});
  in.measured_rates_radps = Vec3(0.1, -0.2, 0.05);
  ControllerOutput last;
  for (int k = 0; k < 100; ++k) {
    last = a.update(in);
    b.update(in);
  }
  // WHEN a gets a NaN pitch rate
  ControllerInput bad = in;
  bad.measured_rates_radps(1) = std::nan("");
  const ControllerOutput held = a.update(bad);
  // THEN it is rejected, counted, the last output held
  EXPECT_FALSE(held.input_valid);
  EXPECT_EQ(a.rejected_inputs(), 1U);
  EXPECT_EQ(held.u_rad, last.u_rad);
  // AND the next valid input continues as if the NaN had never arrived
  const ControllerOutput next_a = a.update(in);
  const ControllerOutput next_b = b.update(in);
  EXPECT_TRUE(next_a.input_valid);
  EXPECT_EQ(next_a.u_rad, next_b.u_rad);
  EXPECT_DOUBLE_EQ(next_a.channel[0].disturbance_est, next_b.channel[0].disturbance_est);
}

TEST(ThreeChannelAdrc, GivenRateAidedEso_WhenRateIsNan_ThenRejectedAndCounted) {
  // GIVEN a controller without rotor-rate compensation but a rate-aided ESO on pitch
  AdrcParams p = with_rate_compensation(false);
  p.pitch.eso = rate_aided_eso(300.0, 10.0);
  ASSERT_TRUE(uses_body_rates(p));
  ASSERT_FALSE(uses_body_rates(with_rate_compensation(false)));
  ThreeChannelAdrc adrc;
  adrc.configure(p, rate_model(0.025), wide_limits());
  ControllerInput in = input(Euler{0.1, 0.0, 0.0}, Euler{});
  in.measured_rates_radps = Vec3(0.0, std::nan(""), 0.0);
  // WHEN a NaN pitch rate arrives  THEN rejected (the ESO would integrate it), counted
  EXPECT_FALSE(adrc.update(in).input_valid);
  EXPECT_EQ(adrc.rejected_inputs(), 1U);
}

TEST(ThreeChannelAdrc, GivenRateAidedEso_WhenTilted_ThenEsoSeesTheEulerRateOfTheGyro) {
  // GIVEN a rate-aided roll ESO, rolled 0.3 rad and pitched 0.2 rad (W != I), at rest in angle
  AdrcParams p = with_rate_compensation(false);
  p.roll.eso = rate_aided_eso(300.0, 10.0);
  ThreeChannelAdrc adrc;
  adrc.configure(p, rate_model(0.0), wide_limits());
  const Euler tilted{0.3, 0.2, 0.0};
  adrc.reset(tilted);
  ControllerInput in = input(tilted, tilted);
  in.measured_rates_radps = Vec3(0.0, 0.4, 0.1);
  // WHEN two steps run (the second corrects the ESO with the measured rate)
  adrc.update(in);
  const ControllerOutput out = adrc.update(in);
  // THEN z2 moved towards phi' = p + sin(phi) tan(theta) q + cos(phi) tan(theta) r, by the
  //      correction h beta2 (phi' - z2_pred) with z2_pred = h b0 U(0) = 0 (U(0) = 0 at rest)
  const double phi_dot = std::sin(0.3) * std::tan(0.2) * 0.4 + std::cos(0.3) * std::tan(0.2) * 0.1;
  EXPECT_NEAR(out.channel[0].rate_est, kH * 600.0 * phi_dot, 1e-9);
}

TEST(ThreeChannelAdrc, GivenNoRateCompensation_WhenRateIsNan_ThenIgnored) {
  // GIVEN a controller without compensation (the rates are unused)
  ThreeChannelAdrc adrc;
  adrc.configure(with_rate_compensation(false), rate_model(0.025), wide_limits());
  ControllerInput in = input(Euler{0.1, 0.0, 0.0}, Euler{});
  // WHEN the rates are NaN / inf
  in.measured_rates_radps = Vec3(std::nan(""), std::numeric_limits<double>::infinity(), 0.0);
  const ControllerOutput out = adrc.update(in);
  // THEN the input is accepted, nothing counted, and the output is finite
  EXPECT_TRUE(out.input_valid);
  EXPECT_EQ(adrc.rejected_inputs(), 0U);
  EXPECT_TRUE(out.u_rad.allFinite());
}

TEST(ThreeChannelAdrc, GivenBadRateModel_WhenConfigured_ThenThrowsNamingField) {
  ThreeChannelAdrc adrc;
  // GIVEN rate_lead_s < 0  WHEN configured  THEN nominal.rate_lead_s is named
  try {
    adrc.configure(with_rate_compensation(true), rate_model(-0.01), wide_limits());
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nominal.rate_lead_s: got -0.01"), std::string::npos)
        << e.what();
  }
  // GIVEN a NaN rate_lead_s  THEN refused as well
  EXPECT_THROW(
      adrc.configure(with_rate_compensation(true), rate_model(std::nan("")), wide_limits()),
      std::invalid_argument);
  // GIVEN a NaN in rate_to_input(1,2)  THEN the entry is named (also when compensation is off)
  NominalModel m = rate_model(0.025);
  m.rate_to_input_rad_per_radps(1, 2) = std::nan("");
  for (bool enabled : {true, false}) {
    try {
      adrc.configure(with_rate_compensation(enabled), m, wide_limits());
      ADD_FAILURE() << "expected a throw, enabled " << enabled;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("nominal.rate_to_input_rad_per_radps(1,2): got nan"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(ThreeChannelAdrc, GivenDelayCompensation_WhenAgeIsNanOrNegative_ThenRejectedAndCounted) {
  // GIVEN a rate-aided roll channel that compensates the measurement delay
  AdrcParams p = with_rate_compensation(false);
  p.roll.eso = rate_aided_eso(300.0, 10.0);
  p.roll.delay_compensation = true;
  ASSERT_TRUE(uses_measurement_age(p));
  ASSERT_FALSE(uses_measurement_age(with_rate_compensation(false)));
  ThreeChannelAdrc adrc;
  adrc.configure(p, rate_model(0.0), wide_limits());
  ControllerInput in = input(Euler{0.1, 0.0, 0.0}, Euler{});
  in.attitude_age_s = 0.002;
  in.rate_age_s = 0.001;
  ASSERT_TRUE(adrc.update(in).input_valid);
  // WHEN the gyro's age is NaN, then the attitude's is negative
  ControllerInput nan_age = in;
  nan_age.rate_age_s = std::nan("");
  ControllerInput negative_age = in;
  negative_age.attitude_age_s = -0.001;
  // THEN both are rejected (held output) and counted
  EXPECT_FALSE(adrc.update(nan_age).input_valid);
  EXPECT_FALSE(adrc.update(negative_age).input_valid);
  EXPECT_EQ(adrc.rejected_inputs(), 2U);
  // AND an age beyond what is compensated is accepted (treated as the longest compensated)
  ControllerInput old = in;
  old.rate_age_s = 10.0;
  EXPECT_TRUE(adrc.update(old).input_valid);
}

TEST(ThreeChannelAdrc, GivenNoDelayCompensation_WhenAgeIsNan_ThenIgnored) {
  // GIVEN the same controller without compensation  WHEN the ages are NaN
  AdrcParams p = with_rate_compensation(false);
  p.roll.eso = rate_aided_eso(300.0, 10.0);
  ThreeChannelAdrc adrc;
  adrc.configure(p, rate_model(0.0), wide_limits());
  ControllerInput in = input(Euler{0.1, 0.0, 0.0}, Euler{});
  in.attitude_age_s = std::nan("");
  in.rate_age_s = std::nan("");
  // THEN the input is accepted: the ages are not read
  EXPECT_TRUE(adrc.update(in).input_valid);
  EXPECT_EQ(adrc.rejected_inputs(), 0U);
}

TEST(ThreeChannelAdrc, GivenRateCompensation_WhenUpdated_ThenNoHeapAllocation) {
  // GIVEN a compensating controller with input-lagged channels (the tuned.yaml structure)
  AdrcParams p = with_rate_compensation(true);
  p.roll.input_lag_s = 0.125;
  p.pitch.input_lag_s = 0.125;
  p.yaw.input_lag_s = 0.025;
  // AND a delay-compensating, rate-aided pitch channel (its input history is preallocated)
  p.pitch.eso = rate_aided_eso(300.0, 10.0);
  p.pitch.delay_compensation = true;
  ThreeChannelAdrc adrc;
  adrc.configure(p, rate_model(0.025), wide_limits());
  ControllerInput in = input(Euler{0.1, -0.05, 0.2}, Euler{0.02, 0.01, 0.0});
  in.measured_rates_radps = Vec3(0.3, -0.2, 0.1);
  in.rate_age_s = 0.02;
  // WHEN 1000 updates run, every 100th with a NaN rate (rejected)
  const std::int64_t before = heli::probe::process_allocation_count();
  for (int k = 0; k < 1000; ++k) {
    ControllerInput step = in;
    if (k % 100 == 3) step.measured_rates_radps(0) = std::nan("");
    (void)adrc.update(step);
  }
  const std::int64_t after = heli::probe::process_allocation_count();
  // THEN nothing was allocated, and the rejections were counted
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(adrc.rejected_inputs(), 10U);
}

}  // namespace
}  // namespace heli::control
