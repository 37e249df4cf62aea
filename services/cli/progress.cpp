#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace heli::tools {

bool stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

ProgressBar::ProgressBar(std::uint64_t total, bool enabled)
    : total_(total == 0 ? 1 : total), enabled_(enabled) {}

void ProgressBar::update(std::uint64_t done, double sim_time_s) {
  if (!enabled_) return;
  const int percent = static_cast<int>(100 * done / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 40;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r[%.*s%*s] %3d %%  t = %.2f s", filled,
               "########################################", kWidth - filled, "", percent,
               sim_time_s);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  std::fputc('\n', stderr);
}

}  // namespace heli::tools
