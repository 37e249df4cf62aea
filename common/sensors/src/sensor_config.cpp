#include "heli/sensors/sensor_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace heli::sensors {
namespace {

[[noreturn]] void fail(const std::string& field, double value, const std::string& accepted) {
  std::ostringstream msg;
  msg.precision(12);
  msg << field << ": got " << value << ", accepted: " << accepted;
  throw std::invalid_argument(msg.str());
}

bool is_whole(double x) {
  return std::fabs(x - std::round(x)) <= kWholeNumberTolerance * std::fmax(1.0, std::fabs(x));
}

void check_non_negative(const std::string& field, double value) {
  if (!std::isfinite(value) || value < 0.0) fail(field, value, ">= 0 and finite");
}

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

}  // namespace

void validate(const ChannelConfig& channel, const char* name, double base_rate_hz) {
  const std::string p = std::string(name) + ".";
  const std::string base = format_number(base_rate_hz);

  const double rate = channel.rate_hz;
  if (!std::isfinite(rate) || rate <= 0.0 || rate > base_rate_hz) {
    fail(p + "rate_hz", rate, "> 0 and <= the base rate " + base + " Hz");
  }
  // Sample-and-hold on the plant's step grid: a rate that does not divide the base rate
  // would need a sample between plant steps, where no truth exists.
  if (!is_whole(base_rate_hz / rate)) {
    fail(p + "rate_hz", rate,
         "a divisor of " + base + " Hz (" + base + "/rate_hz a whole number, e.g. " + base + ", " +
             format_number(base_rate_hz / 2.0) + ", " + format_number(base_rate_hz / 4.0) + ")");
  }

  const double delay = channel.delay_s;
  const std::string step = format_number(1.0 / base_rate_hz);
  if (!std::isfinite(delay) || delay < 0.0) fail(p + "delay_s", delay, ">= 0 and finite");
  const double delay_steps = delay * base_rate_hz;
  if (delay_steps > kMaxDelaySteps) {
    fail(p + "delay_s", delay,
         "<= " + format_number(kMaxDelaySteps / base_rate_hz) + " s (" +
             format_number(kMaxDelaySteps) + " base steps)");
  }
  // The delay line moves samples by whole plant steps; rounding silently would shift timing
  // by up to half a step, so a non-multiple is refused rather than rounded.
  if (!is_whole(delay_steps)) {
    fail(p + "delay_s", delay,
         "a whole number of base steps (a multiple of " + step + " s at " + base + " Hz)");
  }

  const double pd = channel.dropout_probability;
  // 1 is excluded: a channel that loses every sample is a disabled channel; say so instead.
  if (!std::isfinite(pd) || pd < 0.0 || pd >= 1.0) {
    fail(p + "dropout_probability", pd, "0 <= p < 1 (use enabled: false for no sensor)");
  }

  const std::string n = p + "noise.";
  check_non_negative(n + "white_noise_std", channel.noise.white_noise_std);
  check_non_negative(n + "bias_initial_std", channel.noise.bias_initial_std);
  check_non_negative(n + "bias_random_walk_std", channel.noise.bias_random_walk_std);
  check_non_negative(n + "quantum", channel.noise.quantum);
  check_non_negative(n + "range", channel.noise.range);
  const AxisNoise& nz = channel.noise;
  if (nz.quantum > 0.0 && nz.range > 0.0 && nz.range < nz.quantum) {
    fail(n + "range", nz.range,
         ">= quantum (" + format_number(nz.quantum) + ") or 0 for no saturation");
  }
}

void validate(const SensorConfig& config, double base_rate_hz) {
  if (!std::isfinite(base_rate_hz) || base_rate_hz <= 0.0) {
    fail("base_rate_hz", base_rate_hz, "> 0 and finite");
  }
  validate(config.gyro, "gyro", base_rate_hz);
  validate(config.accel, "accel", base_rate_hz);
  validate(config.attitude, "attitude", base_rate_hz);
}

SensorConfig ideal_sensor_config(double base_rate_hz) {
  SensorConfig c;
  for (ChannelConfig* ch : {&c.gyro, &c.accel, &c.attitude}) {
    ch->enabled = true;
    ch->rate_hz = base_rate_hz;
    ch->delay_s = 0.0;
    ch->dropout_probability = 0.0;
    ch->noise = AxisNoise{};
  }
  return c;
}

}  // namespace heli::sensors
