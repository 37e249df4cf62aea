#pragma once
// heli-bench's system part: the distributed run itself (heli-launch: plant, sensors, controller,
// supervisor as four processes) per transport, rate and clock mode, each service's loop probe
// (--stats) collected into one entry with the figures of the baselines' kind and their ratios to
// the Fast DDS ping-pong of the same transport and rate measured in the same heli-bench run.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace heli::bench {

/// One distributed run of the matrix.
struct SystemRun {
  std::string name;         ///< run name, also its folder under OUT/system/
  std::string transport;    ///< baseline transport name it is compared with
  std::string label;        ///< for people
  std::string profile;      ///< participant profile (shm, udp_loopback)
  std::string loop_qos;     ///< loop_stream or loop_stream_copy
  std::string security;     ///< heli-launch --security: off, auth, sign, encrypt
  std::string mode;         ///< realtime or lockstep
  double rate_hz{1000.0};   ///< plant (= loop) rate [Hz]
  std::string scenario;     ///< scenario file
  double duration_s{10.0};  ///< simulated duration [s]
};

struct SystemSetup {
  std::string launch_exe;     ///< heli-launch
  std::string profiles_file;  ///< Fast DDS XML profiles
  std::string security_dir;   ///< heli-launch --security-dir
  int domain{42};
  std::string out_dir;  ///< heli-bench's OUT; the run goes to OUT/system/<name>
  int rt_priority{0};   ///< heli-launch --rt-priority (0: normal scheduler)
};

/// Runs `run` with heli-launch and returns its bench.json entry ("system" array):
/// run settings, "exit_code", "hops", "end_to_end", "loop", "cost", "counters",
/// "deadline_missed", "samples_csv". Throws std::runtime_error when heli-launch cannot start
/// or a service wrote no stats file (the message names it).
nlohmann::json run_system(const SystemRun& run, const SystemSetup& setup);

/// Adds "ratios" to every system entry: each hop's p50 and p99 over the one-way ping p50 and
/// p99 of the baseline with the same transport and rate (when that baseline was measured).
void add_ratios(nlohmann::json& system, const nlohmann::json& baselines);

/// The targets checked against the measured figures: one entry per target with the
/// figure, the limit, the run it comes from and pass / fail / not measured.
nlohmann::json check_targets(const nlohmann::json& system);

}  // namespace heli::bench
