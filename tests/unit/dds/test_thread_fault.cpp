// unit.dds.thread_fault: the terminate guard for Fast DDS 2.9.1's uncaught lock timeout in its
// data-sharing listener thread (heli/dds/thread_fault.hpp). Each case runs in a child process
// (gtest death tests): the guard is process-wide and a fault is permanent.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>

#include "heli/dds/thread_fault.hpp"
#include "heli/dds/wait_set.hpp"

// The guard recognises boost.interprocess exceptions by their mangled type name; this stand-in
// has the same name as the one Fast DDS throws (boost's headers are not among our packages).
namespace boost::interprocess {
class interprocess_exception : public std::exception {
 public:
  interprocess_exception() = default;
  explicit interprocess_exception(const char* /*unused*/) {}
  const char* what() const noexcept override {
    return "Interprocess mutex timeout when locking. Possible deadlock: owner died without "
           "unlocking?";
  }
};
}  // namespace boost::interprocess

namespace heli::dds {
namespace {

/// [s] generous: the guard's SIGTERM reaches the wait-set within microseconds.
constexpr double kStopWaitS = 10.0;

/// Child body: a thread throws `E` out of its function, as DataSharingListener::run does.
template <typename E>
[[noreturn]] void throw_in_thread_and_report() {
  install_thread_fault_guard();
  WaitSet ws;
  StopSignals signals(ws);
  std::thread([] { throw E("thrown by the test"); }).detach();
  const bool stopped = ws.wait(kStopWaitS) == WaitResult::kStopped;
  const bool ok = stopped && thread_fault() && signals.received() == SIGTERM &&
                  std::strstr(thread_fault_what(), "owner died") != nullptr;
  // _exit: the parked thread must not be joined, and the verdict is the exit code.
  _exit(ok ? 0 : 1);
}

TEST(ThreadFaultDeathTest,
     GivenGuard_WhenAFastDdsThreadThrowsInterprocessLockTimeout_ThenProcessStopsAsOnSigterm) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // GIVEN the guard and the service's stop signals, WHEN a thread throws the lock timeout
  // THEN the wait-set is stopped by SIGTERM, the fault and its message are recorded, the thread
  // parks instead of aborting (exit 0 below), and stderr says what happened
  EXPECT_EXIT(throw_in_thread_and_report<boost::interprocess::interprocess_exception>(),
              ::testing::ExitedWithCode(0), "lost a shared-memory lock held by a dead peer");
}

TEST(ThreadFaultDeathTest, GivenGuard_WhenAThreadThrowsAnyOtherException_ThenProcessAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // GIVEN the guard, WHEN a thread throws a std::runtime_error THEN the process aborts as
  // without the guard (the default handler names the exception)
  EXPECT_EXIT(throw_in_thread_and_report<std::runtime_error>(), ::testing::KilledBySignal(SIGABRT),
              "thrown by the test");
}

/// Child body: the results are written (exit code `code`), then a thread throws the lock timeout
/// (as when a data-sharing reader is deleted at shutdown).
[[noreturn]] void fault_after_results(int code) {
  install_thread_fault_guard();
  results_written(code);
  std::thread([] { throw boost::interprocess::interprocess_exception(); }).detach();
  pause();
  _exit(1);  // not reached: the guard ends the process
}

/// Child body: the main thread terminates with the lock timeout current (as when it throws
/// out of a noexcept Fast DDS call).
[[noreturn]] void fault_on_main_thread() {
  install_thread_fault_guard();
  try {
    throw boost::interprocess::interprocess_exception();
  } catch (...) {
    std::terminate();
  }
}

TEST(ThreadFaultDeathTest, GivenResultsWritten_WhenAThreadFaults_ThenProcessExitsAtOnceWithCode) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // GIVEN results written with exit code 3, WHEN a thread throws the lock timeout THEN the
  // process ends at once with 3 instead of parking the thread
  EXPECT_EXIT(fault_after_results(3), ::testing::ExitedWithCode(3), "after the results");
  // and a clean 0 becomes 2: a lost thread is a run-time failure
  EXPECT_EXIT(fault_after_results(0), ::testing::ExitedWithCode(kThreadFaultExitCode),
              "after the results");
}

TEST(ThreadFaultDeathTest, GivenGuard_WhenTheMainThreadFaults_ThenProcessExits2NotHangs) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // GIVEN the guard, WHEN the main thread itself throws the lock timeout (nobody else would
  // finish its work) THEN the process ends with 2
  EXPECT_EXIT(fault_on_main_thread(), ::testing::ExitedWithCode(kThreadFaultExitCode),
              "lost a shared-memory lock");
}

TEST(ThreadFault, GivenNoFault_WhenQueried_ThenNoneAndExitCodesMapped) {
  // GIVEN a process where no thread faulted (the guard installed twice is harmless)
  install_thread_fault_guard();
  install_thread_fault_guard();
  // THEN no fault is reported, and a stop that would exit 0 after a fault exits 2, others keep
  // their code
  EXPECT_FALSE(thread_fault());
  EXPECT_STREQ(thread_fault_what(), "");
  EXPECT_EQ(thread_fault_exit_code(0), kThreadFaultExitCode);
  EXPECT_EQ(thread_fault_exit_code(3), 3);
}

}  // namespace
}  // namespace heli::dds
