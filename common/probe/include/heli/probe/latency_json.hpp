#pragma once
// The JSON form of a latency summary, shared by the services' stats files and heli-bench:
// {"unit": "us", "count", "min", "p50", "p90", "p99", "p99_9", "max", "mean",
//  "histogram_lo_hi_count": [[lo_us, hi_us, count], ...]}.
#include <nlohmann/json.hpp>

#include "heli/metrics/latency.hpp"

namespace heli::probe {

nlohmann::json to_json(const metrics::LatencySummary& s);

}  // namespace heli::probe
