#include "launch_app.hpp"

#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "heli/probe/loop_probe.hpp"
#include "heli/report/out_dir.hpp"
#include "heli/report/results_table.hpp"
#include "heli/runtime/logging.hpp"
#include "heli/runtime/process.hpp"
#include "heli/runtime/security_material.hpp"
#include "progress.hpp"
#include "run_progress.hpp"

namespace heli::launch {
namespace {

using Clock = std::chrono::steady_clock;

/// Poll period of the child watch: exit codes need no faster reaction.
constexpr auto kPollPeriod = std::chrono::milliseconds(20);
/// The live line: redrawn this often on a terminal, logged this often otherwise [s].
constexpr double kLiveRedrawS = 0.25;
constexpr double kLiveLogS = 5.0;
constexpr int kSignalExitBase = 128;  // shell convention: killed by signal N -> 128 + N
// The supervisor last: its code is the run's verdict, checked first at the end.
constexpr const char* kServices[] = {"plant", "sensors", "controller", "supervisor"};
/// How often the /dev/shm files each service holds are noted [s]: its Fast DDS segments, port
/// files and data-sharing pools all exist within the first second of a run.
constexpr double kShmNotePeriodS = 1.0;
constexpr const char* kShmDir = "/dev/shm/";
/// Fast DDS SHM port files: fastrtps_port<N>, with fastrtps_port<N>_el / _sl and the semaphore
/// sem.fastrtps_port<N>_mutex.
constexpr const char* kPortFilePrefix = "fastrtps_port";

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
}

/// Exit codes after which a service's log must hold the reason (bad input, a service that did
/// not start, results not written); after 3 or 5 it usually does (the FAILSAFE line).
constexpr int kExplainedCodes[] = {runtime::kExitConfig, runtime::kExitRuntime,
                                   runtime::kExitOutput};
/// [bytes] read from the end of a service's log to find its last error line.
constexpr std::streamoff kLogTailBytes = 64 * 1024;

struct Child {
  std::string name;
  pid_t pid{-1};
  bool running{false};
  int exit_code{0};
  std::string log_file;               ///< its stdout and stderr
  std::set<std::string> shm_files{};  ///< /dev/shm names it had mapped or open
};

/// Adds the /dev/shm names process `pid` has mapped or open to `into`.
void note_shm_files(pid_t pid, std::set<std::string>& into) {
  const std::filesystem::path proc = "/proc/" + std::to_string(pid);
  std::ifstream maps(proc / "maps");
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find(kShmDir);
    if (at != std::string::npos) into.insert(line.substr(at + std::string(kShmDir).size()));
  }
  std::error_code ec;
  for (const auto& fd : std::filesystem::directory_iterator(proc / "fd", ec)) {
    std::error_code link_ec;
    const std::string target = std::filesystem::read_symlink(fd.path(), link_ec).string();
    if (!link_ec && target.rfind(kShmDir, 0) == 0) into.insert(target.substr(std::strlen(kShmDir)));
  }
}

/// The /dev/shm names some live process has mapped or open.
std::set<std::string> held_shm_files() {
  std::set<std::string> held;
  std::error_code ec;
  for (const auto& proc : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = proc.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    note_shm_files(static_cast<pid_t>(std::stol(name)), held);
  }
  return held;
}

