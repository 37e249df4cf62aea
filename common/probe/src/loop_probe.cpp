#include "heli/probe/loop_probe.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "heli/probe/alloc_counter.hpp"
#include "heli/probe/latency_json.hpp"

namespace heli::probe {
namespace {

constexpr double kNsPerUs = 1e3;
constexpr double kKibPerMib = 1024.0;
constexpr double kUsPerS = 1e6;

double seconds(const timeval& tv) {
  return static_cast<double>(tv.tv_sec) + static_cast<double>(tv.tv_usec) / kUsPerS;
}

}  // namespace

Channel::Channel(std::string name, std::string description, std::size_t capacity)
    : name_(std::move(name)), description_(std::move(description)) {
  const std::size_t n = std::min(capacity, kMaxChannelCapacity);
  t_ns_.reserve(n);
  value_ns_.reserve(n);
}

metrics::LatencySummary Channel::summary() const {
  std::vector<double> us;
  us.reserve(value_ns_.size());
  for (std::int64_t v : value_ns_) us.push_back(static_cast<double>(v) / kNsPerUs);
  return metrics::summarise_latency(std::move(us));
}

ResourceSnapshot snapshot(std::int64_t now_ns) noexcept {
  ResourceSnapshot s;
  s.wall_ns = now_ns;
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) == 0) {
    s.cpu_s = seconds(u.ru_utime) + seconds(u.ru_stime);
    s.peak_rss_mib = static_cast<double>(u.ru_maxrss) / kKibPerMib;  // Linux: ru_maxrss in KiB
  }
  s.process_allocations = process_allocation_count();
  s.thread_allocations = thread_allocation_count();
  return s;
}

LoopProbe::LoopProbe(std::string service) : service_(std::move(service)) {}

Channel& LoopProbe::add_channel(std::string name, std::string description, std::size_t capacity) {
  return channels_.emplace_back(std::move(name), std::move(description), capacity);
}

void LoopProbe::start_run(std::int64_t now_ns) noexcept {
  if (started_) return;
  started_ = true;
  at_start_ = snapshot(now_ns);
  at_warm_ = at_start_;
}

void LoopProbe::iteration() noexcept {
  if (!started_ || ended_) return;
  ++iterations_;
  if (!warm_ && iterations_ == kWarmupIterations) {
    warm_ = true;
    at_warm_ = snapshot(at_start_.wall_ns);
  }
  last_thread_allocations_ = thread_allocation_count();
  last_process_allocations_ = process_allocation_count();
}

void LoopProbe::end_run(std::int64_t now_ns) noexcept {
  if (!started_ || ended_) return;
  ended_ = true;
  at_end_ = snapshot(now_ns);
}

void LoopProbe::set_counter(const std::string& name, std::uint64_t value) {
  counters_[name] = value;
}

nlohmann::json LoopProbe::to_json() const {
  nlohmann::json channels = nlohmann::json::object();
  for (const Channel& c : channels_) {
    channels[c.name()] = {{"description", c.description()},
                          {"samples", c.size()},
                          {"dropped", c.dropped()},
                          {"latency_us", probe::to_json(c.summary())}};
  }
  nlohmann::json cost = {{"measured", started_ && ended_}};
  if (started_ && ended_) {
    const double wall_s = static_cast<double>(at_end_.wall_ns - at_start_.wall_ns) * 1e-9;
    const double cpu_s = at_end_.cpu_s - at_start_.cpu_s;
    const std::uint64_t after_warm = warm_ ? iterations_ - kWarmupIterations : 0;
    const std::int64_t thread_allocs = last_thread_allocations_ - at_warm_.thread_allocations;
    const std::int64_t process_allocs = last_process_allocations_ - at_warm_.process_allocations;
    cost = {{"measured", true},
            {"wall_s", wall_s},
            {"cpu_s", cpu_s},
            {"cpu_pct_of_one_core", wall_s > 0.0 ? 100.0 * cpu_s / wall_s : 0.0},
            {"peak_rss_mib", at_end_.peak_rss_mib},
            {"loop_iterations", iterations_},
            {"warmup_iterations", warm_ ? kWarmupIterations : iterations_},
            {"iterations_after_warmup", after_warm},
            {"allocations_after_warmup_loop_thread", warm_ ? thread_allocs : 0},
            {"allocations_after_warmup_process", warm_ ? process_allocs : 0},
            {"allocations_per_iteration_loop_thread",
             after_warm > 0 ? static_cast<double>(thread_allocs) / static_cast<double>(after_warm)
                            : 0.0},
            {"allocations_per_iteration_process",
             after_warm > 0 ? static_cast<double>(process_allocs) / static_cast<double>(after_warm)
                            : 0.0}};
  }
  return {{"service", service_},
          {"units", {{"latency_us", "us"}, {"wall_s", "s"}, {"cpu_s", "s"}, {"rss", "MiB"}}},
          {"channels", channels},
          {"cost", cost},
          {"counters", counters_}};
}

void LoopProbe::write(const std::string& json_path, const std::string& csv_path) const {
  {
    std::ofstream j(json_path);
    j << to_json().dump(2) << '\n';
    if (!j) throw std::runtime_error(json_path + ": cannot write the stats file");
  }
  std::ofstream c(csv_path);
  c << "channel,t_ns,value_ns\n";
  for (const Channel& ch : channels_) {
    const auto& t = ch.times_ns();
    const auto& v = ch.values_ns();
    for (std::size_t i = 0; i < v.size(); ++i) {
      c << ch.name() << ',' << (t[i] - at_start_.wall_ns) << ',' << v[i] << '\n';
    }
  }
  if (!c) throw std::runtime_error(csv_path + ": cannot write the samples file");
}

std::string samples_csv_path(const std::string& stats_json_path) {
  const std::string suffix = ".stats.json";
  const std::string& p = stats_json_path;
  if (p.size() >= suffix.size() &&
      p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return p.substr(0, p.size() - suffix.size()) + ".samples.csv";
  }
  return p + ".samples.csv";
}

}  // namespace heli::probe
