#include "heartbeat_log.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace heli::supervisor {

void HeartbeatLog::add(const char* service, const msg::Heartbeat& hb, std::int64_t taken_ns) {
  rows_.push_back(Row{service, hb, taken_ns});
}

void HeartbeatLog::write_csv(const std::string& path) const {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  std::fputs(
      "t_s,service,seq,state,sim_time_s,loop_count,deadline_missed,rejected_inputs,seq_gaps,"
      "period_p50_us,period_p99_us,period_max_us,latency_us\n",
      f.get());
  const std::int64_t t0 = rows_.empty() ? 0 : rows_.front().taken_ns;
  for (const Row& r : rows_) {
    const msg::Heartbeat& h = r.hb;
    std::fprintf(f.get(), "%.6f,%s,%llu,%u,%.6f,%llu,%llu,%llu,%llu,%.3f,%.3f,%.3f,%.3f\n",
                 static_cast<double>(r.taken_ns - t0) * 1e-9, r.service,
                 static_cast<unsigned long long>(h.seq()), static_cast<unsigned>(h.state()),
                 h.sim_time_s(), static_cast<unsigned long long>(h.loop_count()),
                 static_cast<unsigned long long>(h.deadline_missed()),
                 static_cast<unsigned long long>(h.rejected_inputs()),
                 static_cast<unsigned long long>(h.seq_gaps()), h.period_p50_us(),
                 h.period_p99_us(), h.period_max_us(),
                 static_cast<double>(r.taken_ns - h.stamp_ns()) * 1e-3);
  }
  const bool failed = std::ferror(f.get()) != 0;
  if (std::fclose(f.release()) != 0 || failed) throw std::runtime_error(path + ": write error");
}

}  // namespace heli::supervisor
