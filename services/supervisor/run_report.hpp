#pragma once
// What the supervisor reports of a recorded run besides the summary's metrics: the loop topics'
// figures (summary.json "timing".topics and one log line per topic).
#include <spdlog/logger.h>

#include <cstdint>
#include <nlohmann/json.hpp>

#include "heli/sim/summary.hpp"
#include "recorder.hpp"

namespace heli::supervisor {

/// The loop topics whose readers request a deadline: telemetry is written in the command's
/// step and carries none.
constexpr bool deadline_monitored(LoopTopic t) {
  return t != LoopTopic::kControllerTelemetry;
}

/// The timing figures of a run that ended at `end_step` after `wall_time_s` [s] of `clock`:
/// steps, rates, incomplete rows and, per loop topic, samples, losses and periods [us].
nlohmann::json timing_json(const Recorder& r, const char* clock, std::uint64_t end_step,
                           double wall_time_s);

/// One log line per loop topic with the same figures.
void log_topic_figures(spdlog::logger& log, const Recorder& r);

}  // namespace heli::supervisor
