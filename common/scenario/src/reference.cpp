#include "heli/scenario/reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace heli::scenario {

const char* to_string(SignalType type) noexcept {
  return util::name_of(kSignalTypeNames, type);
}

namespace {

double segment_value(const ReferenceSegment& s, double t) noexcept {
  const double tau = t - s.t_start_s;
  if (tau < 0.0) return 0.0;
  switch (s.type) {
    case SignalType::kStep:
      return s.amplitude_rad;
    case SignalType::kRamp:
      return tau >= s.duration_s ? s.amplitude_rad : s.amplitude_rad * tau / s.duration_s;
    case SignalType::kSine:
      return tau > s.duration_s ? 0.0
                                : s.amplitude_rad * std::sin(2.0 * math::kPi * tau / s.period_s);
    case SignalType::kDoublet:
      if (tau < 0.5 * s.duration_s) return s.amplitude_rad;
      if (tau < s.duration_s) return -s.amplitude_rad;
      return 0.0;
  }
  return 0.0;
}

}  // namespace

double ChannelReference::value(double t_s) const noexcept {
  double sum = 0.0;
  for (const auto& s : segments) sum += segment_value(s, t_s);
  return sum;
}

std::vector<double> ChannelReference::change_times() const {
  std::vector<double> times;
  for (const auto& s : segments) {
    times.push_back(s.t_start_s);
    if (s.type == SignalType::kDoublet) times.push_back(s.t_start_s + 0.5 * s.duration_s);
    if (s.type != SignalType::kStep) times.push_back(s.t_start_s + s.duration_s);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

void validate(const ReferenceSegment& s, const char* channel, std::size_t index) {
  const std::string where =
      std::string("references.") + channel + "[" + std::to_string(index) + "].";
  auto require = [&](bool ok, const char* field, double v, const char* accepted) {
    if (!ok) {
      throw std::invalid_argument(where + field + ": got " + std::to_string(v) +
                                  ", accepted: " + accepted);
    }
  };
  require(std::isfinite(s.t_start_s) && s.t_start_s >= 0.0, "t_start_s", s.t_start_s,
          "a finite time >= 0");
  // +-80 deg keeps every reference clear of the ZYX Euler singularity at pitch +-90 deg.
  constexpr double kMaxAmplitudeRad = 80.0 * math::kRadPerDeg;
  require(std::isfinite(s.amplitude_rad) && std::abs(s.amplitude_rad) <= kMaxAmplitudeRad,
          "amplitude_deg", s.amplitude_rad * math::kDegPerRad, "-80 to 80");
  if (s.type != SignalType::kStep) {
    require(std::isfinite(s.duration_s) && s.duration_s > 0.0, "duration_s", s.duration_s, "> 0");
  }
  if (s.type == SignalType::kSine) {
    require(std::isfinite(s.period_s) && s.period_s > 0.0, "period_s", s.period_s, "> 0");
  }
}

ReferenceGenerator::ReferenceGenerator(std::array<ChannelReference, kChannelCount> channels,
                                       math::Euler trim)
    : channels_(std::move(channels)), trim_(trim) {}

math::Euler ReferenceGenerator::at(double t_s) const noexcept {
  return math::Euler{trim_.roll_rad + channels_[kRoll].value(t_s),
                     trim_.pitch_rad + channels_[kPitch].value(t_s),
                     math::wrap_pi(trim_.yaw_rad + channels_[kYaw].value(t_s))};
}

}  // namespace heli::scenario
