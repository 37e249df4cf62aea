#pragma once
// Waiting for data or a stop request without spinning: a Fast DDS WaitSet with the readers'
// data-available conditions and one GuardCondition that a stop request triggers.
//
// Signals: GuardCondition::set_trigger_value locks a mutex, which a signal handler must not do
// (not async-signal-safe). StopSignals therefore blocks SIGINT/SIGTERM in the process and
// receives them in its own thread with sigwait(), which then triggers the guard like any
// thread would. Construct StopSignals FIRST in main(), before the Participant: threads inherit
// the signal mask, so Fast DDS's threads then never take the signal either.
#include <atomic>
#include <csignal>
#include <cstdint>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <thread>

#include "heli/dds/endpoint.hpp"

namespace heli::dds {

enum class WaitResult : std::uint8_t {
  kData,     ///< at least one attached reader has unread data
  kStopped,  ///< stop() was called (or a stop signal arrived)
  kTimeout,  ///< neither within the timeout
};

class WaitSet {
 public:
  /// Attaches the stop guard and reserves the active-condition list (no allocation in wait()).
  WaitSet();
  /// Detaches everything. Destroy before the readers attached to it.
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  /// Wakes wait() when the reader has unread data (enables its data_available condition).
  template <typename Msg, typename PubSubType>
  void attach(Reader<Msg, PubSubType>& reader) {
    attach_reader(reader.native());
  }
  /// Whether unread data on an attached reader wakes wait() (attach() enables it). Disabling
  /// leaves the reader attached and its samples readable; it allocates nothing.
  template <typename Msg, typename PubSubType>
  void set_wakes(Reader<Msg, PubSubType>& reader, bool wakes) noexcept {
    set_reader_wakes(reader.native(), wakes);
  }
  /// Triggers the stop guard: wait() returns kStopped from now on. Thread-safe; not for use
  /// inside a signal handler (see StopSignals).
  void stop() noexcept;
  bool stop_requested() const noexcept { return stop_requested_.load(); }
  /// Blocks up to timeout_s [s] (> 0).
  WaitResult wait(double timeout_s) noexcept;

 private:
  void attach_reader(eprosima::fastdds::dds::DataReader* reader);
  static void set_reader_wakes(eprosima::fastdds::dds::DataReader* reader, bool wakes) noexcept;

  eprosima::fastdds::dds::WaitSet wait_set_;
  eprosima::fastdds::dds::GuardCondition stop_guard_;
  eprosima::fastdds::dds::ConditionSeq active_;
  std::atomic<bool> stop_requested_{false};
};

/// SIGINT / SIGTERM -> ws.stop(), through a sigwait() thread (see the file comment).
class StopSignals {
 public:
  /// Blocks SIGINT and SIGTERM in the calling thread (inherited by every thread created later)
  /// and starts the receiving thread. Throws std::runtime_error if the mask cannot be set.
  explicit StopSignals(WaitSet& ws);
  /// Stops the receiving thread and restores the previous signal mask.
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal received (SIGINT or SIGTERM), 0 while none.
  int received() const noexcept { return received_.load(); }

 private:
  WaitSet& wait_set_;
  sigset_t set_{};
  sigset_t previous_{};
  std::atomic<int> received_{0};
  std::atomic<bool> quitting_{false};
  std::thread thread_;
};

}  // namespace heli::dds
