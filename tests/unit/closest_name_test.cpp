// The "did you mean" helper of both programs' option parsers.
#include "app/common/closest_name.h"

#include <gtest/gtest.h>

namespace {

const std::vector<std::string> kRunOptions = {"--help", "--routine", "--path", "--camera", "--arm", "--duration",
                                              "--rate", "--log", "--domain", "--obstacle", "--no-session"};

TEST(ClosestName, SwappedLettersCountOnce) {
  EXPECT_EQ(bath::editDistance("obstcale", "obstacle"), 1u);
  EXPECT_EQ(bath::editDistance("obstacle", "obstacle"), 0u);
  EXPECT_EQ(bath::editDistance("", "abc"), 3u);
  EXPECT_EQ(bath::editDistance("kitten", "sitting"), 3u);
}

TEST(ClosestName, SuggestsTheIssuesTypo) { EXPECT_EQ(bath::closestName("--obstcale", kRunOptions), "--obstacle"); }

TEST(ClosestName, SuggestsAnUnambiguousPrefix) {
  EXPECT_EQ(bath::closestName("--dur", kRunOptions), "--duration");
  // "--r" starts --routine and --rate: no prefix suggestion.
  EXPECT_NE(bath::closestName("--r", kRunOptions), "--routine");
}

TEST(ClosestName, SuggestsNothingFarAway) {
  EXPECT_EQ(bath::closestName("--colour", kRunOptions), "");
  EXPECT_EQ(bath::closestName("--speed", kRunOptions), "");
  EXPECT_EQ(bath::closestName("zsh", {"bash", "table"}), "");
}

}  // namespace
