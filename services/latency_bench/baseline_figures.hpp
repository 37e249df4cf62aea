#pragma once
// One ping-pong baseline's records on disk and its figures: one-way ping and pong, round trip
// and send lateness against the plan [us], losses.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "ping_pong.hpp"

namespace heli::bench {

/// <run>.csv: one line per ping with its five steady-clock stamps [ns]; throws naming the file.
void write_csv(const std::filesystem::path& path, const std::vector<PingRecord>& recs);

/// The figures of one run, from its records.
nlohmann::json run_figures(const std::vector<PingRecord>& recs);

}  // namespace heli::bench
