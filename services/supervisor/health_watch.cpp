#include "health_watch.hpp"

#include <algorithm>
#include <stdexcept>

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"

namespace heli::supervisor {
HealthWatch::HealthWatch(dds::Participant& p, dds::WaitSet& ws, spdlog::logger& log,
                         HeartbeatLog& heartbeats, double silence_s)
    : log_(log), heartbeats_(heartbeats), silence_s_(silence_s) {
  for (std::size_t i = 0; i < kWatched.size(); ++i) {
    watches_[i].id = kWatched[i];
    watches_[i].reader = std::make_unique<runtime::HeartbeatReader>(
        p, runtime::heartbeat_topic(kWatched[i]), dds::kQosHeartbeat);
    ws.attach(*watches_[i].reader);
  }
}

void HealthWatch::add_deadline_topic(LoopTopic t, const char* dds_topic,
                                     const dds::ReaderCounters& c) {
  if (deadline_count_ == deadlines_.size()) {
    throw std::logic_error("HealthWatch: more deadline topics than the loop has");
  }
  deadlines_[deadline_count_++] = DeadlineLog{t, dds_topic, &c, 0, std::nullopt};
}

void HealthWatch::log_liveliness(Watch& w) {
  const std::uint64_t alive = w.reader->liveliness_alive();
  const std::uint64_t not_alive = w.reader->liveliness_not_alive();
  if (not_alive > w.not_alive_seen) {
    log_.error("heartbeat of {}: liveliness lost ({} time(s) since start)",
               runtime::to_string(w.id), not_alive);
  }
  // The first alive change is the service coming up; only one after a loss is a regain.
  if (alive > w.alive_seen && w.not_alive_seen > 0) {
    log_.info("heartbeat of {}: liveliness regained", runtime::to_string(w.id));
  }
  w.alive_seen = alive;
  w.not_alive_seen = not_alive;
}

void HealthWatch::poll() {
  msg::Heartbeat hb;
  for (Watch& w : watches_) {
    log_liveliness(w);
    while (w.reader->take_next(hb)) {
      if (!dds::validate(hb).ok() || hb.service() != static_cast<std::uint8_t>(w.id)) {
        ++w.rejected;
        continue;
      }
      if (!w.seen) log_.info("heartbeat of {} received", runtime::to_string(w.id));
      w.seen = true;
      w.last = Clock::now();
      w.last_msg = hb;
      heartbeats_.add(runtime::to_string(w.id), hb, dds::steady_now_ns());  // full: dropped
    }
  }
}

bool HealthWatch::all_seen() const {
  return std::all_of(watches_.begin(), watches_.end(), [](const Watch& w) { return w.seen; });
}

std::string HealthWatch::not_seen() const {
  std::string missing;
  for (const Watch& w : watches_) {
    if (!w.seen) missing += std::string(missing.empty() ? "" : ", ") + runtime::to_string(w.id);
  }
  return missing;
}

bool HealthWatch::armed(const Watch& w) {
  const auto s = static_cast<dds::ServiceState>(w.last_msg.state());
  return w.seen && (s == dds::ServiceState::kArmed || s == dds::ServiceState::kRunning);
}

bool HealthWatch::all_armed() const {
  return std::all_of(watches_.begin(), watches_.end(), armed);
}

std::string HealthWatch::not_armed() const {
  std::string missing;
  for (const Watch& w : watches_) {
    if (armed(w)) continue;
    missing += std::string(missing.empty() ? "" : ", ") + runtime::to_string(w.id) + " (state " +
               runtime::to_string(static_cast<dds::ServiceState>(w.last_msg.state())) + ")";
  }
  return missing;
}

bool HealthWatch::plant_stopping() const {
  return watches_[0].last_msg.state() == static_cast<std::uint8_t>(dds::ServiceState::kStopping);
}

void HealthWatch::start_run() {
  poll();
  for (Watch& w : watches_) w.not_alive_baseline = w.not_alive_seen;
  // Misses before the run (deadlines start with the first sample) are not the run's.
  for (std::size_t i = 0; i < deadline_count_; ++i) {
    deadlines_[i].logged = deadlines_[i].counters->requested_deadline_missed.load();
  }
}

void HealthWatch::log_deadline_misses(bool flush) {
  if (deadlines_frozen_) return;
  const Clock::time_point now = Clock::now();
  const auto interval = std::chrono::duration<double>(kDeadlineLogIntervalS);
  for (std::size_t i = 0; i < deadline_count_; ++i) {
    DeadlineLog& d = deadlines_[i];
    const std::uint64_t total = d.counters->requested_deadline_missed.load();
    if (total <= d.logged) continue;
    if (!flush && d.logged_at && now - *d.logged_at < interval) continue;
    log_.warn("deadline missed on {}: {} total", d.dds_topic, total);
    d.logged = total;
    d.logged_at = now;
  }
}

void HealthWatch::freeze_deadlines() {
  log_deadline_misses(/*flush=*/true);
  deadlines_frozen_ = true;
}

// Every watched service that failed, not only the first: a dead controller stalls the
// sensors' writes to its readers (a data-sharing lock the dead reader held times out after 1 s
// per write, WriterCore::write), so both heartbeats can lapse in the same poll and the first in
// kWatched order need not be the cause.
std::optional<std::string> HealthWatch::failure() const {
  std::string reasons;
  for (const Watch& w : watches_) {
    std::string why;
    if (w.not_alive_seen > w.not_alive_baseline) {
      why = "heartbeat liveliness lost";
    } else if (const double silent = seconds_since(w.last); silent > silence_s_) {
      why = "no heartbeat for " + std::to_string(silent) + " s";
    } else {
      continue;
    }
    if (!reasons.empty()) reasons += "; ";
    reasons += std::string(runtime::to_string(w.id)) + ": " + why;
  }
  if (reasons.empty()) return std::nullopt;
  return reasons;
}

std::vector<std::string> HealthWatch::lost_liveliness() const {
  std::vector<std::string> lost;
  for (const Watch& w : watches_) {
    const bool stopping =
        w.last_msg.state() == static_cast<std::uint8_t>(dds::ServiceState::kStopping);
    if (w.not_alive_seen <= w.not_alive_baseline || stopping) continue;
    lost.emplace_back(runtime::to_string(w.id));
  }
  return lost;
}

void HealthWatch::end_run(Recorder& recorder) {
  // The rate limit may have held back the last growth: the log ends on the final totals.
  log_deadline_misses(/*flush=*/true);
  for (std::size_t i = 0; i < deadline_count_; ++i) {
    recorder.set_deadline_missed(deadlines_[i].topic, deadlines_[i].logged);
  }
  for (Watch& w : watches_) w.not_alive_at_end = w.not_alive_seen;
}

nlohmann::json HealthWatch::services_json() const {
  nlohmann::json services = nlohmann::json::object();
  for (const Watch& w : watches_) {
    const msg::Heartbeat& h = w.last_msg;
    services[runtime::to_string(w.id)] = {
        {"loop_count", h.loop_count()},
        {"deadline_missed", h.deadline_missed()},
        {"rejected_inputs", h.rejected_inputs()},
        {"seq_gaps", h.seq_gaps()},
        {"period_p50_us", h.period_p50_us()},
        {"period_p99_us", h.period_p99_us()},
        {"period_max_us", h.period_max_us()},
        {"heartbeats_rejected", w.rejected},
        {"liveliness_lost", w.not_alive_at_end - w.not_alive_baseline}};
  }
  return services;
}

}  // namespace heli::supervisor