/// A service killed by a signal, or one that stopped after a lost Fast DDS thread (it must not
/// delete its entities, dds/thread_fault.hpp), leaves its Fast DDS files behind (segments, port
/// files, their semaphores, data-sharing pools: docs/fastdds-notes.md §6); so does a
/// clean peer whose port a killed one still referenced. Once every service has ended, the files
/// any of them held and no live process holds are removed: by name, so that nothing of another
/// run on this machine is touched (a file another process maps is held).
void remove_left_files(const std::vector<Child>& children, spdlog::logger& log) {
  std::set<std::string> files;
  for (const Child& c : children) files.insert(c.shm_files.begin(), c.shm_files.end());
  if (files.empty()) return;
  const std::set<std::string> held = held_shm_files();
  std::size_t removed = 0;
  const auto remove = [&removed](const std::string& f) {
    std::error_code ec;
    if (std::filesystem::remove(kShmDir + f, ec)) ++removed;
  };
  for (const std::string& f : files) {
    // Still mapped by a live process (another run on the domain, a tool): its own to close.
    if (held.count(f) != 0U) continue;
    remove(f);
    // A port's semaphore is opened only while the port is used, so it is never seen held: it
    // goes with its port, once no process maps the port. Removed while another process still
    // maps the port, it would keep that process from removing the port when it closes.
    const std::size_t prefix = std::strlen(kPortFilePrefix);
    if (f.rfind(kPortFilePrefix, 0) == 0 && f.find('_', prefix) == std::string::npos) {
      remove("sem." + f + "_mutex");
    }
  }
  if (removed > 0) log.info("removed {} /dev/shm file(s) the services left behind", removed);
}

std::string default_bin_dir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

/// Reaps `c` if it has exited; true when it is (now) not running.
bool reap(Child& c, spdlog::logger& log) {
  if (!c.running) return true;
  int status = 0;
  const pid_t r = waitpid(c.pid, &status, WNOHANG);
  if (r != c.pid) return false;
  c.running = false;
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : kSignalExitBase + WTERMSIG(status);
  if (c.exit_code == 0) {
    log.info("{} exited with code 0", c.name);
  } else if (const std::string why =
                 c.exit_code < kSignalExitBase ? last_error_line(c.log_file) : std::string();
             !why.empty()) {
    // The reason (file, field, value; the failsafe and its cause) is in the service's log only:
    // bring it to the terminal.
    log.error("{} exited with code {}: {}", c.name, c.exit_code, why);
  } else if (std::find(std::begin(kExplainedCodes), std::end(kExplainedCodes), c.exit_code) !=
             std::end(kExplainedCodes)) {
    log.error("{} exited with code {}: (nothing in {})", c.name, c.exit_code, c.log_file);
  } else {
    log.warn("{} exited with code {}", c.name, c.exit_code);
  }
  return true;
}

void signal_all(std::vector<Child>& children, int sig) {
  for (Child& c : children) {
    if (c.running) kill(c.pid, sig);
  }
}

}  // namespace

std::string last_error_line(const std::string& log_file) {
  std::ifstream in(log_file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(size > kLogTailBytes ? size - kLogTailBytes : 0);
  std::string line, last_error, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last = line;
    if (line.find("[error]") != std::string::npos || line.find("[critical]") != std::string::npos) {
      last_error = line;
    }
  }
  return last_error.empty() ? last : last_error;
}

std::string plant_executable(const std::string& plant, const std::string& bin_dir) {
  const std::filesystem::path exe = plant.find('/') != std::string::npos
                                        ? std::filesystem::path(plant)
                                        : std::filesystem::path(bin_dir) / plant;
  std::error_code ec;
  if (plant.empty() || !std::filesystem::is_regular_file(exe, ec) ||
      access(exe.c_str(), X_OK) != 0) {
    throw std::invalid_argument("--plant: got '" + plant + "' (" + exe.string() +
                                "), accepted: an executable serving the plant contract, e.g. "
                                "heli-plant or heli-plant-linear in " +
                                bin_dir + ", or a path");
  }
  return exe.string();
}

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// True when the supervisor gave up before mode = run (exit 2) and nobody asked the run to
/// stop: nothing has flown yet. `supervisor_log` is the text of its supervisor.log.
bool never_flew(const std::vector<Child>& children, const std::string& supervisor_log) {
  const Child& supervisor = children.back();
  if (g_stop_signal != 0 || supervisor.pid < 0 || supervisor.exit_code != runtime::kExitRuntime) {
    return false;
  }
  return supervisor_log.find("mode -> run") == std::string::npos;
}

