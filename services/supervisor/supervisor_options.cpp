// The supervisor-only options, checked at the command line's boundary.
#include <cmath>
#include <stdexcept>
#include <string>

#include "supervisor_app.hpp"

namespace heli::supervisor {

void validate(const SupervisorOptions& o) {
  if (!std::isfinite(o.startup_timeout_s) || o.startup_timeout_s <= 0.0) {
    throw std::invalid_argument("--startup-timeout: got " + std::to_string(o.startup_timeout_s) +
                                ", accepted: > 0 [s]");
  }
  if (!std::isfinite(o.match_timeout_s) || o.match_timeout_s <= 0.0) {
    throw std::invalid_argument("--match-timeout: got " + std::to_string(o.match_timeout_s) +
                                ", accepted: > 0 [s]");
  }
  if (o.common.out_dir.empty()) {
    throw std::invalid_argument("--out: got '', accepted: a folder path");
  }
}

}  // namespace heli::supervisor
