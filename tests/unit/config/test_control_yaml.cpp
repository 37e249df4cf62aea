// Controller preset loader (ADRC and cascaded PID): the shipped presets load at 1000 Hz; bad
// files fail naming file and field.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "heli/config/control_yaml.hpp"
#include "heli/control/presets.hpp"

namespace heli::config {
namespace {

constexpr double kH = 0.001;
const std::string kDir = std::string(HELI_DEPLOY_DIR) + "/config/controller/";

// Writes `text` to a temporary file and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "heli_control_yaml_" + name;
  std::ofstream(path) << text;
  return path;
}

const char* const kValid = R"(preset: custom
rate_hz: 1000
roll:
  td: {r: 10}
  eso: {type: linear, omega0: 50}
  nlsef: {type: linear, kp: 36, kd: 12}
  u_limit: 200
pitch:
  td: {r: 10, h_s: 0.002}
  eso: {type: nonlinear, beta1: 100, beta2: 300, beta3: 1000, delta: 0.01}
  nlsef: {type: fal, kp: 36, kd: 12, alpha1: 0.75, alpha2: 1.25, delta: 0.01}
  u_limit: 200
yaw:
  td: {r: 5}
  eso: {type: linear, beta1: 90, beta2: 2700, beta3: 27000, b0: 2}
  nlsef: {type: fhan, r1: 50, h1_s: 0.2, c: 0.8}
  u_limit: 100
  reference_feedforward: true
)";

// Expects load to throw a ConfigError whose message contains every fragment.
void expect_config_error(const std::string& file, double h_s,
                         std::initializer_list<std::string> fragments) {
  try {
    load_adrc_preset(file, h_s);
    FAIL() << "expected ConfigError for " << file;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const std::string& f : fragments) {
      EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
    }
  }
}

TEST(ControlYaml, GivenShippedPaperYaml_WhenLoadedAt1kHz_ThenEqualsPaperPreset) {
  // GIVEN deploy/config/controller/paper.yaml  WHEN loaded at 1000 Hz
  const control::AdrcParams p = load_adrc_preset(kDir + "paper.yaml", kH);
  const control::AdrcParams ref = control::paper_preset(kH);
  // THEN it is the section 4.1 preset
  EXPECT_EQ(p.preset_name, "paper");
  EXPECT_DOUBLE_EQ(p.h_s, kH);
  EXPECT_DOUBLE_EQ(p.roll.eso.beta3, ref.roll.eso.beta3);
  EXPECT_DOUBLE_EQ(p.yaw.nlsef.r1, ref.yaw.nlsef.r1);
  EXPECT_EQ(p.pitch.eso.type, control::EsoType::kNonlinear);
}

TEST(ControlYaml, GivenShippedTunedYaml_WhenLoadedAt1kHz_ThenRateAidedEsoConverges) {
  // GIVEN deploy/config/controller/tuned.yaml  WHEN loaded at 1000 Hz
  const control::AdrcParams p = load_adrc_preset(kDir + "tuned.yaml", kH);
  EXPECT_EQ(p.preset_name, "tuned");
  // THEN every channel's ESO, fed angle and rate, converges on y'' = 3 + b0 u: |z2 - y'| <
  //      1e-4 after 1 s and z3 -> 3 (z1 keeps the forward-Euler integration's small offset,
  //      h a / 2 per step against the angle gain: < 1e-3)
  for (const control::ChannelParams* c : {&p.roll, &p.pitch, &p.yaw}) {
    EXPECT_EQ(c->eso.type, control::EsoType::kRateAided);
    control::ExtendedStateObserver eso;
    eso.configure(c->eso);
    eso.reset(0.0);
    double y = 0.1;
    double ydot = 0.0;
    double max_rate_err = 0.0;
    double max_angle_err = 0.0;
    for (int k = 0; k < 3000; ++k) {
      const double u = std::sin(2.0 * k * kH);
      const double a = 3.0 + c->eso.b0 * u;
      y += kH * ydot + 0.5 * kH * kH * a;
      ydot += kH * a;
      eso.predict_correct(y, ydot, u, kH);
      if (k >= 1000) {
        max_rate_err = std::max(max_rate_err, std::fabs(eso.z2() - ydot));
        max_angle_err = std::max(max_angle_err, std::fabs(eso.z1() - y));
      }
    }
    EXPECT_LT(max_rate_err, 1e-4);
    EXPECT_LT(max_angle_err, 1e-3);
    EXPECT_NEAR(eso.z3(), 3.0, 1e-3);
  }
}

