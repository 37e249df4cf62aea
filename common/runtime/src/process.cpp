#include "heli/runtime/process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

extern char** environ;

namespace heli::runtime {
namespace {
// exec failed or the launcher was already gone: the shell's "command not found" code.
constexpr int kChildFailed = 127;
}  // namespace

static_assert(kParentDeathSignal == SIGTERM, "kParentDeathSignal documents SIGTERM");

pid_t spawn_logged(const std::vector<std::string>& argv, const std::string& log_file) {
  if (argv.empty()) return -1;
  // Everything the child needs is built before fork: between fork and exec only
  // async-signal-safe calls are allowed.
  std::vector<std::string> argv_s = argv;
  std::vector<char*> cargv;
  for (std::string& a : argv_s) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const pid_t parent = getpid();
  int ready[2];
  if (pipe2(ready, O_CLOEXEC) != 0) return -1;
  const pid_t pid = fork();
  if (pid < 0) {
    close(ready[0]);
    close(ready[1]);
    return -1;
  }
  if (pid == 0) {
    // posix_spawn has no hook for this: the death signal must be set in the child itself. The
    // parent may have died between fork() and prctl(): then nobody would ever signal us.
    if (prctl(PR_SET_PDEATHSIG, kParentDeathSignal) != 0 || getppid() != parent) {
      _exit(kChildFailed);
    }
    const int fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) _exit(kChildFailed);
    if (fd != STDOUT_FILENO && fd != STDERR_FILENO) close(fd);
    execve(cargv.front(), cargv.data(), environ);
    const char failed = 1;
    (void)!write(ready[1], &failed, 1);  // tells the parent that exec failed
    _exit(kChildFailed);
  }
  close(ready[1]);
  char failed = 0;
  // EOF (0 bytes) when exec succeeded (close-on-exec), one byte when it failed.
  ssize_t n = 0;
  do {
    n = read(ready[0], &failed, 1);
  } while (n < 0 && errno == EINTR);
  close(ready[0]);
  if (n != 1) return pid;
  waitpid(pid, nullptr, 0);  // the child has exited: reap it
  return -1;
}

}  // namespace heli::runtime
