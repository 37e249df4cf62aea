#pragma once
// The reference role: the scenario's attitude references, relative to the true plant's hover
// trim attitude (what the supervisor publishes and heli-sim feeds its controller).
#include <cstdint>

#include "heli/math/rotation.hpp"
#include "heli/run/run_inputs.hpp"
#include "heli/run/timing.hpp"
#include "heli/scenario/reference.hpp"

namespace heli::run {

class ReferenceStage {
 public:
  /// Trims the true plant (run::hover_trim) for the reference's origin. May throw.
  void configure(const RunInputs& inputs, const RunTiming& timing);
  /// The same with the trim attitude [rad] of a PlantStage configured from the same inputs
  /// (one process flying both roles trims once).
  void configure(const RunInputs& inputs, const RunTiming& timing,
                 const math::Euler& trim_attitude);
  /// The commanded attitude of plant step k [rad]. noexcept, no allocation.
  math::Euler at_step(std::uint64_t k) const noexcept { return references_.at(timing_.time_s(k)); }
  const scenario::ReferenceGenerator& generator() const noexcept { return references_; }

 private:
  scenario::ReferenceGenerator references_;
  RunTiming timing_{};
};

}  // namespace heli::run
