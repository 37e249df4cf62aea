#pragma once
// Command-line parsing with the documented exit codes: CLI11_PARSE returns CLI11's own codes
// (105 conversion, 106 extras, 109 ...), the tools promise 1 for any bad option.
#include <CLI/CLI.hpp>
#include <optional>

#include "heli/util/exit_codes.hpp"

namespace heli::tools {

/// Parses argv into `app`. Returns the code to exit with at once (0 after --help / --version,
/// kExitConfig after a parse error, whose message CLI11 has printed naming the option),
/// or nothing to go on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitConfig;
  }
  return std::nullopt;
}

}  // namespace heli::tools
