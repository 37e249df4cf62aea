#include "run_progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include "heli/runtime/heartbeat.hpp"

namespace heli::launch {
namespace {

/// heartbeats.csv's columns (services/supervisor/heartbeat_log.cpp writes them).
enum Column : std::size_t { kTime = 0, kService = 1, kState = 3, kSimTime = 4, kDeadline = 6 };
constexpr std::size_t kColumns = 13;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

/// The whole field as a finite number; false for an empty field, trailing text or NaN.
bool number(const std::string& field, double& out) {
  if (field.empty()) return false;
  char* end = nullptr;
  out = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && std::isfinite(out);
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

RunProgress::RunProgress(std::string heartbeats_csv, double duration_s)
    : path_(std::move(heartbeats_csv)), duration_s_(duration_s) {}

bool RunProgress::read_new() {
  std::ifstream in(path_, std::ios::binary);
  if (!in) return false;
  in.seekg(static_cast<std::streamoff>(offset_));
  std::string chunk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (chunk.empty()) return false;
  offset_ += chunk.size();
  partial_ += chunk;
  bool any = false;
  for (std::size_t nl = partial_.find('\n'); nl != std::string::npos; nl = partial_.find('\n')) {
    take(partial_.substr(0, nl));
    partial_.erase(0, nl + 1);
    any = true;
  }
  return any;
}

RunProgress::Service& RunProgress::service(const std::string& name) {
  for (Service& s : services_) {
    if (s.name == name) return s;
  }
  // Kept in the loop's order (then any other service, as it first reports), as line() shows them.
  const auto rank = [](const std::string& n) {
    const char* order[] = {"plant", "sensors", "controller"};
    return static_cast<std::size_t>(std::find(std::begin(order), std::end(order), n) -
                                    std::begin(order));
  };
  const auto at = std::find_if(services_.begin(), services_.end(),
                               [&](const Service& s) { return rank(s.name) > rank(name); });
  return *services_.insert(at, Service{name, "", 0});
}

void RunProgress::take(const std::string& line) {
  const std::vector<std::string> f = split(line);
  if (f.size() != kColumns || f[kService] == "service") return;  // the header, or not ours
  double t_s = 0.0, sim_s = 0.0, state = 0.0, missed = 0.0;
  if (!number(f[kTime], t_s) || !number(f[kSimTime], sim_s) || !number(f[kState], state) ||
      !number(f[kDeadline], missed) || state < 0.0 ||
      state > static_cast<double>(dds::kServiceStateMax) || state != std::floor(state) ||
      missed < 0.0) {
    return;
  }
  Service& s = service(f[kService]);
  const std::string name = runtime::to_string(static_cast<dds::ServiceState>(state));
  if (name == "holding" && s.state != "holding") ++holds_;
  s.state = name;
  s.deadline_missed = static_cast<std::uint64_t>(missed);
  if (f[kService] != "plant") return;
  sim_time_s_ = sim_s;
  if (name == "running" && std::isnan(t0_s_)) {
    t0_s_ = t_s;
    sim0_s_ = sim_s;
  }
  t_last_s_ = t_s;
}

std::string RunProgress::line() const {
  if (services_.empty()) return "";
  std::string out;
  if (std::isfinite(sim_time_s_)) {
    out = "t = " + fixed(sim_time_s_, 1) + " of " + fixed(duration_s_, 1) + " s";
    if (duration_s_ > 0.0) out += " (" + fixed(100.0 * sim_time_s_ / duration_s_, 0) + " %)";
    if (std::isfinite(t0_s_) && t_last_s_ > t0_s_) {
      out += ", " + fixed((sim_time_s_ - sim0_s_) / (t_last_s_ - t0_s_), 1) + "x real time";
    }
  } else {
    out = "waiting for the plant";
  }
  std::string states;
  std::uint64_t missed = 0;
  for (const Service& s : services_) {
    states += (states.empty() ? "" : ", ") + s.name + " " + s.state;
    missed += s.deadline_missed;
  }
  out += " | " + states + " | deadline misses " + std::to_string(missed);
  if (holds_ > 0) out += " | failsafe holds " + std::to_string(holds_);
  return out;
}

}  // namespace heli::launch
