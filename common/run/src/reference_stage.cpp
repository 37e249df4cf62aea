#include "heli/run/reference_stage.hpp"

#include "heli/run/plant_stage.hpp"

namespace heli::run {

void ReferenceStage::configure(const RunInputs& inputs, const RunTiming& timing) {
  timing_ = timing;
  references_ =
      scenario::ReferenceGenerator(inputs.scenario.references, hover_trim(inputs).attitude);
}

}  // namespace heli::run