TEST(ControlYaml, GivenAllForms_WhenLoaded_ThenFieldsMapped) {
  // GIVEN a file using every ESO / NLSEF form  WHEN loaded
  const control::AdrcParams p = load_adrc_preset(write_temp("forms.yaml", kValid), kH);
  // THEN each field lands where it belongs
  EXPECT_DOUBLE_EQ(p.roll.eso.beta1, 150.0);
  EXPECT_DOUBLE_EQ(p.roll.nlsef.kp, 36.0);
  EXPECT_DOUBLE_EQ(p.roll.td.h_s, kH);
  EXPECT_DOUBLE_EQ(p.pitch.td.h_s, 0.002);
  EXPECT_EQ(p.pitch.eso.type, control::EsoType::kNonlinear);
  EXPECT_DOUBLE_EQ(p.pitch.eso.delta, 0.01);
  EXPECT_EQ(p.pitch.nlsef.type, control::NlsefType::kFal);
  EXPECT_DOUBLE_EQ(p.pitch.nlsef.alpha2, 1.25);
  EXPECT_DOUBLE_EQ(p.yaw.eso.b0, 2.0);
  EXPECT_EQ(p.yaw.nlsef.type, control::NlsefType::kFhan);
  EXPECT_DOUBLE_EQ(p.yaw.nlsef.c, 0.8);
  EXPECT_TRUE(p.yaw.reference_feedforward);
  EXPECT_FALSE(p.roll.reference_feedforward);
}

TEST(ControlYaml, GivenRateMismatch_WhenLoaded_ThenConfigErrorNamesRateHz) {
  // GIVEN the 1000 Hz presets  WHEN loaded for a 500 Hz run  THEN rate_hz is named with the file
  expect_config_error(kDir + "tuned.yaml", 0.002, {"tuned.yaml", "rate_hz", "got 1000", "500"});
  expect_config_error(kDir + "paper.yaml", 0.002, {"paper.yaml", "rate_hz"});
}

TEST(ControlYaml, GivenUnknownKey_WhenLoaded_ThenConfigErrorNamesIt) {
  // GIVEN a typo inside roll.eso  WHEN loaded  THEN the file and roll.eso.omega_0 are named
  std::string text = kValid;
  text.replace(text.find("omega0: 50"), 10, "omega_0: 50");
  expect_config_error(write_temp("typo.yaml", text), kH,
                      {"typo.yaml", "roll.eso.omega_0", "unknown"});
  // GIVEN a channel list next to rule: paper  THEN refused as well
  expect_config_error(write_temp("mixed.yaml", "preset: p\nrate_hz: 1000\nrule: paper\nroll: {}\n"),
                      kH, {"mixed.yaml", "roll"});
}

TEST(ControlYaml, GivenBadType_WhenLoaded_ThenConfigErrorNamesField) {
  // GIVEN u_limit: fast, and an unknown ESO type
  std::string text = kValid;
  text.replace(text.find("u_limit: 200"), 12, "u_limit: fast");
  expect_config_error(write_temp("type.yaml", text), kH, {"type.yaml", "roll.u_limit", "'fast'"});
  text = kValid;
  text.replace(text.find("type: nonlinear"), 15, "type: kalman");
  expect_config_error(write_temp("esotype.yaml", text), kH,
                      {"esotype.yaml", "pitch.eso.type", "'kalman'", "linear, nonlinear"});
}

