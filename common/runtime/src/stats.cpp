#include "heli/runtime/stats.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>

#include "heli/report/out_dir.hpp"

namespace heli::runtime {
namespace {
constexpr std::size_t kChannelMargin = 1024;

}  // namespace

std::size_t channel_capacity(std::uint64_t steps) noexcept {
  constexpr std::size_t kCap = std::min(kServiceChannelSamples, probe::kMaxChannelCapacity);
  if (steps >= kCap) return kCap;  // no overflow
  const std::uint64_t n = steps + steps / 4 + kChannelMargin;
  return static_cast<std::size_t>(std::min<std::uint64_t>(n, kCap));
}

int write_stats(const probe::LoopProbe& p, const ServiceOptions& o, spdlog::logger& log) noexcept {
  if (o.stats_file.empty()) return kExitOk;
  try {
    const std::string csv = probe::samples_csv_path(o.stats_file);
    p.write(o.stats_file, csv);
    log.info("loop stats written to {} (samples: {})", o.stats_file, csv);
    return kExitOk;
  } catch (const std::exception& e) {
    log.error("--stats: {}", e.what());
    return kExitOutput;
  }
}

void prepare_stats_file(const ServiceOptions& o) {
  if (o.stats_file.empty()) return;
  const std::filesystem::path json(o.stats_file);
  const std::filesystem::path csv(probe::samples_csv_path(o.stats_file));
  const std::string dir = json.has_parent_path() ? json.parent_path().string() : ".";
  report::prepare_out_dir(dir, {json.filename().string(), csv.filename().string()});
}

}  // namespace heli::runtime
