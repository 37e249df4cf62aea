#include "baseline_figures.hpp"

#include <fstream>
#include <stdexcept>

#include "heli/metrics/latency.hpp"
#include "heli/probe/latency_json.hpp"

namespace heli::bench {

void write_csv(const std::filesystem::path& path, const std::vector<PingRecord>& recs) {
  std::ofstream f(path);
  f << "seq,planned_ns,sent_ns,echo_recv_ns,echo_sent_ns,recv_ns\n";
  for (const PingRecord& r : recs) {
    f << r.seq << ',' << r.planned_ns << ',' << r.sent_ns << ',' << r.echo_recv_ns << ','
      << r.echo_sent_ns << ',' << r.recv_ns << '\n';
  }
  if (!f) throw std::runtime_error(path.string() + ": write error");
}

nlohmann::json run_figures(const std::vector<PingRecord>& recs) {
  std::vector<double> one_way, back, rtt, lateness;
  std::uint64_t lost = 0;
  for (const PingRecord& r : recs) {
    lateness.push_back(static_cast<double>(r.sent_ns - r.planned_ns) * 1e-3);
    if (r.recv_ns == 0) {
      // Without the pong the echo's stamps are unknown: lost on one of the two ways.
      ++lost;
      continue;
    }
    one_way.push_back(static_cast<double>(r.echo_recv_ns - r.sent_ns) * 1e-3);
    back.push_back(static_cast<double>(r.recv_ns - r.echo_sent_ns) * 1e-3);
    rtt.push_back(static_cast<double>(r.recv_ns - r.sent_ns) * 1e-3);
  }
  return {{"pings", recs.size()},
          {"pongs", rtt.size()},
          {"lost", lost},
          {"one_way_ping_us", heli::probe::to_json(heli::metrics::summarise_latency(one_way))},
          {"one_way_pong_us", heli::probe::to_json(heli::metrics::summarise_latency(back))},
          {"round_trip_us", heli::probe::to_json(heli::metrics::summarise_latency(rtt))},
          {"send_lateness_us", heli::probe::to_json(heli::metrics::summarise_latency(lateness))}};
}

}  // namespace heli::bench
