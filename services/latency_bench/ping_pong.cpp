#include "ping_pong.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "bench_ping.h"
#include "bench_pingPubSubTypes.h"
#include "heli/dds/conversions.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/probe/loop_probe.hpp"

extern char** environ;

namespace heli::bench {
namespace {

using PingWriter = dds::Writer<msg::BenchPing, msg::BenchPingPubSubType>;
using PingReader = dds::Reader<msg::BenchPing, msg::BenchPingPubSubType>;

constexpr const char* kTopicPing = "heli/bench/ping";
constexpr const char* kTopicPong = "heli/bench/pong";
/// The seq that tells the echo to stop.
constexpr std::uint64_t kStopSeq = std::numeric_limits<std::uint64_t>::max();
/// How long the pinger waits for the last pongs after the last ping [s].
constexpr double kDrainS = 0.2;
/// An echo that hears nothing for this long gives up [s] (the pinger died).
constexpr double kEchoIdleS = 10.0;
/// Shortest wait [s] (WaitSet::wait needs > 0).
constexpr double kMinWaitS = 1e-5;

/// The raw datagram: the same fields and size as msg::BenchPing (256 bytes).
struct RawPing {
  std::uint64_t seq;
  std::int64_t planned_ns;
  std::int64_t sent_ns;
  std::int64_t echo_recv_ns;
  std::int64_t echo_sent_ns;
  std::uint8_t payload[216];
};
static_assert(sizeof(RawPing) == 256, "RawPing must match BenchPing's 256 bytes");

double seconds_until(std::int64_t t_ns) {
  return static_cast<double>(t_ns - dds::steady_now_ns()) * 1e-9;
}

/// CPU time [s] (utime + stime) of another process so far, from /proc/<pid>/stat; 0 if unreadable.
double process_cpu_s(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(f, line)) return 0.0;
  // Fields after the command name, which is in parentheses and may contain spaces.
  const auto close = line.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  unsigned long long utime = 0;
  unsigned long long stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {  // field 3 is the state
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

/// Measures both processes' CPU over the ping phase: start() before the first ping, stop() after
/// the last one.
class CostMeter {
 public:
  CostMeter(PingCost* out, pid_t echo) : out_(out), echo_(echo) {}
  void start() {
    t0_ns_ = dds::steady_now_ns();
    own0_ = probe::snapshot(t0_ns_).cpu_s;
    echo0_ = process_cpu_s(echo_);
  }
  void stop() {
    if (out_ == nullptr) return;
    const std::int64_t now_ns = dds::steady_now_ns();
    out_->wall_s = static_cast<double>(now_ns - t0_ns_) * 1e-9;
    out_->pinger_cpu_s = probe::snapshot(now_ns).cpu_s - own0_;
    out_->echo_cpu_s = process_cpu_s(echo_) - echo0_;
  }

 private:
  PingCost* out_;
  pid_t echo_;
  std::int64_t t0_ns_{0};
  double own0_{0.0};
  double echo0_{0.0};
};

pid_t spawn_echo(std::vector<std::string> argv_s) {
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv_s.front().c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start the echo process " + argv_s.front());
  }
  return pid;
}

/// Reaps the echo; SIGTERM then SIGKILL if it does not leave on its own within a few seconds.
void reap_echo(pid_t pid) {
  for (int i = 0; i < 300; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGTERM);
  for (int i = 0; i < 300; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

/// Stores a pong into its record (ignores unknown or repeated seqs).
void record_pong(std::vector<PingRecord>& out, std::uint64_t seq, std::int64_t echo_recv_ns,
                 std::int64_t echo_sent_ns, std::int64_t recv_ns) {
  if (seq == 0 || seq > out.size()) return;
  PingRecord& r = out[seq - 1];
  if (r.recv_ns != 0) return;
  r.echo_recv_ns = echo_recv_ns;
  r.echo_sent_ns = echo_sent_ns;
  r.recv_ns = recv_ns;
}

class UdpSocket {
 public:
  UdpSocket() : fd_(socket(AF_INET, SOCK_DGRAM, 0)) {
    if (fd_ < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  }
  ~UdpSocket() { close(fd_); }
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Binds to 127.0.0.1:port (0: any free port); returns the bound port.
  int bind_loopback(int port) {
    sockaddr_in a = loopback(port);
    if (bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      throw std::runtime_error(std::string("UDP bind 127.0.0.1: ") + std::strerror(errno));
    }
    socklen_t len = sizeof a;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    return ntohs(a.sin_port);
  }
  void send_to(const RawPing& p, const sockaddr_in& to) const {
    sendto(fd_, &p, sizeof p, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
  /// Waits up to timeout_s for a datagram; true with `p` and the sender filled.
  bool receive(RawPing& p, sockaddr_in& from, double timeout_s) const {
    pollfd pfd{fd_, POLLIN, 0};
    // ppoll: nanosecond timeout (poll's whole milliseconds would hold a pong back up to 1 ms).
    const double t = timeout_s > 0.0 ? timeout_s : 0.0;
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(t);
    ts.tv_nsec = static_cast<long>((t - static_cast<double>(ts.tv_sec)) * 1e9);
    if (ppoll(&pfd, 1, &ts, nullptr) <= 0) return false;
    socklen_t len = sizeof from;
    const ssize_t n = recvfrom(fd_, &p, sizeof p, 0, reinterpret_cast<sockaddr*>(&from), &len);
    return n == static_cast<ssize_t>(sizeof p);
  }
  static sockaddr_in loopback(int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
  }

 private:
  int fd_;
};

}  // namespace

std::vector<PingRecord> run_udp_pinger(const std::vector<std::string>& echo_command,
                                       const PingPlan& plan, PingCost* cost) {
  UdpSocket sock;
  const int port = sock.bind_loopback(0);
  std::vector<std::string> cmd = echo_command;
  cmd.push_back(std::to_string(port));
  const pid_t echo = spawn_echo(cmd);
  // The echo says hello (seq 0) until it hears back: then both addresses are known.
  RawPing p{};
  sockaddr_in echo_addr{};
  const std::int64_t give_up =
      dds::steady_now_ns() + static_cast<std::int64_t>(plan.match_timeout_s * 1e9);
  bool hello = false;
  while (!hello && dds::steady_now_ns() < give_up) {
    hello = sock.receive(p, echo_addr, 0.1) && p.seq == 0;
  }
  if (!hello) {
    reap_echo(echo);
    throw std::runtime_error("UDP echo did not say hello on 127.0.0.1");
  }
  std::vector<PingRecord> out(plan.count);
  const auto period_ns = static_cast<std::int64_t>(1e9 / plan.rate_hz);
  const std::int64_t t0 = dds::steady_now_ns() + period_ns;
  sockaddr_in from{};
  CostMeter meter(cost, echo);
  meter.start();
  for (std::uint64_t i = 0; i < plan.count; ++i) {
    const std::int64_t planned = t0 + static_cast<std::int64_t>(i) * period_ns;
    // Take pongs while waiting for the ping's planned time.
    for (double w = seconds_until(planned); w > 0.0; w = seconds_until(planned)) {
      if (sock.receive(p, from, w)) {
        record_pong(out, p.seq, p.echo_recv_ns, p.echo_sent_ns, dds::steady_now_ns());
      }
    }
    PingRecord& r = out[i];
    r.seq = i + 1;
    r.planned_ns = planned;
    RawPing ping{};
    ping.seq = r.seq;
    ping.planned_ns = planned;
    r.sent_ns = ping.sent_ns = dds::steady_now_ns();
    sock.send_to(ping, echo_addr);
  }
  meter.stop();
  const std::int64_t drain_end = dds::steady_now_ns() + static_cast<std::int64_t>(kDrainS * 1e9);
  for (double w = seconds_until(drain_end); w > 0.0; w = seconds_until(drain_end)) {
    if (sock.receive(p, from, w)) {
      record_pong(out, p.seq, p.echo_recv_ns, p.echo_sent_ns, dds::steady_now_ns());
    }
  }
  RawPing stop{};
  stop.seq = kStopSeq;
  for (int i = 0; i < 5; ++i) sock.send_to(stop, echo_addr);
  reap_echo(echo);
  return out;
}

int run_udp_echo(int pinger_port) {
  UdpSocket sock;
  sock.bind_loopback(0);
  const sockaddr_in pinger = UdpSocket::loopback(pinger_port);
  RawPing p{};
  sockaddr_in from{};
  bool heard = false;
  std::int64_t last_heard = dds::steady_now_ns();
  while (seconds_until(last_heard) > -kEchoIdleS) {
    if (!heard) {
      RawPing hello{};
      sock.send_to(hello, pinger);
    }
    if (!sock.receive(p, from, heard ? 1.0 : 0.05)) continue;
    const std::int64_t now = dds::steady_now_ns();
    if (p.seq == kStopSeq) return 0;
    heard = true;
    last_heard = now;
    p.echo_recv_ns = now;
    p.echo_sent_ns = dds::steady_now_ns();
    sock.send_to(p, pinger);
  }
  return 1;  // the pinger went silent without a stop
}

std::vector<PingRecord> run_dds_pinger(const std::vector<std::string>& echo_command,
                                       const DdsSetup& setup, const PingPlan& plan,
                                       PingCost* cost) {
  std::vector<PingRecord> out(plan.count);
  pid_t echo = -1;
  {
    dds::Participant part(setup.participant);
    PingWriter writer(part, kTopicPing, setup.qos_profile);
    PingReader reader(part, kTopicPong, setup.qos_profile);
    dds::WaitSet ws;
    ws.attach(reader);
    echo = spawn_echo(echo_command);
    const std::int64_t give_up =
        dds::steady_now_ns() + static_cast<std::int64_t>(plan.match_timeout_s * 1e9);
    while (!(writer.matched() > 0 && reader.matched() > 0) && dds::steady_now_ns() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!(writer.matched() > 0 && reader.matched() > 0)) {
      kill(echo, SIGTERM);
      reap_echo(echo);
      throw std::runtime_error("DDS echo did not match on profile " + setup.participant.profile +
                               " / " + setup.qos_profile);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // both sides' matching settles
    msg::BenchPing ping{};
    msg::BenchPing pong{};
    auto take_pongs = [&] {
      while (reader.take_next(pong)) {
        record_pong(out, pong.seq(), pong.echo_recv_ns(), pong.echo_sent_ns(),
                    dds::steady_now_ns());
      }
    };
    const auto period_ns = static_cast<std::int64_t>(1e9 / plan.rate_hz);
    const std::int64_t t0 = dds::steady_now_ns() + period_ns;
    CostMeter meter(cost, echo);
    meter.start();
    for (std::uint64_t i = 0; i < plan.count; ++i) {
      const std::int64_t planned = t0 + static_cast<std::int64_t>(i) * period_ns;
      for (double w = seconds_until(planned); w > 0.0; w = seconds_until(planned)) {
        ws.wait(std::max(w, kMinWaitS));
        take_pongs();
      }
      PingRecord& r = out[i];
      r.seq = i + 1;
      r.planned_ns = planned;
      ping.seq(r.seq);
      ping.planned_ns(planned);
      r.sent_ns = dds::steady_now_ns();
      ping.sent_ns(r.sent_ns);
      writer.write(ping);
    }
    meter.stop();
    const std::int64_t drain_end = dds::steady_now_ns() + static_cast<std::int64_t>(kDrainS * 1e9);
    for (double w = seconds_until(drain_end); w > 0.0; w = seconds_until(drain_end)) {
      ws.wait(std::max(w, kMinWaitS));
      take_pongs();
    }
  }  // the participant goes: the echo sees its reader unmatch and leaves
  reap_echo(echo);
  return out;
}

int run_dds_echo(const DdsSetup& setup) {
  dds::Participant part(setup.participant);
  PingReader reader(part, kTopicPing, setup.qos_profile);
  PingWriter writer(part, kTopicPong, setup.qos_profile);
  dds::WaitSet ws;
  ws.attach(reader);
  msg::BenchPing p{};
  bool matched_once = false;
  std::int64_t last_heard = dds::steady_now_ns();
  while (seconds_until(last_heard) > -kEchoIdleS) {
    ws.wait(0.1);
    while (reader.take_next(p)) {
      const std::int64_t now = dds::steady_now_ns();
      last_heard = now;
      p.echo_recv_ns(now);
      p.echo_sent_ns(dds::steady_now_ns());
      writer.write(p);
    }
    if (reader.matched() > 0) matched_once = true;
    if (matched_once && reader.matched() == 0) return 0;  // the pinger left
  }
  return 1;
}

}  // namespace heli::bench