TEST(ControlYaml, GivenValueRejectedByValidate_WhenLoaded_ThenFileAndFieldNamed) {
  // GIVEN delta: 0 in the NLESO, then omega0 * h = 3  WHEN loaded  THEN validate's path + file
  std::string text = kValid;
  text.replace(text.find("delta: 0.01}"), 12, "delta: 0}");
  expect_config_error(write_temp("delta.yaml", text), kH, {"delta.yaml", "pitch.eso.delta: got 0"});
  text = kValid;
  text.replace(text.find("omega0: 50"), 10, "omega0: 3000");
  expect_config_error(write_temp("omega.yaml", text), kH, {"omega.yaml", "roll.eso.omega0", "0.5"});
}

/// Each channel's input lag [s] (roll, pitch, yaw).
void expect_input_lags(const control::AdrcParams& p, double roll_s, double pitch_s, double yaw_s) {
  EXPECT_DOUBLE_EQ(p.roll.input_lag_s, roll_s);
  EXPECT_DOUBLE_EQ(p.pitch.input_lag_s, pitch_s);
  EXPECT_DOUBLE_EQ(p.yaw.input_lag_s, yaw_s);
}

TEST(ControlYaml, GivenShippedTunedYaml_WhenLoaded_ThenRateCompensationAndInputLagsSet) {
  // GIVEN deploy/config/controller/tuned.yaml  WHEN loaded at 1000 Hz
  const control::AdrcParams p = load_adrc_preset(kDir + "tuned.yaml", kH);
  // THEN the rotor-rate compensation is on, for the reference rate only, and the lags are
  //      rotor + servo (cyclic), servo (yaw); every ESO is corrected by the gyro too
  EXPECT_TRUE(p.rotor_rate_compensation);
  EXPECT_TRUE(p.keep_rotor_damping);
  expect_input_lags(p, 0.125, 0.125, 0.025);
  EXPECT_TRUE(p.roll.reference_feedforward);
  EXPECT_EQ(p.roll.eso.type, control::EsoType::kRateAided);
  EXPECT_EQ(p.pitch.eso.type, control::EsoType::kRateAided);
  EXPECT_EQ(p.yaw.eso.type, control::EsoType::kRateAided);
}

TEST(ControlYaml, GivenRateAidedEso_WhenLoaded_ThenGainsFromOmega0AndAngleGain) {
  // GIVEN roll's ESO as {type: rate_aided, omega0: 500, angle_gain: 8, b0: 0.1}
  std::string text = kValid;
  const std::size_t at = text.find("  eso:");
  text.replace(at, text.find('\n', at) - at,
               "  eso: {type: rate_aided, omega0: 500, angle_gain: 8, b0: 0.1}");
  // WHEN loaded  THEN beta1 = 8, beta2 = 2 * 500, beta3 = 500^2, b0 0.1
  const control::AdrcParams p = load_adrc_preset(write_temp("rate_aided.yaml", text), kH);
  EXPECT_EQ(p.roll.eso.type, control::EsoType::kRateAided);
  EXPECT_DOUBLE_EQ(p.roll.eso.beta1, 8.0);
  EXPECT_DOUBLE_EQ(p.roll.eso.beta2, 1000.0);
  EXPECT_DOUBLE_EQ(p.roll.eso.beta3, 250000.0);
  EXPECT_DOUBLE_EQ(p.roll.eso.b0, 0.1);
  // GIVEN a nonlinear-only key on it  THEN refused, naming it
  text.replace(text.find("b0: 0.1}"), 8, "b0: 0.1, delta: 0.01}");
  expect_config_error(write_temp("rate_aided_delta.yaml", text), kH,
                      {"rate_aided_delta.yaml", "delta"});
}

