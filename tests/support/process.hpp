#pragma once
// Child processes for the tests that run our binaries: start one (optionally with its stdout and
// stderr in a file), wait for it with a safety timeout, and list the Fast DDS files in /dev/shm
// that a cleanly exiting process must not leave. The timeouts are safety nets only (a broken
// binary fails its test instead of hanging it); no test asserts on timing.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace heli::test {

/// posix_spawn of `path` with `args`; stdout and stderr to `output` (truncated) unless empty.
/// -1 on failure.
inline pid_t spawn_process(const std::string& path, std::vector<std::string> args,
                           const std::filesystem::path& output = {}) {
  args.insert(args.begin(), path);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!output.empty()) {
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, output.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, path.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

/// The exit code (128 + N when killed by signal N). After `timeout` the process gets SIGTERM
/// and `term_grace` to leave (a launcher forwards it to its children), then SIGKILL; returns -1
/// then.
inline int wait_process(pid_t pid, std::chrono::seconds timeout,
                        std::chrono::seconds term_grace = std::chrono::seconds(0)) {
  constexpr auto kPoll = std::chrono::milliseconds(5);
  const auto end = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0) return -1;
    if (std::chrono::steady_clock::now() > end) {
      if (term_grace.count() > 0) {
        kill(pid, SIGTERM);
        std::this_thread::sleep_for(term_grace);
      }
      if (waitpid(pid, &status, WNOHANG) != pid) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
      }
      return -1;
    }
    std::this_thread::sleep_for(kPoll);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Fast DDS files in /dev/shm: port segments, their locks and semaphores, data-sharing pools.
inline std::set<std::string> dds_shm_files() {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0 ||
        name.rfind("fast_datasharing_", 0) == 0) {
      files.insert(name);
    }
  }
  return files;
}

/// The entries of `after` not in `before` (files a run left behind).
inline std::vector<std::string> new_files(const std::set<std::string>& before,
                                          const std::set<std::string>& after) {
  std::vector<std::string> out;
  for (const std::string& f : after) {
    if (before.count(f) == 0U) out.push_back(f);
  }
  return out;
}

/// What a shell command printed (stdout and stderr together) and its exit code (-1 if it did
/// not exit normally).
struct ShellResult {
  int code;
  std::string output;
};

/// Runs `command` through /bin/sh with stderr joined to stdout and waits for it.
inline ShellResult run_shell(const std::string& command) {
  ShellResult r{-1, ""};
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.output += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace heli::test
