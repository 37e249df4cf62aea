#include "heli/control/controller.hpp"

namespace heli::control {

const char* to_string(ControllerType t) noexcept {
  return util::name_of(kControllerTypeNames, t);
}

const std::string& ControllerParams::preset_name() const noexcept {
  return type == ControllerType::kCascadedPid ? pid.preset_name : adrc.preset_name;
}

double ControllerParams::h_s() const noexcept {
  return type == ControllerType::kCascadedPid ? pid.h_s : adrc.h_s;
}

bool ControllerParams::uses_body_rates() const noexcept {
  return type == ControllerType::kCascadedPid || control::uses_body_rates(adrc);
}

void validate(const ControllerParams& p) {
  if (p.type == ControllerType::kCascadedPid) {
    validate(p.pid);
  } else {
    validate(p.adrc);
  }
}

std::unique_ptr<AttitudeController> make_controller(const ControllerParams& p,
                                                    const NominalModel& m, const InputLimits& l) {
  if (p.type == ControllerType::kCascadedPid) {
    auto c = std::make_unique<CascadedPid>();
    c->configure(p.pid, m, l);
    return c;
  }
  auto c = std::make_unique<ThreeChannelAdrc>();
  c->configure(p.adrc, m, l);
  return c;
}

}  // namespace heli::control
