#pragma once
// Survives one known Fast DDS 2.9.1 defect instead of aborting the process.
//
// A data-sharing reader's notification mutex lives in /dev/shm and is locked by every writer
// that notifies it. When a writer process is killed while it holds that mutex, the reader
// process's data-sharing listener thread (DataSharingListener::run) times out on the lock after
// 1 s (boost.interprocess, BOOST_INTERPROCESS_TIMEOUT_WHEN_LOCKING) and 2.9.1 does not catch the
// exception there (later Fast DDS releases do): std::terminate aborts the reader's process, e.g.
// the supervisor 1 s after it failed safe on a killed controller (exit 134, no summary.json).
// Our own writes already catch the same exception (WriterCore::write).
//
// The guard is a std::terminate handler. For an exception of boost::interprocess thrown in a
// thread of Fast DDS it records the fault, asks the process to stop as SIGTERM does (the
// StopSignals thread receives it, so the service stops and writes its results), and parks the
// faulted thread for good (see results_written() for the main thread and for shutdown). Any other
// exception still aborts as before. After a fault the participant's entities cannot be deleted
// (deleting the reader locks the dead peer's mutex again and joins the parked thread), so the DDS
// wrappers skip deletion and the process ends with exit_after_thread_fault().
namespace heli::dds {

/// Installs the terminate handler (idempotent; Participant's constructor calls it).
void install_thread_fault_guard() noexcept;

/// Call once the process's results are written, before its DDS entities are deleted: a fault
/// from then on (deleting a data-sharing reader locks the same dead peer's mutex) ends the
/// process at once with thread_fault_exit_code(code). A fault on the main thread before that
/// also ends it at once (no other thread would finish the work), with kThreadFaultExitCode.
void results_written(int code) noexcept;

/// True once a Fast DDS thread was lost to the defect above.
bool thread_fault() noexcept;

/// What the lost thread threw (empty while none).
const char* thread_fault_what() noexcept;

/// Exit code of a service that stopped on a fault but would otherwise exit 0 (= the services'
/// kExitRuntime: DDS or run-time failure).
constexpr int kThreadFaultExitCode = 2;

/// Exit code after a fault: `code` if it already reports a failure, else kThreadFaultExitCode.
int thread_fault_exit_code(int code) noexcept;

/// Flushes stdio and ends the process with thread_fault_exit_code(code) without running
/// destructors (Fast DDS's factory would delete the participant at exit and hang on the parked
/// thread). Flush the loggers first.
[[noreturn]] void exit_after_thread_fault(int code) noexcept;

}  // namespace heli::dds