/// True when a run that never flew shows the lost pair of the Fast DDS 2.9.1 race and nothing
/// else: the supervisor waited in vain for a heartbeat, an arm acknowledgement or a match (its
/// three start-up timeouts), saw no second writer, and every other service ended as one told
/// to stop does (0, lost supervisor, or our SIGTERM / SIGKILL). A service that refused its input,
/// failed safe, crashed or could not create its participant would meet the same cause again.
bool worth_another_start(const std::vector<Child>& children, const std::string& supervisor_log) {
  if (!never_flew(children, supervisor_log)) return false;
  for (const Child& c : children) {
    if (&c == &children.back()) continue;
    const bool stopped = c.exit_code == 0 || c.exit_code == runtime::kExitSupervisorLost ||
                         c.exit_code == kSignalExitBase + SIGTERM ||
                         c.exit_code == kSignalExitBase + SIGKILL;
    if (!stopped) return false;
  }
  const std::string& log = supervisor_log;
  const bool timed_out = log.find("start-up timeout after") != std::string::npos ||
                         log.find("not acknowledged after") != std::string::npos ||
                         log.find("not matched after") != std::string::npos;
  return timed_out && log.find("second writer") == std::string::npos;
}

/// Keeps what a start that never flew wrote (`names` in `out`: the services' logs and probes,
/// the supervisor's files) as attempt-N.<name>, so that the next start does not overwrite a
/// report in them.
void keep_attempt(const std::filesystem::path& out, int n, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(out / name, ec)) continue;
    std::filesystem::rename(out / name, out / ("attempt-" + std::to_string(n) + "." + name), ec);
  }
}

/// True if a running child has exited and is waiting to be reaped (not reaped here).
bool child_exited(const std::vector<Child>& children) {
  for (const Child& c : children) {
    if (!c.running) continue;
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(c.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
        info.si_pid != 0) {
      return true;
    }
  }
  return false;
}

/// The terminal's width in columns (80 if it does not say).
std::size_t terminal_columns() {
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

/// The run's live line (RunProgress): redrawn in place on a terminal, a log line every
/// kLiveLogS otherwise; cleared before anything else is printed on the terminal.
class LiveLine {
 public:
  LiveLine(const std::filesystem::path& out, double duration_s, bool enabled)
      : progress_((out / "heartbeats.csv").string(), duration_s),
        enabled_(enabled),
        terminal_(tools::stderr_is_terminal()) {}

  void update(spdlog::logger& log) {
    if (!enabled_) return;
    const auto now = Clock::now();
    const double period = terminal_ ? kLiveRedrawS : kLiveLogS;
    if (now - last_ < std::chrono::duration<double>(period)) return;
    last_ = now;
    progress_.read_new();
    const std::string line = progress_.line();
    if (line.empty()) return;
    if (!terminal_) {
      log.info("progress: {}", line);
      return;
    }
    const std::size_t width = terminal_columns() - 1;
    std::fprintf(stderr, "\r\033[K%s", line.substr(0, width).c_str());
    std::fflush(stderr);
    drawn_ = true;
  }

  void clear() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
  }

 private:
  RunProgress progress_;
  bool enabled_;
  bool terminal_;
  bool drawn_{false};
  Clock::time_point last_{};
};

