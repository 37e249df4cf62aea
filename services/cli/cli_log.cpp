#include "cli_log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <vector>

namespace heli::tools {

std::shared_ptr<spdlog::logger> make_cli_logger(const std::string& name,
                                                const std::string& log_file, bool quiet) {
  std::vector<spdlog::sink_ptr> sinks;
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(quiet ? spdlog::level::warn : spdlog::level::info);
  sinks.push_back(console);
  if (!log_file.empty()) {
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file, true));
  }
  auto log = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
  log->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  log->set_level(spdlog::level::info);
  return log;
}

std::shared_ptr<spdlog::logger> file_only(const spdlog::logger& log) {
  const std::vector<spdlog::sink_ptr>& sinks = log.sinks();
  // make_cli_logger puts the terminal first.
  auto out = std::make_shared<spdlog::logger>(log.name(), sinks.begin() + 1, sinks.end());
  out->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  out->set_level(log.level());
  return out;
}

}  // namespace heli::tools
