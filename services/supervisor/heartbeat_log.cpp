#include "heartbeat_log.hpp"

#include <cstdio>
#include <stdexcept>

#include "heli/runtime/heartbeat.hpp"

namespace heli::supervisor {
namespace {
constexpr std::size_t kLineMax = 512;  // one heartbeat line [bytes]
}  // namespace

HeartbeatLog::HeartbeatLog(const std::string& path, std::size_t capacity)
    : ring_(capacity), file_(path) {
  file_.append(std::string(
      "t_s,service,seq,state,sim_time_s,loop_count,deadline_missed,rejected_inputs,seq_gaps,"
      "period_p50_us,period_p99_us,period_max_us,latency_us\n"));
  file_.flush();
}

bool HeartbeatLog::add(const char* service, const msg::Heartbeat& hb,
                       std::int64_t taken_ns) noexcept {
  if (ring_.push(Row{service, hb, taken_ns})) return true;
  ++dropped_;
  return false;
}

void HeartbeatLog::drain() {
  Row r;
  char line[kLineMax];
  while (ring_.pop(r)) {
    if (t0_ns_ < 0) t0_ns_ = r.taken_ns;
    const msg::Heartbeat& h = r.hb;
    const int n = std::snprintf(
        line, sizeof line, "%.6f,%s,%llu,%u,%.6f,%llu,%llu,%llu,%llu,%.3f,%.3f,%.3f,%.3f\n",
        static_cast<double>(r.taken_ns - t0_ns_) * 1e-9, r.service,
        static_cast<unsigned long long>(h.seq()), static_cast<unsigned>(h.state()), h.sim_time_s(),
        static_cast<unsigned long long>(h.loop_count()),
        static_cast<unsigned long long>(h.deadline_missed()),
        static_cast<unsigned long long>(h.rejected_inputs()),
        static_cast<unsigned long long>(h.seq_gaps()), h.period_p50_us(), h.period_p99_us(),
        h.period_max_us(), static_cast<double>(r.taken_ns - h.stamp_ns()) * 1e-3);
    if (n <= 0 || static_cast<std::size_t>(n) >= sizeof line) {
      throw std::runtime_error(file_.path() + ": a heartbeat line does not fit");
    }
    file_.append(line, static_cast<std::size_t>(n));
    if (mcap_ != nullptr) {
      report::HeartbeatRecord m;
      m.service = r.service;
      m.state = h.state();
      m.state_name = runtime::to_string(static_cast<dds::ServiceState>(h.state()));
      m.seq = h.seq();
      m.sim_time_s = h.sim_time_s();
      m.taken_s = static_cast<double>(r.taken_ns - t0_ns_) * 1e-9;
      m.loop_count = h.loop_count();
      m.deadline_missed = h.deadline_missed();
      m.rejected_inputs = h.rejected_inputs();
      m.seq_gaps = h.seq_gaps();
      m.period_p50_us = h.period_p50_us();
      m.period_p99_us = h.period_p99_us();
      m.period_max_us = h.period_max_us();
      m.latency_us = static_cast<double>(r.taken_ns - h.stamp_ns()) * 1e-3;
      mcap_->append(m);
    }
  }
}

}  // namespace heli::supervisor
