// The suggestions that error messages make for misspelled names.
#include <gtest/gtest.h>

#include "core/Error.hpp"

using namespace shrike;

TEST(Errors, EditDistanceCountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(editDistance("End Time", "End Time"), 0);
  EXPECT_EQ(editDistance("End Tme", "End Time"), 1);
  EXPECT_EQ(editDistance("Edn Time", "End Time"), 2);
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("density", "Density"), 0);  // case-insensitive
}

TEST(Errors, ClosestMatchSuggestsOnlyPlausibleTypos) {
  const std::vector<std::string> names = {"End Time", "Max Time Step", "Min Time Step"};
  EXPECT_EQ(closestMatch("End Tim", names), "End Time");
  EXPECT_EQ(closestMatch("max time stp", names), "Max Time Step");
  EXPECT_EQ(closestMatch("Viscosity", names), "");
  EXPECT_EQ(closestMatch("x", {}), "");
}

TEST(Errors, JoinQuotedListsNames) {
  EXPECT_EQ(joinQuoted({"a", "b c"}), "'a', 'b c'");
  EXPECT_EQ(joinQuoted({}), "");
}
