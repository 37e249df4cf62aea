#pragma once
// heli-bench's report for people: bench.md, the tables of bench.json (baselines, system runs,
// targets), and the baselines' ratios to the plain socket of the same rate.
#include <filesystem>
#include <nlohmann/json.hpp>

namespace heli::bench {

/// Ratios of each baseline's one-way p50 and p99 to the plain UDP socket's at the same rate:
/// what the middleware adds on this machine.
void add_socket_ratios(nlohmann::json& baselines);

/// Writes bench.md from bench.json's `report`; throws std::runtime_error naming the file.
void write_bench_md(const std::filesystem::path& path, const nlohmann::json& report);

}  // namespace heli::bench
