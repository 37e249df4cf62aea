// service.runtime: heli_runtime's pure parts (loop period statistics, pacer and option
// validation, log levels). No DDS, no timing assertions.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "heli/runtime/logging.hpp"
#include "heli/runtime/loop_stats.hpp"
#include "heli/runtime/options.hpp"
#include "heli/runtime/pacer.hpp"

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

TEST(LoopStats, GivenPeriods1To100us_WhenSummarised_ThenNearestRankPercentilesAndMax) {
  // GIVEN periods of 1, 2, ..., 100 us
  LoopStats s(128, 95'000);
  for (int i = 1; i <= 100; ++i) s.add_period_ns(i * 1000);
  // WHEN summarised
  const PeriodSummary r = s.summary();
  // THEN p50 = 50 us, p99 = 99 us, max = 100 us, 100 periods, 5 above the 95 us threshold
  EXPECT_DOUBLE_EQ(r.p50_us, 50.0);
  EXPECT_DOUBLE_EQ(r.p99_us, 99.0);
  EXPECT_DOUBLE_EQ(r.max_us, 100.0);
  EXPECT_EQ(r.count, 100U);
  EXPECT_EQ(r.overruns, 5U);
}

TEST(LoopStats, GivenFullRing_WhenMorePeriodsArrive_ThenOnlyTheNewestWindowCounts) {
  // GIVEN a window of 4 periods
  LoopStats s(4);
  // WHEN 10, 20, ..., 100 us arrive
  for (int i = 1; i <= 10; ++i) s.add_period_ns(i * 10'000);
  // THEN the summary covers 70..100 us only (median rank 2 of 4 -> 80 us)
  const PeriodSummary r = s.summary();
  EXPECT_DOUBLE_EQ(r.max_us, 100.0);
  EXPECT_DOUBLE_EQ(r.p50_us, 80.0);
  EXPECT_EQ(r.count, 10U);
}

TEST(LoopStats, GivenTicks_WhenStampsGoBackwards_ThenNoNegativePeriod) {
  // GIVEN ticks at 0, 1000, 500 (backwards), 3000 ns
  LoopStats s(8);
  s.tick(0);
  s.tick(1000);
  s.tick(500);
  s.tick(3000);
  // WHEN summarised THEN the periods are 1000 and 2000 ns only
  const PeriodSummary r = s.summary();
  EXPECT_EQ(r.count, 2U);
  EXPECT_DOUBLE_EQ(r.max_us, 2.0);
  EXPECT_DOUBLE_EQ(r.p50_us, 1.0);
}

TEST(LoopStats, GivenZeroCapacity_WhenConstructed_ThenThrows) {
  // GIVEN / WHEN / THEN a window of 0 periods is refused
  EXPECT_THROW(LoopStats(0), std::invalid_argument);
  EXPECT_THROW(LoopStats(4, -1), std::invalid_argument);
}

TEST(Pacer, GivenNonPositiveRate_WhenConstructed_ThenThrows) {
  // GIVEN / WHEN / THEN rates <= 0 or not finite are refused; 1 kHz gives a 1 ms period
  EXPECT_THROW(Pacer(0.0), std::invalid_argument);
  EXPECT_THROW(Pacer(-5.0), std::invalid_argument);
  EXPECT_EQ(Pacer(1000.0).period().count(), 1'000'000);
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
  EXPECT_THROW(parse_log_level("loud"), std::invalid_argument);
}

}  // namespace
}  // namespace heli::runtime
