#include "heli/runtime/logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <stdexcept>
#include <vector>

namespace heli::runtime {

spdlog::level::level_enum parse_log_level(const std::string& level) {
  static constexpr const char* kNames[] = {"trace", "debug",    "info", "warn",
                                           "error", "critical", "off"};
  static constexpr spdlog::level::level_enum kLevels[] = {
      spdlog::level::trace, spdlog::level::debug,    spdlog::level::info, spdlog::level::warn,
      spdlog::level::err,   spdlog::level::critical, spdlog::level::off};
  for (std::size_t i = 0; i < std::size(kNames); ++i) {
    if (level == kNames[i]) return kLevels[i];
  }
  throw std::invalid_argument("--log-level: got \"" + level + "\", accepted: " + kLogLevels);
}

std::shared_ptr<spdlog::logger> make_logger(const std::string& name, const std::string& level,
                                            const std::string& log_file) {
  std::vector<spdlog::sink_ptr> sinks;
  sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  if (!log_file.empty()) {
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file, true));
  }
  auto log = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
  log->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  log->set_level(parse_log_level(level));
  log->flush_on(spdlog::level::info);
  return log;
}

}  // namespace heli::runtime