/// Starts the four services with `common` and waits until every one has ended (lingering ones
/// get SIGTERM, then SIGKILL). Returns them with their exit codes; a service that could not be
/// started leaves the rest stopped and its own pid -1.
std::vector<Child> fly_once(const LaunchOptions& o, const std::vector<std::string>& common,
                            const std::string& plant_exe, const std::string& bin, double duration_s,
                            spdlog::logger& log) {
  const std::filesystem::path out(o.common.out_dir);
  // The live line reads heartbeats.csv from its start: one left by an earlier attempt (or an
  // earlier run into this folder) would show that run's states until the supervisor rewrites it.
  std::error_code stale;
  std::filesystem::remove(out / "heartbeats.csv", stale);
  std::vector<Child> children;
  for (const char* s : kServices) children.push_back(Child{s, -1, false, 0, ""});
  for (Child& c : children) {
    const std::string exe =
        c.name == "plant" ? plant_exe : (std::filesystem::path(bin) / ("heli-" + c.name)).string();
    std::vector<std::string> args = common;
    // Every service's loop probe (latency channels, CPU, RSS, allocations) next to its log.
    args.insert(args.end(), {"--stats", (out / (c.name + ".stats.json")).string()});
    if (c.name == "supervisor") {
      args.insert(args.end(), {"--out", out.string(), "--startup-timeout",
                               std::to_string(o.startup_timeout_s)});
      if (o.no_plots) args.emplace_back("--no-plots");
    }
    // The supervisor writes OUT/supervisor.log itself; two writers on one file garble it, so
    // its console (the same lines, plus anything printed before its log exists) goes aside.
    c.log_file =
        (out / (c.name == "supervisor" ? "supervisor.console.log" : c.name + ".log")).string();
    args.insert(args.begin(), exe);
    c.pid = runtime::spawn_logged(args, c.log_file);
    if (c.pid < 0) {
      log.error("could not start {}", exe);
      signal_all(children, SIGTERM);
      for (Child& r : children) {
        if (r.running) waitpid(r.pid, nullptr, 0);
      }
      return children;
    }
    c.running = true;
    log.info("started {} (pid {}, {}), log {}", c.name, c.pid, exe, c.log_file);
    // One participant joins at a time: those already up authenticate it before the next
    // appears, so none of them meets two newcomers at once (the Fast DDS 2.9.1 race, see
    // run_launch); the newcomer's own handshakes with them all are left to the retry.
    if (&c != &children.back()) std::this_thread::sleep_for(runtime::kStartStagger);
  }
  Child& supervisor = children.back();
  bool forwarded = false;
  std::optional<Clock::time_point> linger_start, term_sent;
  Clock::time_point shm_noted{};
  LiveLine live(out, duration_s,
                runtime::parse_log_level(o.common.log_level) <= spdlog::level::info);
  while (true) {
    if (supervisor.running && !forwarded) live.update(log);
    if (!supervisor.running || forwarded || child_exited(children)) live.clear();
    if (Clock::now() - shm_noted > std::chrono::duration<double>(kShmNotePeriodS)) {
      for (Child& c : children) {
        if (c.running) note_shm_files(c.pid, c.shm_files);
      }
      shm_noted = Clock::now();
    }
    bool all_done = true;
    for (Child& c : children) all_done = reap(c, log) && all_done;
    if (all_done) break;
    if (g_stop_signal != 0 && !forwarded) {
      live.clear();
      log.warn("signal {} received: stopping every service", static_cast<int>(g_stop_signal));
      signal_all(children, SIGTERM);
      forwarded = true;
    }
    if (!supervisor.running && !linger_start) {
      linger_start = Clock::now();
      // A run that never started: a service that missed the stop (its pair with the
      // supervisor never formed) need not linger before the next attempt.
      if (never_flew(children, slurp(out / "supervisor.log"))) {
        signal_all(children, SIGTERM);
        term_sent = linger_start;
      }
    }
    const auto now = Clock::now();
    if (linger_start && !term_sent &&
        now - *linger_start > std::chrono::duration<double>(kLingerS)) {
      log.warn("services still running {:.0f} s after the supervisor: SIGTERM", kLingerS);
      signal_all(children, SIGTERM);
      term_sent = now;
    }
    if (term_sent && now - *term_sent > std::chrono::duration<double>(kTermGraceS)) {
      log.error("services still running {:.0f} s after SIGTERM: SIGKILL", kTermGraceS);
      signal_all(children, SIGKILL);
      term_sent = now + std::chrono::hours(1);  // once
    }
    std::this_thread::sleep_for(kPollPeriod);
  }
  remove_left_files(children, log);
  return children;
}

}  // namespace

