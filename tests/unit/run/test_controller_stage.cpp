// unit.run.controller_stage: the controller role refuses a preset that does not fit the run,
// commands the nominal trim until its first update, runs only on controller steps and holds its
// output between.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "error_message.hpp"
#include "heli/control/presets.hpp"
#include "heli/run/controller_stage.hpp"
#include "run_fixture.hpp"

namespace heli::test {
namespace {

sensors::SensorSample measured(const math::Euler& e) {
  sensors::SensorSample s;
  s.attitude = e;
  s.gyro_radps = math::Vec3::Zero();
  return s;
}

std::string configure_error(const run::RunInputs& in) {
  run::ControllerStage stage;
  return test::error_message<std::invalid_argument>(
      [&] { stage.configure(in, run::make_timing(in.scenario)); });
}

TEST(ControllerStage, GivenConfigured_WhenNotYetUpdated_ThenCommandsTheNominalTrim) {
  const run::RunInputs in = paper_inputs();
  run::ControllerStage stage;
  stage.configure(in, run::make_timing(in.scenario));
  // THEN before any step the output is the nominal model's trim, and nothing has started
  EXPECT_FALSE(stage.started());
  const model::ActuatorCommand c = stage.command();
  EXPECT_DOUBLE_EQ(c.collective_rad, stage.nominal_model().trim_collective_rad);
  EXPECT_DOUBLE_EQ(c.pedal_rad, stage.nominal_model().trim_input_rad[0]);
  EXPECT_DOUBLE_EQ(c.lon_cyclic_rad, stage.nominal_model().trim_input_rad[1]);
  EXPECT_DOUBLE_EQ(c.lat_cyclic_rad, stage.nominal_model().trim_input_rad[2]);
}

TEST(ControllerStage, GivenControllerAtHalfThePlantRate_WhenStepped_ThenRunsOnEvenStepsOnly) {
  // GIVEN a paper run whose controller runs at half the plant rate, with its preset's h to match
  run::RunInputs in = paper_inputs();
  in.scenario.controller_rate_hz = in.scenario.plant_rate_hz / 2.0;
  in.controller.type = control::ControllerType::kAdrc;
  in.controller.adrc = control::paper_preset(2.0 / in.scenario.plant_rate_hz);
  run::ControllerStage stage;
  stage.configure(in, run::make_timing(in.scenario));
  const math::Euler ref{0.1, 0.0, 0.0};
  // WHEN steps 0 .. 3 come with the same measurement
  const math::Euler level{0.0, 0.0, 0.0};
  EXPECT_TRUE(stage.step(0, ref, measured(level)));
  EXPECT_TRUE(stage.started());
  const control::ControllerOutput after0 = stage.output();
  EXPECT_FALSE(stage.step(1, ref, measured(level)));
  // THEN between controller steps the output holds exactly
  EXPECT_EQ(stage.output().u_rad, after0.u_rad);
  EXPECT_TRUE(stage.step(2, ref, measured(level)));
  EXPECT_FALSE(stage.step(3, ref, measured(level)));
}

TEST(ControllerStage, GivenDelayCompensatingPreset_WhenSampleTimesSaySo_ThenAgesReachController) {
  // GIVEN a preset whose channels all compensate the measurement delay (rate-aided ESOs)
  run::RunInputs in = paper_inputs();
  const double h = 1.0 / in.scenario.controller_rate_hz;
  in.controller.type = control::ControllerType::kAdrc;
  in.controller.adrc.h_s = h;
  for (control::ChannelParams* c :
       {&in.controller.adrc.roll, &in.controller.adrc.pitch, &in.controller.adrc.yaw}) {
    *c = control::linear_channel(h, 8.0, 60.0, 10.0, 200.0, true);
    c->eso = control::rate_aided_eso(300.0, 6.0, 0.1);
    c->delay_compensation = true;
  }
  run::ControllerStage stage;
  stage.configure(in, run::make_timing(in.scenario));
  const math::Euler ref{0.1, 0.0, 0.0};
  // WHEN a sample taken 2 ms (attitude) and 1 ms (gyro) before its step arrives
  sensors::SensorSample s = measured(math::Euler{});
  s.t_s = 0.010;
  s.attitude_sample_t_s = 0.008;
  s.gyro_sample_t_s = 0.009;
  // THEN it is flown
  EXPECT_TRUE(stage.step(0, ref, s));
  EXPECT_TRUE(stage.output().input_valid);
  EXPECT_EQ(stage.rejected_inputs(), 0U);
  // WHEN a sample claims to have been taken after its own step (a negative age)
  s.gyro_sample_t_s = 0.011;
  // THEN the controller rejects it and counts it: the stage passed the age on
  EXPECT_TRUE(stage.step(1, ref, s));
  EXPECT_FALSE(stage.output().input_valid);
  EXPECT_EQ(stage.rejected_inputs(), 1U);
}

TEST(ControllerStage, GivenPresetForAnotherPeriod_WhenConfigured_ThenThrowsNamingHs) {
  run::RunInputs in = paper_inputs();
  in.scenario.controller_rate_hz = in.scenario.plant_rate_hz / 2.0;  // the preset keeps its h
  const std::string e = configure_error(in);
  EXPECT_NE(e.find("h_s"), std::string::npos) << e;
}

TEST(ControllerStage, GivenAhrsDisabled_WhenConfigured_ThenThrowsNamingTheSensorsField) {
  run::RunInputs in = paper_inputs();
  in.sensors.attitude.enabled = false;
  const std::string e = configure_error(in);
  EXPECT_NE(e.find("attitude.enabled"), std::string::npos) << e;
  EXPECT_NE(e.find(in.scenario.sensors_file), std::string::npos) << e;
}

TEST(ToCommand, GivenOutput_WhenConverted_ThenPaperInputOrderMapsToTheActuators) {
  control::ControllerOutput out;
  out.u_rad = {0.1, 0.2, 0.3};  // [pedal, lon, lat]
  out.collective_rad = 0.4;
  const model::ActuatorCommand c = run::to_command(out);
  EXPECT_EQ(c.pedal_rad, 0.1);
  EXPECT_EQ(c.lon_cyclic_rad, 0.2);
  EXPECT_EQ(c.lat_cyclic_rad, 0.3);
  EXPECT_EQ(c.collective_rad, 0.4);
}

}  // namespace
}  // namespace heli::test