TEST(ControlYaml, GivenKeepRotorDampingAlone_WhenLoaded_ThenConfigErrorNamesWhatItNeeds) {
  // GIVEN keep_rotor_damping: true without rotor_rate_compensation
  std::string text = kValid;
  text.replace(text.find("roll:"), 5, "keep_rotor_damping: true\nroll:");
  // WHEN loaded  THEN refused with the file, the field and what it needs
  expect_config_error(write_temp("keep.yaml", text), kH,
                      {"keep.yaml", "keep_rotor_damping", "rotor_rate_compensation: true"});
}

TEST(ControlYaml, GivenShippedPaperYaml_WhenLoaded_ThenNoRateCompensationAndNoLag) {
  // GIVEN deploy/config/controller/paper.yaml (rule: paper)  WHEN loaded
  const control::AdrcParams p = load_adrc_preset(kDir + "paper.yaml", kH);
  // THEN eq 23/24 as written: no rate compensation, no input lag on any channel
  EXPECT_FALSE(p.rotor_rate_compensation);
  expect_input_lags(p, 0.0, 0.0, 0.0);
}

TEST(ControlYaml, GivenNewKeysOmittedOrSet_WhenLoaded_ThenDefaultsAndValuesMapped) {
  // GIVEN the file without the new keys  WHEN loaded  THEN false and 0 (the paper's structure)
  const control::AdrcParams d = load_adrc_preset(write_temp("defaults.yaml", kValid), kH);
  EXPECT_FALSE(d.rotor_rate_compensation);
  EXPECT_FALSE(d.keep_rotor_damping);
  EXPECT_FALSE(d.roll.eso.current_measurement);
  expect_input_lags(d, 0.0, 0.0, 0.0);
  // GIVEN rotor_rate_compensation: true and input_lag_s: 0.05 on pitch only
  std::string text = kValid;
  text.replace(text.find("roll:"), 5, "rotor_rate_compensation: true\nroll:");
  text.replace(text.find("  nlsef: {type: fal"), 0, "  input_lag_s: 0.05\n");
  const control::AdrcParams p = load_adrc_preset(write_temp("newkeys.yaml", text), kH);
  // THEN both land in the right place, the other channels keep 0
  EXPECT_TRUE(p.rotor_rate_compensation);
  expect_input_lags(p, 0.0, 0.05, 0.0);
}

TEST(ControlYaml, GivenUnknownTopLevelKeyNextToRateCompensation_WhenLoaded_ThenConfigErrorNamesIt) {
  // GIVEN rotor_rate_compensation plus a misspelt sibling  WHEN loaded  THEN the sibling is named
  std::string text = kValid;
  text.replace(text.find("roll:"), 5,
               "rotor_rate_compensation: true\nrotor_rate_lead: 0.02\nroll:");
  expect_config_error(write_temp("toplevel.yaml", text), kH,
                      {"toplevel.yaml", "rotor_rate_lead", "unknown"});
  // GIVEN rotor_rate_compensation next to rule: paper (which lists no options)  THEN refused
  expect_config_error(
      write_temp("rulerate.yaml",
                 "preset: p\nrate_hz: 1000\nrule: paper\nrotor_rate_compensation: true\n"),
      kH, {"rulerate.yaml", "rotor_rate_compensation", "unknown"});
}

TEST(ControlYaml, GivenBadRateCompensationOrLag_WhenLoaded_ThenConfigErrorNamesField) {
  // GIVEN rotor_rate_compensation: maybe  THEN the field, the text and the accepted values
  std::string text = kValid;
  text.replace(text.find("roll:"), 5, "rotor_rate_compensation: maybe\nroll:");
  expect_config_error(write_temp("maybe.yaml", text), kH,
                      {"maybe.yaml", "rotor_rate_compensation", "'maybe'", "true or false"});
  // GIVEN input_lag_s: -0.1 on roll  THEN validate's path, with the file
  text = kValid;
  text.replace(text.find("  u_limit: 200"), 0, "  input_lag_s: -0.1\n");
  expect_config_error(write_temp("neglag.yaml", text), kH,
                      {"neglag.yaml", "roll.input_lag_s: got -0.1"});
  // GIVEN input_lag_s: slow  THEN the type error names it
  text = kValid;
  text.replace(text.find("  u_limit: 200"), 0, "  input_lag_s: slow\n");
  expect_config_error(write_temp("textlag.yaml", text), kH,
                      {"textlag.yaml", "roll.input_lag_s", "'slow'"});
}

