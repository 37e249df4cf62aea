#include "heli/sensors/sensor_suite.hpp"

#include <algorithm>
#include <cmath>

namespace heli::sensors {
namespace {

// Each channel owns two random streams, derived from the suite seed and its channel id, so
// its noise does not depend on whether other channels are enabled, and its dropout pattern
// does not depend on its own noise intensities.
constexpr std::uint64_t kStreamsPerChannel = 2;
constexpr std::uint64_t kNoiseStream = 0;
constexpr std::uint64_t kDropoutStream = 1;

constexpr double kHalfPi = 0.5 * heli::math::kPi;

std::uint64_t whole_steps(double x) {
  return static_cast<std::uint64_t>(std::llround(x));
}

}  // namespace

void SensorChannel::configure(const ChannelConfig& config, double base_rate_hz, std::uint64_t seed,
                              std::uint64_t channel_id) {
  config_ = config;
  // validate() has checked that both are whole numbers to kWholeNumberTolerance.
  decimation_ = whole_steps(base_rate_hz / config.rate_hz);
  delay_steps_ = whole_steps(config.delay_s * base_rate_hz);
  noise_.configure(config.noise, 1.0 / config.rate_hz,
                   math::derive_seed(seed, kStreamsPerChannel * channel_id + kNoiseStream));
  seed_ = math::derive_seed(seed, kStreamsPerChannel * channel_id + kDropoutStream);
  // Slot k % (L + 1) holds the step-k entry; the entry of step k - L is still there at step k.
  line_.assign(static_cast<std::size_t>(delay_steps_ + 1U), Slot{});
  reset();
}

void SensorChannel::reset() noexcept {
  noise_.reset();
  dropout_rng_.seed(seed_);
  std::fill(line_.begin(), line_.end(), Slot{});
  held_ = Output{};
  dropped_count_ = 0;
}

SensorChannel::Output SensorChannel::update(std::uint64_t k, double t_s,
                                            const Vec3& truth) noexcept {
  if (!config_.enabled || line_.empty()) return Output{};
  const std::uint64_t n = line_.size();

  Slot& in = line_[static_cast<std::size_t>(k % n)];
  in.sampled = (k % decimation_) == 0U;
  in.dropped = false;
  if (in.sampled) {
    Vec3 v = noise_.apply(truth);
    if (wrap_euler_) {
      v[0] = heli::math::wrap_pi(v[0]);
      v[1] = std::clamp(v[1], -kHalfPi, kHalfPi);
      v[2] = heli::math::wrap_pi(v[2]);
    }
    // One uniform per sample whatever the probability, so the pattern depends on the seed only.
    in.dropped = dropout_rng_.uniform() < config_.dropout_probability;
    in.value = v;
    in.t_s = t_s;
    if (k == 0U) {
      // The sensor is taken to have been running at the initial condition before t = 0: hold
      // the first measurement until the delay line delivers (see SensorSuite).
      held_.value = v;
      held_.sample_t_s = t_s;
    }
  }

  Output out{held_.value, held_.sample_t_s, false, false};
  if (k >= delay_steps_) {
    const Slot& arrived = line_[static_cast<std::size_t>((k - delay_steps_) % n)];
    if (arrived.sampled) {
      if (arrived.dropped) {
        out.dropped = true;
        ++dropped_count_;
      } else {
        held_.value = arrived.value;
        held_.sample_t_s = arrived.t_s;
        out.value = arrived.value;
        out.sample_t_s = arrived.t_s;
        out.fresh = true;
      }
    }
  }
  return out;
}

void SensorSuite::configure(const SensorConfig& config, double base_rate_hz) {
  validate(config, base_rate_hz);
  config_ = config;
  base_rate_hz_ = base_rate_hz;
  channels_[static_cast<std::size_t>(Channel::kGyro)].configure(
      config.gyro, base_rate_hz, config.seed, static_cast<std::uint64_t>(Channel::kGyro));
  channels_[static_cast<std::size_t>(Channel::kAccel)].configure(
      config.accel, base_rate_hz, config.seed, static_cast<std::uint64_t>(Channel::kAccel));
  SensorChannel& att = channels_[static_cast<std::size_t>(Channel::kAttitude)];
  att.configure(config.attitude, base_rate_hz, config.seed,
                static_cast<std::uint64_t>(Channel::kAttitude));
  att.set_euler_wrapping(true);
  reset();
}

void SensorSuite::reset() noexcept {
  for (SensorChannel& c : channels_) c.reset();
  step_ = 0;
}

SensorSample SensorSuite::update(const SensorTruth& truth) noexcept {
  SensorSample s;
  s.t_s = truth.t_s;
  s.seq = step_;

  // Each channel's output lands in its four fields of the sample: value, fresh, dropped, time.
  const auto sample = [&](Channel c, const Vec3& true_value, Vec3& value, bool& fresh,
                          bool& dropped, double& sample_t_s) {
    const SensorChannel::Output o =
        channels_[static_cast<std::size_t>(c)].update(step_, truth.t_s, true_value);
    value = o.value;
    fresh = o.fresh;
    dropped = o.dropped;
    sample_t_s = o.sample_t_s;
  };
  sample(Channel::kGyro, truth.rates_body_radps, s.gyro_radps, s.gyro_fresh, s.gyro_dropped,
         s.gyro_sample_t_s);
  sample(Channel::kAccel, truth.specific_force_body_mps2, s.accel_mps2, s.accel_fresh,
         s.accel_dropped, s.accel_sample_t_s);
  const Vec3 true_euler(truth.euler.roll_rad, truth.euler.pitch_rad, truth.euler.yaw_rad);
  Vec3 euler;
  sample(Channel::kAttitude, true_euler, euler, s.attitude_fresh, s.attitude_dropped,
         s.attitude_sample_t_s);
  s.attitude.roll_rad = euler[0];
  s.attitude.pitch_rad = euler[1];
  s.attitude.yaw_rad = euler[2];

  ++step_;
  return s;
}

std::uint64_t SensorSuite::dropped_count() const noexcept {
  std::uint64_t total = 0;
  for (const SensorChannel& c : channels_) total += c.dropped_count();
  return total;
}

std::uint64_t SensorSuite::dropped_count(Channel channel) const noexcept {
  return channels_[static_cast<std::size_t>(channel)].dropped_count();
}

const SensorChannel& SensorSuite::channel(Channel channel) const noexcept {
  return channels_[static_cast<std::size_t>(channel)];
}

}  // namespace heli::sensors
