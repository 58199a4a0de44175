#include "engine/canonical_path.h"

#include <gtest/gtest.h>

TEST(CanonicalPath, resamples_a_polyline_to_equal_arc_length_steps) {
  const bath::CanonicalPath path("l", {{0.0, 0.0}, {0.9, 0.0}, {0.9, 0.1}}, 11);
  ASSERT_EQ(path.points().size(), 11u);
  EXPECT_NEAR(path.length(), 1.0, 1e-12);
  for (std::size_t i = 1; i < path.points().size(); ++i)
    EXPECT_NEAR((path.points()[i] - path.points()[i - 1]).norm(), 0.1, 1e-9);
  EXPECT_NEAR(path.at(0.95).x(), 0.9, 1e-9);
  EXPECT_NEAR(path.at(0.95).y(), 0.05, 1e-9);
}

TEST(CanonicalPath, clamps_points_into_the_unit_square_and_rejects_degenerate_input) {
  const bath::CanonicalPath path("c", {{-1.0, 0.5}, {2.0, 0.5}}, 5);
  EXPECT_DOUBLE_EQ(path.points().front().x(), 0.0);
  EXPECT_DOUBLE_EQ(path.points().back().x(), 1.0);
  EXPECT_TRUE(bath::CanonicalPath("d", {{0.3, 0.3}, {0.3, 0.3}}).empty());
  EXPECT_TRUE(bath::CanonicalPath("n", {{std::nan(""), 0.3}, {0.3, 0.3}}).empty());
}

TEST(CanonicalPath, tangent_points_along_the_direction_of_travel) {
  const bath::CanonicalPath path("t", {{0.1, 0.1}, {0.1, 0.9}}, 9);
  EXPECT_NEAR(path.tangentAt(0.5).y(), 1.0, 1e-12);
  EXPECT_NEAR(path.tangentAt(1.0).y(), 1.0, 1e-12);
}
