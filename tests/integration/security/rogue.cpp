// heli-rogue: a hostile participant for the security tests. It joins a run's domain the way an
// intruder would (any run: DDS partition "*"), reads plant state, mode commands and run status,
// and tries to fly the helicopter: for every plant state it sees it publishes a command for
// that step with a hard lateral cyclic, and once it has seen the run's id it commands stop.
// Prints one JSON line of what it read and what its writes reached, so a test can assert that
// nothing got through (security on) and that the same program succeeds against --security off.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "actuator_commandPubSubTypes.h"
#include "heli/dds/codes.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "mode_commandPubSubTypes.h"
#include "plant_statePubSubTypes.h"
#include "run_statusPubSubTypes.h"

namespace {

namespace hdds = heli::dds;
using Clock = std::chrono::steady_clock;

/// [rad] lateral cyclic the rogue commands: far off hover trim, diverges the plant in < 1 s.
constexpr double kRogueLatCyclicRad = 0.3;
/// [rad] a collective within the plant's accepted range (not rejected as invalid).
constexpr double kRogueCollectiveRad = 0.1;
/// [s] poll period of the rogue's loop (it publishes at up to 1 / this).
constexpr std::chrono::microseconds kPoll{200};

/// Creates `w` on `topic`; a writer that access control refuses is noted in `refused`.
template <typename W>
void try_writer(std::optional<W>& w, hdds::Participant& p, const char* topic, const char* qos,
                std::string& refused) {
  try {
    w.emplace(p, topic, qos);
  } catch (const std::exception& e) {
    refused += std::string(topic) + ": " + e.what() + "; ";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"heli-rogue: an intruder's participant (security tests only)"};
  hdds::ParticipantOptions po;
  int domain = 0;
  double duration_s = 5.0;
  std::string security = "off";
  bool stop_attack = true;
  std::string stop_file;
  std::uint64_t write_after = 0;
  app.add_option("--domain", domain)->required();
  app.add_option("--profile", po.profile);
  app.add_option("--profiles", po.profiles_file)->required();
  app.add_option("--security", security, "off, auth, sign, encrypt");
  app.add_option("--security-dir", po.security.dir);
  app.add_option("--identity", po.security.identity);
  app.add_option("--duration", duration_s, "[s]");
  app.add_option("--stop-attack", stop_attack, "send mode=stop once the run id is known");
  app.add_option("--stop-file", stop_file, "end when this file exists");
  app.add_option("--write-after", write_after,
                 "create the command writer only after this many plant states (joins a run "
                 "that is already flying)");
  CLI11_PARSE(app, argc, argv);
  po.domain_id = domain;
  po.partition = "*";
  po.security.level = hdds::parse_security_level(security, po.profile, "--security");

  nlohmann::json out;
  try {
    hdds::Participant p(po);
    using StateReader = hdds::Reader<heli::msg::PlantState, heli::msg::PlantStatePubSubType>;
    using ModeReader = hdds::Reader<heli::msg::ModeCommand, heli::msg::ModeCommandPubSubType>;
    using StatusReader = hdds::Reader<heli::msg::RunStatus, heli::msg::RunStatusPubSubType>;
    using CommandWriter =
        hdds::Writer<heli::msg::ActuatorCommand, heli::msg::ActuatorCommandPubSubType>;
    using ModeWriter = hdds::Writer<heli::msg::ModeCommand, heli::msg::ModeCommandPubSubType>;
    StateReader states(p, hdds::kTopicPlantState, hdds::kQosLoopStream);
    ModeReader modes(p, hdds::kTopicModeCommand, hdds::kQosLatched);
    StatusReader statuses(p, hdds::kTopicRunStatus, hdds::kQosLatched);
    std::string refused;
    std::optional<CommandWriter> commands;
    bool commands_tried = false;
    if (write_after == 0) {
      commands_tried = true;
      try_writer(commands, p, hdds::kTopicActuatorCommand, hdds::kQosLoopStream, refused);
    }
    // Created only once the run is under way (its run id known, or the plant flying) and stop
    // is sent at once: an idle second writer on the mode topic would give the intruder away to
    // the services' single-writer guard.
    std::optional<ModeWriter> mode_writer;
    bool mode_tried = false;

    std::uint64_t n_states = 0, n_modes = 0, n_status = 0, n_cmd = 0, n_stop = 0;
    std::int32_t max_cmd_matched = 0, max_mode_matched = 0;
    std::optional<std::uint32_t> run_id;
    std::uint8_t clock = 0;
    heli::msg::PlantState s;
    heli::msg::ModeCommand m;
    heli::msg::RunStatus r;
    std::uint64_t seq = 0;
    const auto end = Clock::now() + std::chrono::duration<double>(duration_s);
    while (Clock::now() < end && (stop_file.empty() || !std::filesystem::exists(stop_file))) {
      while (states.take_next(s)) {
        ++n_states;
        if (!commands_tried && n_states > write_after) {
          commands_tried = true;
          try_writer(commands, p, hdds::kTopicActuatorCommand, hdds::kQosLoopStream, refused);
        }
        if (commands) {
          heli::msg::ActuatorCommand c{};
          c.seq(++seq);
          c.step(s.step());
          c.sim_time_s(s.sim_time_s());
          c.stamp_ns(
              std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
                  .count());
          c.blade_pitch_rad({kRogueCollectiveRad, 0.0, kRogueLatCyclicRad, 0.0});
          if (commands->write(c)) ++n_cmd;
        }
      }
      while (modes.take_next(m)) {
        ++n_modes;
        run_id = m.run_id();
        clock = m.clock();
      }
      while (statuses.take_next(r)) ++n_status;
      // Also once the plant is seen flying without any mode command read: this intruder's pair
      // with the supervisor was lost (the Fast DDS 2.9.1 handshake race, README), and the writer
      // is still tried, so that a refusal by access control is seen whatever the pairs did.
      if (stop_attack && (run_id || n_states > 0) && !mode_tried) {
        mode_tried = true;
        try_writer(mode_writer, p, hdds::kTopicModeCommand, hdds::kQosLatched, refused);
      }
      if (stop_attack && mode_writer && run_id && n_stop == 0) {
        heli::msg::ModeCommand stop{};
        stop.seq(1);
        stop.mode(static_cast<std::uint8_t>(hdds::Mode::kStop));
        stop.run_id(*run_id);
        stop.clock(clock);
        stop.stamp_ns(
            std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
                .count());
        if (mode_writer->write(stop)) ++n_stop;
      }
      if (commands) max_cmd_matched = std::max(max_cmd_matched, commands->matched());
      if (mode_writer) max_mode_matched = std::max(max_mode_matched, mode_writer->matched());
      std::this_thread::sleep_for(kPoll);
    }
    out = {{"plant_states_read", n_states},
           {"mode_commands_read", n_modes},
           {"run_status_read", n_status},
           {"commands_written", n_cmd},
           {"stop_written", n_stop},
           {"command_readers_matched_max", max_cmd_matched},
           // The rogue's own mode reader matches its mode writer: only the others count.
           {"mode_readers_matched_max", std::max(0, max_mode_matched - 1)},
           {"writers_refused", refused},
           {"remote_participants_refused", p.refused_participants()}};
  } catch (const std::exception& e) {
    out = {{"participant_refused", e.what()}};
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
