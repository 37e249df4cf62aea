#pragma once
// Child processes of the launchers (heli-launch, heli-bench): fork + exec with the child's
// stdout and stderr in one log file, and the child tied to the launcher's life.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace heli::runtime {

/// Signal a child started by spawn_logged() gets when the launcher dies (SIGKILL included):
/// SIGTERM, so that a service stops as on a stop request (deletes its DDS entities, leaves no
/// /dev/shm files, the supervisor writes what it recorded).
constexpr int kParentDeathSignal = 15;  // SIGTERM

/// How a launcher starts the participants of one run under Fast DDS 2.9.1, which can lose for
/// good the security handshake of a pair when a participant discovers two others at the same
/// moment (README, Security): services kStartStagger apart, longer than a handshake on one host
/// (35-100 ms measured, notes on Fast DDS 2.9.1), so that those already up meet one newcomer at
/// a time (the newcomer still meets all of them at once); and a run that never started is
/// started again with fresh participants, kStartAttempts in all by default.
constexpr std::chrono::milliseconds kStartStagger{250};
constexpr int kStartAttempts = 3;

/// Starts argv[0] (a path) with argv, stdout and stderr appended to nothing but `log_file`
/// (created or truncated). The child gets kParentDeathSignal as soon as the launcher dies
/// (PR_SET_PDEATHSIG, set between fork and exec; a launcher already gone before it was set
/// makes the child exit 127 instead of running orphaned). Returns the pid, or -1 when the
/// program could not be started.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::string& log_file);

}  // namespace heli::runtime