int run_launch(const LaunchOptions& o) {
  const std::filesystem::path out(o.common.out_dir);
  std::shared_ptr<spdlog::logger> log;
  std::vector<std::string> attempt_files;  ///< what one start writes, kept if it never flew
  try {
    // Everything a run of ours writes here; an earlier run's copies go before this one starts.
    attempt_files = report::run_result_files();
    attempt_files.insert(attempt_files.end(), {"supervisor.log", "supervisor.console.log"});
    for (const char* s : kServices) {
      const std::string stats = std::string(s) + ".stats.json";
      attempt_files.insert(attempt_files.end(),
                           {std::string(s) + ".log", stats, probe::samples_csv_path(stats)});
    }
    std::vector<std::string> owned = attempt_files;
    owned.insert(owned.end(), {"launch.log", "attempt-*"});
    report::prepare_out_dir(out.string(), owned);
    log = runtime::make_logger("heli-launch", o.common.log_level, (out / "launch.log").string());
  } catch (const std::exception& e) {  // OutputError, or spdlog's when launch.log cannot open
    std::fprintf(stderr, "heli-launch: --out: %s\n", e.what());
    return runtime::kExitOutput;
  }
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  if (o.common.security_level == dds::SecurityLevel::kOff) {
    log->warn("{}", runtime::security_off_warning());
  }
  try {
    if (runtime::ensure_security_material(o.common.security_level, o.common.security_dir)) {
      log->info("DDS-Security material made in {}", o.common.security_dir);
    }
  } catch (const std::runtime_error& e) {
    log->error("{}", e.what());
    return runtime::kExitRuntime;
  }
  log->info("run id {} (DDS partition {}), domain {}, profile {}, DDS-Security {} ({})",
            o.common.run_id, runtime::run_partition(o.common.run_id), o.common.domain_id,
            o.common.profile, dds::to_string(o.common.security_level), o.common.security_dir);
  const std::string bin = o.bin_dir.empty() ? default_bin_dir() : o.bin_dir;
  std::string plant_exe;
  double duration_s = 0.0;
  try {
    plant_exe = plant_executable(o.plant, bin);
    // Every service would refuse a bad scenario with the same message, each in its own log:
    // said once here, on the terminal, before any process starts.
    duration_s = runtime::load_inputs(o.common).scenario.duration_s;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return runtime::kExitConfig;
  }
  runtime::ServiceOptions attempt = o.common;
  std::vector<Child> children;
  for (int n = 1; n <= o.start_attempts; ++n) {
    children = fly_once(o, runtime::common_args(attempt), plant_exe, bin, duration_s, *log);
    if (children.back().pid < 0) return runtime::kExitRuntime;
    if (n == o.start_attempts || !worth_another_start(children, slurp(out / "supervisor.log"))) {
      break;
    }
    // Fast DDS 2.9.1 can lose one participant pair's security handshake or discovery when
    // several participants authenticate at once (a data race in its SecurityManager, fixed in
    // 2.9.2: "Replaced SecurityManager temporary ProxyDatas with ProxyPools"); the supervisor
    // then names the service that never armed. Fresh participants do not inherit the loss.
    if (!o.common.run_id_given) attempt.run_id = runtime::random_run_id();
    keep_attempt(out, n, attempt_files);
    log->warn(
        "the run did not start (supervisor exit 2, before mode = run: see "
        "attempt-{}.supervisor.log); starting all four services again (attempt {} of {}, run id "
        "{})",
        n, n + 1, o.start_attempts, attempt.run_id);
  }
  int code = children.back().exit_code;  // the supervisor's: the run's verdict
  for (const Child& c : children) {
    if (code == 0 && c.exit_code != 0) code = c.exit_code;
  }
  // Only what is there: a run that failed before recording has no summary.json to point to.
  // A run that never reached mode = run has only the empty files the supervisor opened at start.
  const std::string results =
      never_flew(children, slurp(out / "supervisor.log"))
          ? std::string()
          : report::existing_files(out.string(), report::run_result_files());
  if (results.empty()) {
    log->warn(
        "no results in {}/ (no summary.json, no timeseries.csv); the services' logs are "
        "there (<service>.log); exit code {}",
        out.string(), code);
  } else {
    log->info("results in {}/ ({}, <service>.log); exit code {}", out.string(), results, code);
    if (runtime::parse_log_level(o.common.log_level) <= spdlog::level::info) {
      std::printf("\n%s", report::results_table_of(out.string()).c_str());
    }
  }
  return code;
}

}  // namespace heli::launch
