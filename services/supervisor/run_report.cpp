#include "run_report.hpp"

#include <string>

namespace heli::supervisor {
namespace {

constexpr LoopTopic kLoopTopics[] = {LoopTopic::kPlantState, LoopTopic::kSensorSample,
                                     LoopTopic::kActuatorCommand, LoopTopic::kControllerTelemetry};

}  // namespace

nlohmann::json timing_json(const Recorder& r, const char* clock, std::uint64_t end_step,
                           double wall_time_s) {
  nlohmann::json j;
  j["clock"] = clock;
  j["wall_time_s"] = wall_time_s;
  j["steps"] = end_step;
  j["steps_per_wall_s"] = wall_time_s > 0 ? static_cast<double>(end_step) / wall_time_s : 0.0;
  j["incomplete_rows"] = r.incomplete_rows(end_step);
  nlohmann::json topics = nlohmann::json::object();
  for (LoopTopic t : kLoopTopics) {
    const TopicTiming& tt = r.timing(t);
    const PeriodFigures f = period_figures(tt);
    // null: no deadline monitored on that topic
    const nlohmann::json missed =
        deadline_monitored(t) ? nlohmann::json(tt.deadline_missed) : nlohmann::json(nullptr);
    topics[to_string(t)] = {{"samples", tt.samples},
                            {"duplicates", tt.duplicates},
                            {"invalid", tt.invalid},
                            {"out_of_range", tt.out_of_range},
                            {"seq_gaps", tt.seq_gaps},
                            {"late", tt.late},
                            {"requested_deadline_missed", missed},
                            {"period_p50_us", f.p50_us},
                            {"period_p99_us", f.p99_us},
                            {"period_max_us", f.max_us}};
  }
  j["topics"] = topics;
  return j;
}

void log_topic_figures(spdlog::logger& log, const Recorder& r) {
  for (LoopTopic t : kLoopTopics) {
    const TopicTiming& tt = r.timing(t);
    const PeriodFigures f = period_figures(tt);
    const std::string missed = deadline_monitored(t)
                                   ? std::to_string(tt.deadline_missed) + " deadline missed"
                                   : std::string("no deadline");
    log.info(
        "{}: {} samples, {} duplicates, {} invalid, {} seq gaps, {}, period p50 {:.1f} us p99 "
        "{:.1f} us max {:.1f} us",
        to_string(t), tt.samples, tt.duplicates, tt.invalid, tt.seq_gaps, missed, f.p50_us,
        f.p99_us, f.max_us);
  }
}

}  // namespace heli::supervisor
