// unit.runtime.options: the command line every service shares: defaults, the environment and
// refusals that name the option. No DDS participant, no timing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "heli/runtime/options.hpp"

namespace heli::runtime {
namespace {

const std::string kScenario = std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml";

std::string message_of(ServiceOptions o) {
  try {
    resolve(o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ServiceOptions, GivenDefaults_WhenResolved_ThenLockstepDomain42AndProfilesFileFound) {
  // GIVEN only the scenario, and no HELI_DOMAIN_ID / HELI_DEPLOY_DIR in the environment
  unsetenv("HELI_DOMAIN_ID");
  unsetenv(kDeployDirEnv);
  ServiceOptions o;
  o.scenario_file = kScenario;
  // WHEN resolved
  resolve(o);
  // THEN the defaults of issue 3 apply
  EXPECT_EQ(o.clock, dds::ClockMode::kLockstep);
  EXPECT_EQ(o.domain_id, kDefaultDomainId);
  EXPECT_EQ(o.profile, "shm");
  EXPECT_EQ(o.profiles_file, std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml");
  EXPECT_EQ(participant_options(o).domain_id, kDefaultDomainId);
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

}  // namespace
}  // namespace heli::runtime
