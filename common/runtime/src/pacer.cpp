#include "heli/runtime/pacer.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

namespace heli::runtime {

bool set_timer_slack() noexcept {
  return prctl(PR_SET_TIMERSLACK, kTimerSlackNs, 0, 0, 0) == 0;
}

void set_rt_priority(int priority) {
  if (priority == 0) return;
  sched_param p{};
  p.sched_priority = priority;
  if (const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); err != 0) {
    throw std::runtime_error("--rt-priority " + std::to_string(priority) +
                             ": SCHED_FIFO refused (" + std::strerror(err) +
                             "); run as root, grant CAP_SYS_NICE or an rtprio limit, or use 0");
  }
}

Pacer::Pacer(double rate_hz) : period_(0) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) {
    throw std::invalid_argument("pacer rate_hz: got " + std::to_string(rate_hz) +
                                ", accepted: finite, > 0");
  }
  period_ = std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(1e9 / rate_hz)));
  if (period_.count() <= 0) {
    throw std::invalid_argument("pacer rate_hz: got " + std::to_string(rate_hz) +
                                ", accepted: <= 1e9 (period of at least 1 ns)");
  }
}

void Pacer::start() noexcept {
  next_ = Clock::now() + period_;
  ticks_ = 0;
  missed_ = 0;
  max_lateness_ns_ = 0;
}

std::int64_t Pacer::wait_next() noexcept {
  std::this_thread::sleep_until(next_);
  const auto now = Clock::now();
  const std::int64_t late = std::max<std::int64_t>(
      0, std::chrono::duration_cast<std::chrono::nanoseconds>(now - next_).count());
  max_lateness_ns_ = std::max(max_lateness_ns_, late);
  ++ticks_;
  next_ += period_;
  // More than a whole period behind: skip the ticks already lost rather than bursting.
  while (now - next_ > period_) {
    next_ += period_;
    ++missed_;
  }
  return late;
}

}  // namespace heli::runtime
