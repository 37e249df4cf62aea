// unit.runtime.pacer: the realtime pacer's rate validation and period. Nothing here sleeps or
// measures time.
#include <gtest/gtest.h>

#include <stdexcept>

#include "heli/runtime/pacer.hpp"

namespace heli::runtime {
namespace {

TEST(Pacer, GivenNonPositiveRate_WhenConstructed_ThenThrows) {
  // GIVEN / WHEN / THEN rates <= 0 or not finite are refused; 1 kHz gives a 1 ms period
  EXPECT_THROW(Pacer(0.0), std::invalid_argument);
  EXPECT_THROW(Pacer(-5.0), std::invalid_argument);
  EXPECT_EQ(Pacer(1000.0).period().count(), 1'000'000);
}

}  // namespace
}  // namespace heli::runtime