TEST(ControlYaml, GivenDelayCompensation_WhenLoaded_ThenMappedOrRefusedNamingTheField) {
  // GIVEN delay_compensation: true on roll, whose ESO takes the current measurement
  std::string text = kValid;
  text.replace(text.find("  eso: {type: linear, omega0: 50}"), 33,
               "  eso: {type: linear, omega0: 50, current_measurement: true}\n"
               "  delay_compensation: true");
  const control::AdrcParams p = load_adrc_preset(write_temp("delay.yaml", text), kH);
  // THEN it lands on roll only
  EXPECT_TRUE(p.roll.delay_compensation);
  EXPECT_FALSE(p.pitch.delay_compensation);
  EXPECT_FALSE(p.yaw.delay_compensation);
  // GIVEN the same key on roll's eq 23 ESO (previous measurement)  THEN refused, named, with file
  text = kValid;
  text.replace(text.find("  u_limit: 200"), 0, "  delay_compensation: true\n");
  expect_config_error(write_temp("delay23.yaml", text), kH,
                      {"delay23.yaml", "roll.delay_compensation: got true", "rate_aided"});
}

const char* const kPid = R"(type: cascaded_pid
preset: custom_pid
rate_hz: 1000
roll:
  angle_p: 4
  rate_limit_dps: 180
  rate: {kp: 0.01, ki: 0.1, kd: 0.0005, kff: 0.0238, d_cutoff_hz: 25, i_limit_deg: 3}
pitch:
  angle_p: 5
  rate: {kp: 0.02}
yaw:
  angle_p: 3
  rate: {kp: 0.4, ki: 0.3, kff: 0.05}
)";

TEST(ControlYaml, GivenPidPreset_WhenLoaded_ThenEveryFieldInSiUnitsAndDefaultsFilled) {
  // GIVEN a cascaded PID preset with degrees in the file
  // WHEN loaded through the generic loader
  const control::ControllerParams p = load_controller_preset(write_temp("pid.yaml", kPid), kH);
  // THEN it is a PID with the file's numbers, degrees turned into radians, defaults elsewhere
  ASSERT_EQ(p.type, control::ControllerType::kCascadedPid);
  EXPECT_EQ(p.preset_name(), "custom_pid");
  EXPECT_DOUBLE_EQ(p.h_s(), kH);
  EXPECT_TRUE(p.uses_body_rates());
  EXPECT_DOUBLE_EQ(p.pid.roll.angle_p, 4.0);
  EXPECT_NEAR(p.pid.roll.rate_limit_radps, 180.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.pid.roll.rate.kff, 0.0238);
  EXPECT_DOUBLE_EQ(p.pid.roll.rate.d_cutoff_hz, 25.0);
  EXPECT_NEAR(p.pid.roll.rate.i_limit_rad, 3.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.pid.pitch.rate.ki, 0.0);
  EXPECT_DOUBLE_EQ(p.pid.pitch.rate.d_cutoff_hz, control::RatePidParams{}.d_cutoff_hz);
  EXPECT_DOUBLE_EQ(p.pid.yaw.rate.kff, 0.05);
}

