#pragma once
// spdlog set-up of a service: stderr (colour when a terminal), optionally a file, one pattern.
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace heli::runtime {

/// Accepted --log-level values, most verbose first.
constexpr const char* kLogLevels = "trace, debug, info, warn, error, critical, off";

/// The spdlog level of a --log-level value; throws std::invalid_argument naming the value and
/// kLogLevels when unknown.
spdlog::level::level_enum parse_log_level(const std::string& level);

/// A logger named `name` that writes to stderr and, if log_file is not empty, to that file
/// (truncated). Pattern "[time] [name] [level] message". Throws spdlog::spdlog_ex if the file
/// cannot be opened.
std::shared_ptr<spdlog::logger> make_logger(const std::string& name, const std::string& level,
                                            const std::string& log_file = "");

}  // namespace heli::runtime
