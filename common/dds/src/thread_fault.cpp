#include "heli/dds/thread_fault.hpp"

#include <cxxabi.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <typeinfo>

namespace heli::dds {
namespace {

/// Mangled-name prefix of every boost.interprocess type (interprocess_exception, lock_exception):
/// matched by name because Fast DDS builds boost.interprocess into its own library.
constexpr const char* kInterprocessPrefix = "N5boost12interprocess";
constexpr std::size_t kWhatCapacity = 256;

std::atomic<bool> g_claimed{false};
std::atomic<bool> g_fault{false};
std::atomic<bool> g_results_written{false};
std::atomic<int> g_exit_code{kThreadFaultExitCode};
char g_what[kWhatCapacity] = {};
std::terminate_handler g_previous = nullptr;
std::once_flag g_install;

bool current_is_interprocess() noexcept {
  const std::type_info* t = abi::__cxa_current_exception_type();
  return t != nullptr &&
         std::strncmp(t->name(), kInterprocessPrefix, std::strlen(kInterprocessPrefix)) == 0;
}

void remember_what() noexcept {
  try {
    std::rethrow_exception(std::current_exception());
  } catch (const std::exception& e) {
    std::snprintf(g_what, sizeof g_what, "%s", e.what());
  } catch (...) {
    std::snprintf(g_what, sizeof g_what, "%s", "boost::interprocess exception");
  }
}

[[noreturn]] void on_terminate() noexcept {
  if (!current_is_interprocess()) {
    if (g_previous != nullptr) g_previous();
    std::abort();
  }
  const bool first = !g_claimed.exchange(true);  // a second faulted thread only parks
  if (first) remember_what();
  g_fault.store(true);
  const bool written = g_results_written.load();
  // The main thread cannot park: no other thread would finish its work.
  const bool exit_now = written || gettid() == getpid();
  if (first || exit_now) {
    std::fprintf(stderr,
                 "heli: a Fast DDS thread lost a shared-memory lock held by a dead peer (%s)",
                 g_what);
    if (exit_now) {
      std::fprintf(stderr, "%s; exit %d\n", written ? " after the results were written" : "",
                   thread_fault_exit_code(g_exit_code.load()));
      exit_after_thread_fault(g_exit_code.load());
    }
    std::fprintf(stderr, "; stopping this process as on SIGTERM\n");
    std::fflush(stderr);
    // Process-directed: the StopSignals thread takes it (every other thread blocks SIGTERM).
    kill(getpid(), SIGTERM);
  }
  for (;;) pause();
}

}  // namespace

void install_thread_fault_guard() noexcept {
  std::call_once(g_install, [] { g_previous = std::set_terminate(on_terminate); });
}

void results_written(int code) noexcept {
  g_exit_code.store(code);
  g_results_written.store(true);
}

bool thread_fault() noexcept {
  return g_fault.load();
}

const char* thread_fault_what() noexcept {
  return g_fault.load() ? g_what : "";
}

int thread_fault_exit_code(int code) noexcept {
  return code != 0 ? code : kThreadFaultExitCode;
}

void exit_after_thread_fault(int code) noexcept {
  std::fflush(nullptr);
  std::_Exit(thread_fault_exit_code(code));
}

}  // namespace heli::dds
