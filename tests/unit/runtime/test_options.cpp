// unit.runtime.options: the command line every service shares: defaults, the environment,
// refusals that name the option, --preset (resolved as heli-sim's, forwarded by common_args),
// --loop-qos and --duration (checked, forwarded, applied by load_inputs). No DDS participant, no
// timing.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "heli/runtime/options.hpp"

namespace heli::runtime {
namespace {

const std::string kScenario = std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml";
const std::string kPresetDir = std::string(HELI_DEPLOY_DIR) + "/config/controller";

std::string message_of(ServiceOptions o) {
  return test::error_message<std::invalid_argument>([&] { resolve(o); });
}

/// Parses `args` as a service's command line into fresh options (and resolves them).
ServiceOptions parsed(const std::vector<std::string>& args) {
  CLI::App app;
  ServiceOptions o;
  add_common_options(app, o);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes argv backwards
  app.parse(reversed);
  resolve(o);
  return o;
}

TEST(ServiceOptions, GivenDefaults_WhenResolved_ThenLockstepDomain42AndProfilesFileFound) {
  // GIVEN only the scenario, and no HELI_DOMAIN_ID / HELI_DEPLOY_DIR in the environment
  unsetenv("HELI_DOMAIN_ID");
  unsetenv(kDeployDirEnv);
  ServiceOptions o;
  o.scenario_file = kScenario;
  // WHEN resolved
  resolve(o);
  // THEN the documented defaults apply, and the scenario's own controller preset stays
  EXPECT_EQ(o.clock, dds::ClockMode::kLockstep);
  EXPECT_EQ(o.domain_id, dds::kDefaultDomainId);
  EXPECT_EQ(o.profile, "shm");
  EXPECT_EQ(o.profiles_file, std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml");
  EXPECT_EQ(participant_options(o).domain_id, dds::kDefaultDomainId);
  EXPECT_EQ(o.preset_file, "");
}

TEST(ServiceOptions, GivenEnvDomain_WhenNoDomainOption_ThenTheEnvironmentWins) {
  // GIVEN HELI_DOMAIN_ID=77 and no --domain
  setenv("HELI_DOMAIN_ID", "77", 1);
  ServiceOptions o;
  o.scenario_file = kScenario;
  // WHEN resolved THEN the domain is 77; an explicit --domain 5 wins over it
  resolve(o);
  EXPECT_EQ(o.domain_id, 77);
  ServiceOptions explicit_domain;
  explicit_domain.scenario_file = kScenario;
  explicit_domain.domain_id = 5;
  resolve(explicit_domain);
  EXPECT_EQ(explicit_domain.domain_id, 5);
  unsetenv("HELI_DOMAIN_ID");
}

TEST(ServiceOptions, GivenBadValues_WhenResolved_ThenTheMessageNamesTheOption) {
  // GIVEN one bad field at a time WHEN resolved THEN the error names the option
  ServiceOptions base;
  base.scenario_file = kScenario;
  ServiceOptions o = base;
  o.mode = "fast";
  EXPECT_NE(message_of(o).find("--mode: got \"fast\""), std::string::npos);
  o = base;
  o.domain_id = 300;
  EXPECT_NE(message_of(o).find("--domain: got 300"), std::string::npos);
  o.domain_id = -5;
  EXPECT_NE(message_of(o).find("--domain: got -5"), std::string::npos);
  o = base;
  o.profile = "tcp";
  EXPECT_NE(message_of(o).find("--profile"), std::string::npos);
  EXPECT_NE(message_of(o).find("lan"), std::string::npos) << "the message lists lan";
  o = base;
  o.profile = "lan";  // accepted by name; Participant checks that the file defines it
  EXPECT_EQ(message_of(o), "");
  o = base;
  o.scenario_file = "/nonexistent.yaml";
  EXPECT_NE(message_of(o).find("--scenario"), std::string::npos);
  o = base;
  o.log_level = "loud";
  EXPECT_NE(message_of(o).find("--log-level"), std::string::npos);
}

TEST(ServiceOptions, GivenPresetNameOrFile_WhenResolved_ThenTheFileHeliSimWouldFly) {
  // GIVEN --preset by name, and by a path relative to the working directory
  unsetenv(kDeployDirEnv);
  ServiceOptions by_name;
  by_name.scenario_file = kScenario;
  by_name.preset = "paper";
  ServiceOptions by_path = by_name;
  by_path.preset = "tuned.yaml";
  // WHEN resolved (the path from inside the preset folder)
  EXPECT_NO_THROW(resolve(by_name));
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(kPresetDir);
  EXPECT_NO_THROW(resolve(by_path));
  std::filesystem::current_path(cwd);
  // THEN the name is deploy/config/controller/NAME.yaml and the path an absolute one
  EXPECT_EQ(by_name.preset_file, kPresetDir + "/paper.yaml");
  EXPECT_EQ(std::filesystem::path(by_path.preset_file),
            std::filesystem::weakly_canonical(kPresetDir + "/tuned.yaml"));
}

TEST(ServiceOptions, GivenUnknownPreset_WhenResolved_ThenRefusedNamingPresetValueAndNames) {
  // GIVEN a preset that is neither a file nor a preset name
  ServiceOptions o;
  o.scenario_file = kScenario;
  o.preset = "fancy";
  // WHEN resolved THEN the error names the option, the value and the presets that exist
  const std::string msg = message_of(o);
  EXPECT_NE(msg.find("--preset"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fancy"), std::string::npos) << msg;
  EXPECT_NE(msg.find("paper"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tuned"), std::string::npos) << msg;
}

TEST(ServiceOptions, GivenResolvedOptions_WhenPassedOnByCommonArgs_ThenTheServiceGetsTheSame) {
  // GIVEN a launcher's command line with a preset and every other common option set
  const ServiceOptions launcher =
      parsed({"--scenario", kScenario, "--preset", "paper", "--mode", "realtime", "--domain", "17",
              "--profile", "udp_loopback", "--run-id", "9", "--log-level", "debug"});
  // WHEN a service parses what common_args() makes of it
  const std::vector<std::string> args = common_args(launcher);
  const ServiceOptions service = parsed(args);
  // THEN it resolves to the same options, the preset included
  EXPECT_EQ(service.scenario_file, launcher.scenario_file);
  EXPECT_EQ(service.preset_file, kPresetDir + "/paper.yaml");
  EXPECT_EQ(service.preset_file, launcher.preset_file);
  EXPECT_EQ(service.clock, dds::ClockMode::kRealtime);
  EXPECT_EQ(service.domain_id, 17);
  EXPECT_EQ(service.profile, launcher.profile);
  EXPECT_EQ(service.profiles_file, launcher.profiles_file);
  EXPECT_EQ(service.run_id, 9U);
  EXPECT_EQ(service.log_level, "debug");
  // ... and without --preset none is passed on: the scenario's own preset stays
  const ServiceOptions plain = parsed({"--scenario", kScenario});
  const std::vector<std::string> plain_args = common_args(plain);
  EXPECT_EQ(std::count(plain_args.begin(), plain_args.end(), std::string("--preset")), 0);
  EXPECT_EQ(parsed(plain_args).preset_file, "");
}

TEST(ServiceOptions, GivenLoopQos_WhenResolved_ThenTheTwoLoopProfilesAcceptedOthersRefused) {
  // GIVEN --loop-qos left at its default, set to each loop profile, and set to others
  ServiceOptions base;
  base.scenario_file = kScenario;
  // WHEN resolved
  // THEN the default is loop_stream; loop_stream and loop_stream_copy pass
  EXPECT_EQ(base.loop_qos, "loop_stream");
  for (const char* qos : {"loop_stream", "loop_stream_copy"}) {
    ServiceOptions o = base;
    o.loop_qos = qos;
    EXPECT_EQ(message_of(o), "") << qos;
  }
  // ... and anything else is refused naming --loop-qos, the value and what is accepted
  for (const char* qos : {"latched", "heartbeat", "", "LOOP_STREAM"}) {
    ServiceOptions o = base;
    o.loop_qos = qos;
    const std::string msg = message_of(o);
    EXPECT_NE(msg.find("--loop-qos: got \"" + std::string(qos) + "\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("loop_stream_copy"), std::string::npos) << msg;
  }
}

TEST(ServiceOptions, GivenComposeProfile_WhenResolved_ThenAcceptedOnlyInTheHeliImage) {
  // GIVEN each compose profile, outside and then inside the heli image (its environment mark)
  ServiceOptions base;
  base.scenario_file = kScenario;
  for (const char* profile : {"compose_bridge", "compose_bridge_ds"}) {
    ServiceOptions o = base;
    o.profile = profile;
    // WHEN resolved without the mark  THEN refused naming the value, the mark and what is
    // accepted here
    ::unsetenv(dds::kInContainerEnv);
    const std::string msg = message_of(o);
    EXPECT_NE(msg.find("--profile: got \"" + std::string(profile) + "\""), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("HELI_IN_CONTAINER=1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("accepted here: shm, udp_loopback"), std::string::npos) << msg;
    // WHEN resolved with it  THEN accepted
    ::setenv(dds::kInContainerEnv, "1", 1);
    EXPECT_EQ(message_of(o), "") << profile;
    ::unsetenv(dds::kInContainerEnv);
  }
}

TEST(ServiceOptions, GivenDuration_WhenResolved_ThenZeroOrPositiveAcceptedOthersRefused) {
  // GIVEN --duration absent (0) or a positive number of seconds
  ServiceOptions base;
  base.scenario_file = kScenario;
  // WHEN resolved  THEN accepted
  EXPECT_EQ(base.duration_s, 0.0);
  EXPECT_EQ(message_of(base), "");
  ServiceOptions positive = base;
  positive.duration_s = 2.5;
  EXPECT_EQ(message_of(positive), "");
  // ... while a negative, NaN or infinite duration is refused naming --duration
  for (const double d :
       {-1.0, -std::numeric_limits<double>::min(), std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity()}) {
    ServiceOptions o = base;
    o.duration_s = d;
    const std::string msg = message_of(o);
    EXPECT_EQ(msg.rfind("--duration: got ", 0), 0U) << d << ": " << msg;
  }
  ServiceOptions negative = base;
  negative.duration_s = -1.0;
  EXPECT_NE(message_of(negative).find("--duration: got -1"), std::string::npos);
}

TEST(ServiceOptions, GivenLoopQosAndDuration_WhenPassedOnByCommonArgs_ThenForwardedAsGiven) {
  // GIVEN a launcher with --loop-qos loop_stream_copy and a duration needing 17 digits
  const double duration = 0.1 + 0.2;  // 0.30000000000000004
  const ServiceOptions launcher =
      parsed({"--scenario", kScenario, "--loop-qos", "loop_stream_copy", "--duration", "0.5"});
  ServiceOptions odd = launcher;
  odd.duration_s = duration;
  // WHEN a service parses what common_args() makes of them
  const std::vector<std::string> args = common_args(launcher);
  const ServiceOptions service = parsed(args);
  const ServiceOptions odd_service = parsed(common_args(odd));
  // THEN it gets the same loop QoS and duration, bit for bit
  EXPECT_EQ(service.loop_qos, "loop_stream_copy");
  EXPECT_EQ(service.duration_s, 0.5);
  EXPECT_EQ(odd_service.duration_s, duration);
  // ... and without --duration only --loop-qos (the default) is passed on, the duration stays 0
  const ServiceOptions plain = parsed({"--scenario", kScenario});
  const std::vector<std::string> plain_args = common_args(plain);
  EXPECT_EQ(std::count(plain_args.begin(), plain_args.end(), std::string("--duration")), 0);
  const auto qos = std::find(plain_args.begin(), plain_args.end(), std::string("--loop-qos"));
  ASSERT_NE(qos, plain_args.end());
  ASSERT_NE(qos + 1, plain_args.end());
  EXPECT_EQ(*(qos + 1), "loop_stream");
  EXPECT_EQ(parsed(plain_args).duration_s, 0.0);
}

TEST(ServiceOptions, GivenRtPriority_WhenResolvedAndPassedOn_ThenRangeCheckedAndForwarded) {
  // GIVEN --rt-priority at its default, at 20, and out of range
  const ServiceOptions normal = parsed({"--scenario", kScenario});
  const ServiceOptions fifo = parsed({"--scenario", kScenario, "--rt-priority", "20"});
  ServiceOptions too_high = normal;
  too_high.rt_priority = 100;
  ServiceOptions negative = normal;
  negative.rt_priority = -1;
  // WHEN resolved and passed on by common_args()
  const std::vector<std::string> normal_args = common_args(normal);
  // THEN 0 stays off the services' command line, 20 reaches them, the others are refused
  EXPECT_EQ(normal.rt_priority, 0);
  EXPECT_EQ(std::count(normal_args.begin(), normal_args.end(), std::string("--rt-priority")), 0);
  EXPECT_EQ(parsed(common_args(fifo)).rt_priority, 20);
  for (const ServiceOptions& o : {too_high, negative}) {
    const std::string msg = message_of(o);
    EXPECT_EQ(msg.rfind("--rt-priority: got " + std::to_string(o.rt_priority), 0), 0U) << msg;
    EXPECT_NE(msg.find("1..99"), std::string::npos) << msg;
  }
}

TEST(ServiceOptions, GivenDurationOverride_WhenInputsLoaded_ThenItReplacesTheScenarios) {
  // GIVEN the paper scenario without and with --duration 1.25
  ServiceOptions plain;
  plain.scenario_file = kScenario;
  resolve(plain);
  ServiceOptions shortened = plain;
  shortened.duration_s = 1.25;
  // WHEN the run inputs are loaded
  const run::RunInputs scenario_own = load_inputs(plain);
  const run::RunInputs overridden = load_inputs(shortened);
  // THEN without it the scenario's duration stands, with it the duration is 1.25 s
  EXPECT_GT(scenario_own.scenario.duration_s, 0.0);
  EXPECT_NE(scenario_own.scenario.duration_s, 1.25);
  EXPECT_EQ(overridden.scenario.duration_s, 1.25);
  EXPECT_EQ(overridden.scenario.name, scenario_own.scenario.name);
}

}  // namespace
}  // namespace heli::runtime
