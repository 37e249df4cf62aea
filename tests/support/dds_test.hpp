#pragma once
// Shared by the DDS tests: a participant on one of deploy/dds/profiles.xml's profiles in a given
// domain, and polling with a safety timeout (a status or sample is waited for, never timed; the
// timeout only keeps a broken build from hanging its test).
#include <chrono>
#include <string>
#include <thread>

#include "heli/dds/participant.hpp"

namespace heli::test {

/// Options of a participant on `profile` of the source tree's profiles file, in `domain`.
inline dds::ParticipantOptions participant_options(const std::string& profile, int domain) {
  dds::ParticipantOptions o;
  o.profiles_file = std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml";
  o.profile = profile;
  o.domain_id = domain;
  return o;
}

/// Polls `pred` every millisecond until it holds (true) or `timeout` passes (false).
template <typename Pred>
bool wait_until(Pred pred, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace heli::test
