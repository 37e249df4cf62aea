#pragma once
// The DDS-Security material of a run (deploy/security/make_pki.sh): made on first use by the
// launchers, so that a fresh checkout runs secure without a manual step.
#include <cstdint>
#include <string>

#include "heli/runtime/options.hpp"

namespace heli::runtime {

/// Runs deploy/security/make_pki.sh on `dir` when DDS-Security is on (`level` not kOff) and the
/// folder is not complete (make_pki.sh check). Throws std::runtime_error naming the folder and
/// the script's exit status when it fails. Returns true when it made something.
bool ensure_security_material(dds::SecurityLevel level, const std::string& dir);

/// A run id drawn from std::random_device, never kDefaultRunId (the id of services started on
/// their own) and never 0: two launches on one domain land in different partitions.
std::uint32_t random_run_id();

}  // namespace heli::runtime
