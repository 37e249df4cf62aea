// unit.runtime.logging: the --log-level values a service accepts.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "heli/runtime/logging.hpp"

namespace heli::runtime {
namespace {

TEST(LogLevel, GivenUnknownLevel_WhenParsed_ThenThrowsNamingTheOption) {
  // GIVEN a level that is not one of kLogLevels WHEN parsed THEN it throws, naming the option
  EXPECT_THROW(parse_log_level("loud"), std::invalid_argument);
  try {
    (void)parse_log_level("loud");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--log-level"), std::string::npos) << e.what();
  }
  // ... while the accepted ones map to their spdlog levels
  EXPECT_EQ(parse_log_level("warn"), spdlog::level::warn);
  EXPECT_EQ(parse_log_level("off"), spdlog::level::off);
}

}  // namespace
}  // namespace heli::runtime
