#include "heli/run/reference_stage.hpp"

#include "heli/run/plant_stage.hpp"

namespace heli::run {

void ReferenceStage::configure(const RunInputs& inputs, const RunTiming& timing) {
  configure(inputs, timing, hover_trim(inputs).attitude);
}

void ReferenceStage::configure(const RunInputs& inputs, const RunTiming& timing,
                               const math::Euler& trim_attitude) {
  timing_ = timing;
  references_ = scenario::ReferenceGenerator(inputs.scenario.references, trim_attitude);
}

}  // namespace heli::run
