#pragma once
// The services' side of the loop probe (heli_probe): channel sizes for a run and the --stats
// output at stop.
#include <spdlog/logger.h>

#include <cstddef>
#include <cstdint>

#include "heli/probe/loop_probe.hpp"
#include "heli/runtime/options.hpp"

namespace heli::runtime {

/// Samples a service keeps per channel [-]: 131 s at 1 kHz (2 MiB), enough for the benchmarks'
/// runs; a longer run keeps its first samples (the rest are counted as dropped) so that a
/// service's memory stays flat however long it flies.
constexpr std::size_t kServiceChannelSamples = std::size_t{1} << 17;

/// Samples a per-step channel needs for a run of `steps` plant steps [-]: the steps plus 25 %
/// and a fixed margin for retransmits and republished samples (lockstep) and start-up, at most
/// 2^17 (131 s at 1 kHz: a longer run keeps its first samples, memory stays flat).
std::size_t channel_capacity(std::uint64_t steps) noexcept;

/// Writes `p` to o.stats_file and its samples CSV (probe::samples_csv_path) when --stats was
/// given. Returns kExitOk, or kExitOutput after logging the file that could not be written.
int write_stats(const probe::LoopProbe& p, const ServiceOptions& o, spdlog::logger& log) noexcept;

/// Before the run, when --stats was given: its folder must be writable, and an earlier run's
/// stats file and samples CSV at those paths are removed (a run that fails leaves none).
/// Throws report::OutputError naming the path and the OS error.
void prepare_stats_file(const ServiceOptions& o);

}  // namespace heli::runtime
