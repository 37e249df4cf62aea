// unit.run.sensor_stage: the sensors role scales every noise by the scenario's factor and
// samples once per call.
#include <gtest/gtest.h>

#include "heli/run/sensor_stage.hpp"
#include "run_fixture.hpp"

namespace heli::test {
namespace {

TEST(ScaleNoise, GivenScale_WhenApplied_ThenEveryStandardDeviationScalesAndDropoutsDoNot) {
  const sensors::SensorConfig base = paper_inputs().sensors;
  // WHEN scaled by 3
  const sensors::SensorConfig s = run::scale_noise(base, 3.0);
  // THEN each channel's white noise and bias terms are 3x, dropouts unchanged
  EXPECT_DOUBLE_EQ(s.gyro.noise.white_noise_std, 3.0 * base.gyro.noise.white_noise_std);
  EXPECT_DOUBLE_EQ(s.accel.noise.bias_initial_std, 3.0 * base.accel.noise.bias_initial_std);
  EXPECT_DOUBLE_EQ(s.attitude.noise.bias_random_walk_std,
                   3.0 * base.attitude.noise.bias_random_walk_std);
  EXPECT_EQ(s.gyro.dropout_probability, base.gyro.dropout_probability);
}

TEST(SensorStage, GivenNoiseScaleZero_WhenSampled_ThenTheAttitudeIsTheTruth) {
  // GIVEN the paper sensors with noise scaled to zero
  run::RunInputs in = paper_inputs();
  in.scenario.sensor_noise_scale = 0.0;
  in.sensors.attitude.dropout_probability = 0.0;
  in.sensors.attitude.delay_s = 0.0;
  in.sensors.attitude.noise.quantum = 0.0;
  run::SensorStage stage;
  stage.configure(in, run::make_timing(in.scenario));
  sensors::SensorTruth truth;
  truth.euler = {0.1, -0.2, 0.3};
  // WHEN sampled THEN the AHRS reads the true attitude
  const sensors::SensorSample s = stage.sample(truth);
  EXPECT_NEAR(s.attitude.roll_rad, 0.1, 1e-12);
  EXPECT_NEAR(s.attitude.pitch_rad, -0.2, 1e-12);
  EXPECT_NEAR(s.attitude.yaw_rad, 0.3, 1e-12);
}

}  // namespace
}  // namespace heli::test
