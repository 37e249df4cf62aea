#include "heli/probe/latency_json.hpp"

namespace heli::probe {

nlohmann::json to_json(const metrics::LatencySummary& s) {
  nlohmann::json hist = nlohmann::json::array();
  for (const auto& b : s.histogram) hist.push_back({b.lo_us, b.hi_us, b.count});
  return {{"unit", "us"},       {"count", s.count},
          {"min", s.min_us},    {"p50", s.p50_us},
          {"p90", s.p90_us},    {"p99", s.p99_us},
          {"p99_9", s.p999_us}, {"max", s.max_us},
          {"mean", s.mean_us},  {"histogram_lo_hi_count", hist}};
}

}  // namespace heli::probe
