#include <gtest/gtest.h>

#include "heli/util/enum_names.hpp"

namespace heli::util {
namespace {

enum class Fruit { kApple, kPear, kPlum };
constexpr auto kFruitNames = enum_names<Fruit>("apple", "pear", "plum");

TEST(EnumNames, GivenATable_WhenAValueIsNamed_ThenTheNameAtItsIndex) {
  // GIVEN kFruitNames  WHEN each value is named  THEN the name at its index, at compile time too
  static_assert(name_of(kFruitNames, Fruit::kPear)[0] == 'p');
  EXPECT_STREQ(name_of(kFruitNames, Fruit::kApple), "apple");
  EXPECT_STREQ(name_of(kFruitNames, Fruit::kPlum), "plum");
}

TEST(EnumNames, GivenAValuePastTheTable_WhenNamed_ThenAQuestionMark) {
  // GIVEN a value past the table (as a corrupt octet cast to the enum would be)
  const auto corrupt = static_cast<Fruit>(7);
  // WHEN named  THEN "?" rather than a crash or an empty string
  EXPECT_STREQ(name_of(kFruitNames, corrupt), "?");
}

TEST(EnumNames, GivenAName_WhenLookedUp_ThenTheValueOrNothing) {
  // GIVEN the table  WHEN names are looked up
  // THEN an exact name gives its value; a wrong case, a prefix or an empty name gives nothing
  EXPECT_EQ(value_of(kFruitNames, "pear"), Fruit::kPear);
  EXPECT_EQ(value_of(kFruitNames, "plum"), Fruit::kPlum);
  EXPECT_FALSE(value_of(kFruitNames, "Pear").has_value());
  EXPECT_FALSE(value_of(kFruitNames, "pea").has_value());
  EXPECT_FALSE(value_of(kFruitNames, "").has_value());
}

TEST(EnumNames, GivenATable_WhenListed_ThenEveryNameInTableOrder) {
  // GIVEN the table  WHEN listed for an error message  THEN all names, comma-separated, in order
  EXPECT_EQ(names_list(kFruitNames), "apple, pear, plum");
}

}  // namespace
}  // namespace heli::util