TEST(ControlYaml, GivenAdrcPresetWithOrWithoutType_WhenLoaded_ThenAdrc) {
  // GIVEN the shipped tuned preset (no type key) and the same text with type: adrc
  const control::ControllerParams plain = load_controller_preset(kDir + "tuned.yaml", kH);
  std::ifstream in(kDir + "tuned.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const control::ControllerParams typed =
      load_controller_preset(write_temp("typed.yaml", "type: adrc\n" + text), kH);
  // THEN both are the ADRC with the same gains
  EXPECT_EQ(plain.type, control::ControllerType::kAdrc);
  EXPECT_EQ(typed.type, control::ControllerType::kAdrc);
  EXPECT_EQ(plain.preset_name(), "tuned");
  EXPECT_DOUBLE_EQ(typed.adrc.roll.nlsef.kp, plain.adrc.roll.nlsef.kp);
}

TEST(ControlYaml, GivenShippedBaselines_WhenLoadedAt1kHz_ThenValid) {
  // GIVEN the shipped pid and ladrc presets WHEN loaded THEN they are what the study compares
  const control::ControllerParams pid = load_controller_preset(kDir + "pid.yaml", kH);
  EXPECT_EQ(pid.type, control::ControllerType::kCascadedPid);
  EXPECT_EQ(pid.preset_name(), "pid");
  const control::ControllerParams ladrc = load_controller_preset(kDir + "ladrc.yaml", kH);
  ASSERT_EQ(ladrc.type, control::ControllerType::kAdrc);
  EXPECT_FALSE(ladrc.adrc.rotor_rate_compensation);
  EXPECT_DOUBLE_EQ(ladrc.adrc.roll.eso.b0, 1.0);
  EXPECT_DOUBLE_EQ(ladrc.adrc.roll.input_lag_s, 0.0);
  EXPECT_FALSE(ladrc.adrc.roll.reference_feedforward);
}

TEST(ControlYaml, GivenBadPidPresets_WhenLoaded_ThenErrorNamesFileFieldAndValue) {
  // GIVEN a negative gain, an unknown key, a D filter above Nyquist and an unknown type
  std::string text = kPid;
  const std::string neg =
      write_temp("pid_neg.yaml", text.replace(text.find("kp: 0.02"), 8, "kp: -0.02"));
  text = kPid;
  const std::string typo =
      write_temp("pid_typo.yaml", text.replace(text.find("kff: 0.05"), 3, "kf"));
  text = kPid;
  const std::string nyq = write_temp(
      "pid_nyq.yaml", text.replace(text.find("d_cutoff_hz: 25"), 15, "d_cutoff_hz: 900"));
  const std::string type = write_temp("pid_type.yaml", std::string("type: lqr\n") + (kPid + 19));
  // WHEN loaded THEN each message names the file and the field
  auto expect = [](const std::string& file, std::initializer_list<std::string> fragments) {
    try {
      load_controller_preset(file, kH);
      ADD_FAILURE() << "accepted " << file;
    } catch (const ConfigError& e) {
      for (const std::string& f : fragments) {
        EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
      }
    }
  };
  expect(neg, {neg, "pitch.rate.kp", "-0.02"});
  expect(typo, {typo, "kf"});
  expect(nyq, {nyq, "roll.rate.d_cutoff_hz", "900", "Nyquist"});
  expect(type, {type, "type", "lqr", "cascaded_pid"});
}

TEST(ControlYaml, GivenShippedLiteralPaperPreset_WhenLoaded_ThenPaperGainsWithThePrintedSign) {
  // GIVEN ablation/paper_literal.yaml (rule: paper, literal_paper_sign: true)
  const control::AdrcParams lit = load_adrc_preset(kDir + "ablation/paper_literal.yaml", kH);
  const control::AdrcParams paper = load_adrc_preset(kDir + "paper.yaml", kH);
  // THEN the paper's numbers with eq (23)'s sign as printed on every channel
  for (const control::ChannelParams* c : {&lit.roll, &lit.pitch, &lit.yaw}) {
    EXPECT_TRUE(c->nlsef.literal_paper_sign);
    EXPECT_DOUBLE_EQ(c->nlsef.r1, paper.roll.nlsef.r1);
    EXPECT_DOUBLE_EQ(c->eso.beta3, paper.roll.eso.beta3);
  }
  EXPECT_FALSE(paper.roll.nlsef.literal_paper_sign);
}

}  // namespace
}  // namespace heli::config
