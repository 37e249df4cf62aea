#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "heli/report/report.hpp"

namespace heli::report {
namespace {

// JSON has no NaN or infinity: a figure that does not apply (no step, never settled) is null.
nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json step_json(const sim::StepResult& s) {
  return {{"t_step_s", s.t_step_s},
          {"amplitude_deg", s.amplitude_deg},
          {"overshoot_pct", num(s.overshoot_pct)},
          {"rise_time_s", num(s.rise_time_s)},
          {"settling_time_s", num(s.settling_time_s)},
          {"steady_state_error_deg", num(s.steady_state_error_deg)},
          {"settled", s.settled}};
}

}  // namespace

nlohmann::json summary_to_json(const sim::RunSummary& s) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["preset"] = s.preset;
  j["status"] = s.status;
  if (s.status == "diverged") {
    j["divergence"] = {{"reason", s.divergence_reason}, {"t_s", s.divergence_time_s}};
  }
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["real_time_factor"] = s.wall_time_s > 0.0 ? num(s.sim_time_s / s.wall_time_s) : nullptr;
  j["steps"] = s.steps;
  j["rates_hz"] = {{"plant", s.plant_rate_hz}, {"controller", s.controller_rate_hz}};
  j["rejected_controller_inputs"] = s.rejected_controller_inputs;
  j["sensor_dropouts"] = s.sensor_dropouts;
  for (std::size_t c = 0; c < scenario::kChannelCount; ++c) {
    const sim::ChannelSummary& cs = s.channels[c];
    nlohmann::json ch;
    ch["rms_error_deg"] = num(cs.rms_error_deg);
    ch["max_error_deg"] = num(cs.max_error_deg);
    ch["td_rms_error_deg"] = num(cs.td_rms_error_deg);
    ch["eso_rms_error_deg"] = num(cs.eso_rms_error_deg);
    // The worst step, and the time of the step it came from.
    for (const char* m :
         {"overshoot_pct", "rise_time_s", "settling_time_s", "steady_state_error_deg"}) {
      const sim::MetricValue v = sim::channel_metric(cs, m);
      ch[m] = num(v.value);
      ch["worst_step_t_s"][m] = num(v.event_t_s);
    }
    const sim::MetricValue coupling = sim::channel_metric(cs, "coupling_pct");
    ch["coupling_pct"] = num(coupling.value);
    ch["coupling_event"] =
        coupling.event.empty()
            ? nlohmann::json()
            : nlohmann::json{{"event", coupling.event}, {"t_s", num(coupling.event_t_s)}};
    ch["steps"] = nlohmann::json::array();
    for (const auto& st : cs.steps) ch["steps"].push_back(step_json(st));
    ch["disturbances"] = nlohmann::json::array();
    for (const auto& d : cs.disturbances) {
      ch["disturbances"].push_back({{"t_start_s", d.t_start_s},
                                    {"torque_nm", d.torque_nm},
                                    {"peak_deviation_deg", num(d.peak_deviation_deg)},
                                    {"recovery_time_s", num(d.recovery_time_s)},
                                    {"iae_deg_s", num(d.iae_deg_s)},
                                    {"recovered", d.recovered}});
    }
    ch["couplings"] = nlohmann::json::array();
    for (const auto& k : cs.couplings) {
      ch["couplings"].push_back({{"t_s", k.t_s},
                                 {"from", scenario::kChannelNames[k.from]},
                                 {"amplitude_deg", k.amplitude_deg},
                                 {"deviation_deg", num(k.deviation_deg)},
                                 {"coupling_pct", num(k.coupling_pct)}});
    }
    j[scenario::kChannelNames[c]] = ch;
  }
  j["criteria"] = nlohmann::json::array();
  for (const auto& cr : s.criteria) {
    j["criteria"].push_back(
        {{"channel", cr.criterion.channel},
         {"metric", cr.criterion.metric},
         {"max", cr.criterion.max},
         {"value", num(cr.value.value)},
         {"event", cr.value.event.empty() ? nlohmann::json() : nlohmann::json(cr.value.event)},
         {"event_t_s", num(cr.value.event_t_s)},
         {"pass", cr.pass}});
  }
  j["pass"] = s.pass;
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  out << j.dump(2) << '\n';
  out.close();  // the flush, where a full disk fails
  if (!out) {
    const std::string why = std::strerror(errno);
    // Half a summary is a claim nobody can check: none is better.
    std::remove(path.c_str());
    throw std::runtime_error(path + ": write error: " + why);
  }
}

}  // namespace heli::report
