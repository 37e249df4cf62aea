#pragma once
// heli-bench's raw baselines: a ping-pong between two processes of this host, once over plain
// UDP sockets on 127.0.0.1 and once over Fast DDS with the loop topics' QoS, both with the
// 256-byte BenchPing message. The pinger sends on a fixed plan (ping i is due at t0 + i / rate)
// so a late ping shows as lateness against its plan rather than shifting the rest (no
// coordinated omission); the echo answers each ping at once.
#include <cstdint>
#include <string>
#include <vector>

#include "heli/dds/participant.hpp"

namespace heli::bench {

/// One ping's four steady-clock stamps [ns] (same host: one clock for both processes).
struct PingRecord {
  std::uint64_t seq{0};
  std::int64_t planned_ns{0};    ///< when the plan said to send it
  std::int64_t sent_ns{0};       ///< just before send / write
  std::int64_t echo_recv_ns{0};  ///< when the echo took it (0: lost on the way out)
  std::int64_t echo_sent_ns{0};  ///< just before the echo sent the pong
  std::int64_t recv_ns{0};       ///< when the pinger took the pong (0: lost)
};

/// CPU time both processes used while the pings were sent (from the first ping's plan to the
/// last ping), to compare a service's CPU with what a bare reader + writer pair costs.
struct PingCost {
  double wall_s{0.0};        ///< [s] length of that phase
  double pinger_cpu_s{0.0};  ///< [s] user + system CPU of the pinger process (all its threads)
  double echo_cpu_s{0.0};    ///< [s] the echo's, from /proc/<pid>/stat (clock-tick resolution)
};

struct PingPlan {
  double rate_hz{1000.0};        ///< pings per second [Hz]
  std::uint64_t count{0};        ///< pings to send [-]
  double match_timeout_s{10.0};  ///< [s] wait for the echo to be reachable
};

/// Where a DDS ping-pong runs: participant profile and loop QoS profile of profiles.xml.
struct DdsSetup {
  dds::ParticipantOptions participant;
  std::string qos_profile;  ///< loop_stream (data-sharing) or loop_stream_copy
};

/// Runs the pinger over UDP against an echo process started with `echo_command` + the port
/// argument (see run_udp_echo). Returns one record per ping. Throws std::runtime_error when the
/// echo cannot be started or reached.
std::vector<PingRecord> run_udp_pinger(const std::vector<std::string>& echo_command,
                                       const PingPlan& plan, PingCost* cost = nullptr);
/// The echo side: answers pings from 127.0.0.1:`pinger_port` until told to stop or idle 10 s.
int run_udp_echo(int pinger_port);

/// Runs the pinger over DDS against an echo process started with `echo_command` (which must
/// join the same domain and profiles). Throws std::runtime_error if the echo does not match.
std::vector<PingRecord> run_dds_pinger(const std::vector<std::string>& echo_command,
                                       const DdsSetup& setup, const PingPlan& plan,
                                       PingCost* cost = nullptr);
/// The echo side: answers pings until the pinger goes away or idle 10 s.
int run_dds_echo(const DdsSetup& setup);

}  // namespace heli::bench
