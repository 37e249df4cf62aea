#pragma once
// Child processes of the launchers (heli-launch, heli-bench): posix_spawn with the child's
// stdout and stderr in one log file.
#include <sys/types.h>

#include <string>
#include <vector>

namespace heli::runtime {

/// Starts argv[0] (a path) with argv, stdout and stderr appended to nothing but `log_file`
/// (created or truncated). Returns the pid, or -1 when the program could not be started.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::string& log_file);

}  // namespace heli::runtime
