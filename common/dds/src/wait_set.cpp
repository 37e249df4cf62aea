#include "heli/dds/wait_set.hpp"

#include <pthread.h>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <stdexcept>

namespace heli::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {
// Conditions a loop waits on: the stop guard plus a handful of readers.
constexpr std::size_t kReservedConditions = 16;
}  // namespace

WaitSet::WaitSet() {
  active_.reserve(kReservedConditions);
  wait_set_.attach_condition(stop_guard_);
}

WaitSet::~WaitSet() {
  fdds::ConditionSeq attached;
  wait_set_.get_conditions(attached);
  for (fdds::Condition* c : attached) {
    wait_set_.detach_condition(*c);
  }
}

void WaitSet::attach_reader(fdds::DataReader* reader) {
  if (reader == nullptr) {
    throw std::invalid_argument("WaitSet::attach: the reader has no DDS entity");
  }
  fdds::StatusCondition& cond = reader->get_statuscondition();
  cond.set_enabled_statuses(fdds::StatusMask::data_available());
  wait_set_.attach_condition(cond);
}

void WaitSet::set_reader_wakes(fdds::DataReader* reader, bool wakes) noexcept {
  if (reader == nullptr) return;
  reader->get_statuscondition().set_enabled_statuses(wakes ? fdds::StatusMask::data_available()
                                                           : fdds::StatusMask::none());
}

void WaitSet::stop() noexcept {
  stop_requested_.store(true);
  stop_guard_.set_trigger_value(true);
}

WaitResult WaitSet::wait(double timeout_s) noexcept {
  if (stop_requested_.load()) {
    return WaitResult::kStopped;
  }
  active_.clear();
  const ReturnCode_t rc = wait_set_.wait(active_, eprosima::fastrtps::Duration_t(timeout_s));
  if (stop_requested_.load()) {
    return WaitResult::kStopped;
  }
  return rc == ReturnCode_t::RETCODE_OK && !active_.empty() ? WaitResult::kData
                                                            : WaitResult::kTimeout;
}

StopSignals::StopSignals(WaitSet& ws) : wait_set_(ws) {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  if (pthread_sigmask(SIG_BLOCK, &set_, &previous_) != 0) {
    throw std::runtime_error("StopSignals: cannot block SIGINT/SIGTERM");
  }
  thread_ = std::thread([this] {
    for (;;) {
      int sig = 0;
      if (sigwait(&set_, &sig) != 0) {
        continue;
      }
      if (quitting_.load()) {
        return;
      }
      received_.store(sig);
      wait_set_.stop();
    }
  });
}

StopSignals::~StopSignals() {
  quitting_.store(true);
  // Directed at our thread, where SIGTERM is blocked: sigwait() returns and sees quitting_.
  pthread_kill(thread_.native_handle(), SIGTERM);
  thread_.join();
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

}  // namespace heli::dds
