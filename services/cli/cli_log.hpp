#pragma once
// The logger of the offline command-line tools (heli-sim, heli-study): the terminal (stderr,
// warnings only with --quiet) and, when given, a log file in the output folder.
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace heli::tools {

std::shared_ptr<spdlog::logger> make_cli_logger(const std::string& name,
                                                const std::string& log_file, bool quiet);

/// A logger of make_cli_logger's without its terminal: for lines the log file keeps and the
/// terminal shows in another form (heli-sim's results table).
std::shared_ptr<spdlog::logger> file_only(const spdlog::logger& log);

/// One log line per criterion of a run (sim::RunSummary::criteria): its value and pass (info)
/// or FAIL (warning), as heli-sim and heli-supervisor both report them.
template <typename Criteria>
void log_criteria(spdlog::logger& log, const Criteria& criteria) {
  for (const auto& cr : criteria) {
    // The worst event's time, so a failing criterion says which step or disturbance broke it.
    const std::string where =
        cr.value.event.empty()
            ? std::string()
            : fmt::format(" ({} at {:.3f} s)", cr.value.event, cr.value.event_t_s);
    if (cr.pass) {
      log.info("criterion {}.{} <= {}: {:.4g}{} pass", cr.criterion.channel, cr.criterion.metric,
               cr.criterion.max, cr.value.value, where);
    } else {
      log.warn("criterion {}.{} <= {}: {:.4g}{} FAIL", cr.criterion.channel, cr.criterion.metric,
               cr.criterion.max, cr.value.value, where);
    }
  }
}

}  // namespace heli::tools
