#pragma once
// Attitude reference signals. Each channel's reference is the sum of its segments, added to
// the hover trim attitude: a scenario says "10 deg roll step", not "10 deg minus the trim roll".
#include <array>
#include <vector>

#include "heli/math/rotation.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::scenario {

enum class SignalType {
  kStep,     ///< amplitude from t_start on
  kRamp,     ///< slope amplitude/duration from t_start for duration, then held at amplitude
  kSine,     ///< amplitude * sin(2 pi (t - t_start) / period) during [t_start, t_start + duration]
  kDoublet,  ///< +amplitude for duration/2, then -amplitude for duration/2, then 0 (paper Figs 4-5)
};

/// The names of the values (YAML, logs, CSV).
inline constexpr auto kSignalTypeNames =
    util::enum_names<SignalType>("step", "ramp", "sine", "doublet");
const char* to_string(SignalType type) noexcept;

struct ReferenceSegment {
  SignalType type{SignalType::kStep};
  double t_start_s{0.0};      ///< start time [s]
  double amplitude_rad{0.0};  ///< step size, ramp end value, sine or doublet amplitude [rad]
  double duration_s{0.0};     ///< ramp / sine / doublet length [s]; unused for a step
  double period_s{0.0};       ///< sine period [s]
};

/// Channel order everywhere: roll (phi), pitch (theta), yaw (psi).
enum Channel : int { kRoll = 0, kPitch = 1, kYaw = 2 };
constexpr int kChannelCount = 3;
constexpr std::array<const char*, kChannelCount> kChannelNames{"roll", "pitch", "yaw"};

/// The reference of one channel: a sum of segments [rad], relative to the trim attitude.
struct ChannelReference {
  std::vector<ReferenceSegment> segments;
  /// Value at t [s], without the trim offset [rad]. noexcept, allocation free.
  double value(double t_s) const noexcept;
  /// Times [s] where the value jumps or changes slope (segment starts and ends), sorted.
  std::vector<double> change_times() const;
};

void validate(const ReferenceSegment& s, const char* channel, std::size_t index);

/// Sum of the three channels on top of the trim attitude, as ZYX Euler angles [rad].
class ReferenceGenerator {
 public:
  ReferenceGenerator() = default;
  ReferenceGenerator(std::array<ChannelReference, kChannelCount> channels, math::Euler trim);
  math::Euler at(double t_s) const noexcept;
  const ChannelReference& channel(int c) const { return channels_[static_cast<std::size_t>(c)]; }
  const math::Euler& trim() const { return trim_; }

 private:
  std::array<ChannelReference, kChannelCount> channels_{};
  math::Euler trim_{};
};

}  // namespace heli::scenario
