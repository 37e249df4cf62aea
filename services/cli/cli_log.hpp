#pragma once
// The logger of the offline command-line tools (heli-sim, heli-study): the terminal (stderr,
// warnings only with --quiet) and, when given, a log file in the output folder.
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace heli::tools {

std::shared_ptr<spdlog::logger> make_cli_logger(const std::string& name,
                                                const std::string& log_file, bool quiet);

}  // namespace heli::tools
