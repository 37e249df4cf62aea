// unit.runtime.options: the command line every service shares: defaults, the environment,
// refusals that name the option, and --preset (resolved as heli-sim's, forwarded by common_args).
// No DDS participant, no timing.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "heli/runtime/options.hpp"

namespace heli::runtime {
namespace {

const std::string kScenario = std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml";
const std::string kPresetDir = std::string(HELI_DEPLOY_DIR) + "/config/controller";

std::string message_of(ServiceOptions o) {
  try {
    resolve(o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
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
  // THEN the defaults of issue 3 apply, and the scenario's own controller preset stays
  EXPECT_EQ(o.clock, dds::ClockMode::kLockstep);
  EXPECT_EQ(o.domain_id, kDefaultDomainId);
  EXPECT_EQ(o.profile, "shm");
  EXPECT_EQ(o.profiles_file, std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml");
  EXPECT_EQ(participant_options(o).domain_id, kDefaultDomainId);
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
  o = base;
  o.profile = "tcp";
  EXPECT_NE(message_of(o).find("--profile"), std::string::npos);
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

}  // namespace
}  // namespace heli::runtime
