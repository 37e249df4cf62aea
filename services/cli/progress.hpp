#pragma once
// A one-line progress bar on a terminal (stderr); silent when stderr is not a terminal, so
// logs and CI output stay clean.
#include <cstdint>

namespace heli::tools {

class ProgressBar {
 public:
  explicit ProgressBar(std::uint64_t total, bool enabled);
  void update(std::uint64_t done, double sim_time_s);
  void finish();

 private:
  std::uint64_t total_;
  bool enabled_;
  int last_percent_{-1};
};

/// True if stderr is a terminal.
bool stderr_is_terminal();

}  // namespace heli::tools
