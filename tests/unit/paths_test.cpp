// Path library shapes and their time parametrisation (speed or duration, repetitions, smooth start/stop).
#include "engine/path_library.h"
#include "engine/path_timing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace bath {
namespace {

CanonicalPath libraryPath(const std::string& name, const std::map<std::string, double>& values = {}) {
  std::string error;
  auto p = makeLibraryPath(name, values, &error);
  EXPECT_TRUE(p.has_value()) << error;
  return p ? *p : CanonicalPath();
}

TEST(PathLibrary, every_listed_path_builds_inside_the_square_and_is_evenly_resampled) {
  const auto infos = libraryPaths();
  ASSERT_GE(infos.size(), 6u);
  for (const auto& info : infos) {
    const CanonicalPath p = libraryPath(info.name);
    ASSERT_FALSE(p.empty()) << info.name;
    EXPECT_EQ(p.name(), info.name);
    EXPECT_FALSE(info.parameters.empty()) << info.name;
    const auto& pts = p.points();
    const double step = p.length() / static_cast<double>(pts.size() - 1);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_GE(pts[i].minCoeff(), 0.0) << info.name;
      EXPECT_LE(pts[i].maxCoeff(), 1.0) << info.name;
      // Chords are never longer than the arc step; across a corner (raster: 90 degrees) they are shorter.
      if (i > 0) {
        EXPECT_LE((pts[i] - pts[i - 1]).norm(), step * (1.0 + 1e-9)) << info.name << " at " << i;
        EXPECT_GE((pts[i] - pts[i - 1]).norm(), 0.7 * step) << info.name << " at " << i;
      }
    }
  }
}

TEST(PathLibrary, sinusoid_has_the_requested_periods_amplitude_and_margin) {
  const CanonicalPath p = libraryPath("sinusoid", {{"periods", 4}, {"amplitude", 0.3}, {"margin", 0.15}});
  double max_dev = 0.0;
  int crossings = 0;
  const auto& pts = p.points();
  for (std::size_t i = 1; i < pts.size(); ++i) {
    max_dev = std::max(max_dev, std::abs(pts[i].x() - 0.5));
    if ((pts[i - 1].x() - 0.5) * (pts[i].x() - 0.5) < 0.0) ++crossings;
  }
  EXPECT_NEAR(max_dev, 0.3, 2e-3);
  EXPECT_EQ(crossings, 2 * 4 - 1);  // the end lands back on the centre line
  EXPECT_NEAR(pts.front().y(), 0.15, 1e-9);
  EXPECT_NEAR(pts.back().y(), 0.85, 1e-9);
}

TEST(PathLibrary, raster_visits_the_requested_number_of_rows_alternating_direction) {
  const CanonicalPath p = libraryPath("raster", {{"rows", 4}, {"margin", 0.2}});
  std::set<long> rows;
  for (const auto& q : p.points()) {
    if (q.x() > 0.2 + 1e-6 && q.x() < 0.8 - 1e-6) rows.insert(std::lround(q.y() * 1000));
  }
  EXPECT_EQ(rows.size(), 4u);
  EXPECT_NEAR(p.points().front().x(), 0.2, 1e-9);
  EXPECT_NEAR(p.points().back().x(), 0.2, 1e-9);  // an even number of rows ends on the left
  EXPECT_NEAR(p.length(), 4 * 0.6 + 0.6, 1e-9);  // four rows plus three connecting steps of 0.2
}

TEST(PathLibrary, columns_run_top_to_bottom_then_back_up_stepping_across) {
  // On a limb's cylinder map (y along the limb) the strokes run along it.
  const CanonicalPath p = libraryPath("columns", {{"columns", 4}, {"margin", 0.2}});
  std::set<long> columns;
  for (const auto& q : p.points()) {
    if (q.y() > 0.2 + 1e-6 && q.y() < 0.8 - 1e-6) columns.insert(std::lround(q.x() * 1000));
  }
  EXPECT_EQ(columns.size(), 4u);
  EXPECT_NEAR(p.points().front().y(), 0.2, 1e-9);  // the first column goes down
  EXPECT_NEAR(p.points().back().y(), 0.2, 1e-9);   // an even number of columns ends at the top
  EXPECT_NEAR(p.points().back().x(), 0.8, 1e-9);
  EXPECT_NEAR(p.length(), 4 * 0.6 + 0.6, 1e-9);
}

TEST(PathLibrary, spiral_starts_at_the_centre_and_ends_at_the_margin) {
  const CanonicalPath p = libraryPath("spiral", {{"turns", 3}, {"margin", 0.1}});
  EXPECT_NEAR((p.points().front() - Eigen::Vector2d(0.5, 0.5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((p.points().back() - Eigen::Vector2d(0.5, 0.5)).norm(), 0.4, 1e-6);
}

TEST(PathLibrary, scrub_circles_span_the_margins_and_overlap) {
  const CanonicalPath p = libraryPath("circles", {{"circles", 6}, {"radius", 0.1}, {"margin", 0.1}});
  double min_x = 1.0;
  double max_x = 0.0;
  for (const auto& q : p.points()) {
    min_x = std::min(min_x, q.x());
    max_x = std::max(max_x, q.x());
  }
  EXPECT_NEAR(min_x, 0.1, 2e-3);
  EXPECT_NEAR(max_x, 0.9, 5e-3);
  // Loops overlap when the centre advances less than a diameter per loop.
  EXPECT_LT((0.8 - 0.2) / 6.0, 2 * 0.1);
}

TEST(PathLibrary, strokes_are_straight_lines_across_the_region) {
  const CanonicalPath v = libraryPath("stroke-vertical", {{"position", 0.3}});
  for (const auto& q : v.points()) EXPECT_NEAR(q.x(), 0.3, 1e-12);
  EXPECT_NEAR(v.length(), 0.8, 1e-12);
  const CanonicalPath h = libraryPath("stroke-horizontal", {{"position", 0.7}, {"margin", 0.2}});
  for (const auto& q : h.points()) EXPECT_NEAR(q.y(), 0.7, 1e-12);
  EXPECT_NEAR(h.length(), 0.6, 1e-12);
}

TEST(PathLibrary, custom_path_from_a_drawing_is_resampled_and_bad_drawings_are_refused) {
  std::string error;
  const auto p = makeCustomPath("drawing", {{0.1, 0.1}, {0.1, 0.1}, {0.9, 0.1}, {0.9, 0.5}}, &error);
  ASSERT_TRUE(p.has_value()) << error;
  EXPECT_NEAR(p->length(), 1.2, 1e-12);
  EXPECT_FALSE(makeCustomPath("dot", {{0.2, 0.2}, {0.2, 0.2}}, &error));
  EXPECT_NE(error.find("two distinct points"), std::string::npos) << error;
  EXPECT_FALSE(makeCustomPath("wild", {{0.2, 0.2}, {1.5, 0.2}}, &error));
  EXPECT_NE(error.find("outside"), std::string::npos) << error;
}

TEST(PathLibrary, unknown_names_parameters_and_values_give_one_line_errors) {
  std::string error;
  EXPECT_FALSE(makeLibraryPath("zigzag9", &error));
  EXPECT_NE(error.find("unknown path \"zigzag9\""), std::string::npos);
  EXPECT_FALSE(makeLibraryPath("sinusoid", {{"wobble", 1}}, &error));
  EXPECT_NE(error.find("wobble"), std::string::npos);
  EXPECT_FALSE(makeLibraryPath("raster", {{"rows", 2.5}}, &error));
  EXPECT_NE(error.find("rows"), std::string::npos);
  EXPECT_FALSE(makeLibraryPath("circles", {{"radius", 0.4}, {"margin", 0.2}}, &error));
  EXPECT_EQ(error.find('\n'), std::string::npos);
  EXPECT_TRUE(makeLibraryPath("sinusoid", &error).has_value());
}

TEST(CanonicalPathThumbnail, keeps_the_ends_and_at_most_the_requested_points) {
  const CanonicalPath p = libraryPath("spiral");
  const auto t = p.thumbnail(32);
  ASSERT_EQ(t.size(), 32u);
  EXPECT_TRUE(t.front().isApprox(p.points().front()));
  EXPECT_TRUE(t.back().isApprox(p.points().back()));
}

PathTiming timed(const CanonicalPath& p, const TimingSpec& spec) {
  std::string error;
  auto t = PathTiming::create(p, spec, &error);
  EXPECT_TRUE(t.has_value()) << error;
  return t ? *t : PathTiming();
}

TEST(PathTiming, duration_per_pass_sets_the_total_time_exactly_and_ends_at_rest) {
  TimingSpec spec;
  spec.pass_duration_s = 12.0;
  spec.repetitions = 3;
  spec.ramp_s = 1.5;
  const PathTiming t = timed(libraryPath("sinusoid"), spec);
  EXPECT_DOUBLE_EQ(t.totalDuration_s(), 36.0);
  EXPECT_EQ(t.order(), RepetitionOrder::BackAndForth);
  EXPECT_NEAR(t.at(0.0).velocity_per_s.norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.at(36.0).velocity_per_s.norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.at(12.0).velocity_per_s.norm(), 0.0, 1e-9);  // turning round between passes
  // Three passes of an open path back and forth end at its far end.
  EXPECT_TRUE(t.at(36.0).position.isApprox(t.path().points().back(), 1e-9));
  EXPECT_TRUE(t.at(24.0).position.isApprox(t.path().points().front(), 1e-9));
  EXPECT_DOUBLE_EQ(t.at(18.0).progress, 0.5);
  EXPECT_EQ(t.at(18.0).pass, 1);
}

TEST(PathTiming, speed_mode_cruises_at_the_requested_speed) {
  TimingSpec spec;
  spec.pace = PaceMode::Speed;
  spec.speed_per_s = 0.08;
  spec.ramp_s = 1.0;
  const PathTiming t = timed(libraryPath("stroke-vertical"), spec);
  EXPECT_NEAR(t.totalDuration_s(), 0.8 / 0.08 + 1.0, 1e-9);
  EXPECT_NEAR(t.at(5.0).velocity_per_s.norm(), 0.08, 1e-9);
  EXPECT_NEAR(t.at(5.0).velocity_per_s.y(), 0.08, 1e-9);
}

TEST(PathTiming, target_position_and_speed_are_continuous_with_no_velocity_jump) {
  TimingSpec spec;
  spec.pass_duration_s = 8.0;
  spec.repetitions = 2;
  spec.ramp_s = 1.0;
  for (const std::string name : {"sinusoid", "raster", "stroke-horizontal", "circles", "spiral"}) {
    const PathTiming t = timed(libraryPath(name), spec);
    const double dt = 1e-3;
    const double cruise = t.path().length() / (8.0 - 1.0);
    TimedTarget prev = t.at(0.0);
    double max_dp = 0.0;
    double max_dspeed = 0.0;
    double max_dv = 0.0;
    int fd_outliers = 0;
    int samples = 0;
    for (double time = dt; time <= t.totalDuration_s(); time += dt) {
      const TimedTarget now = t.at(time);
      max_dp = std::max(max_dp, (now.position - prev.position).norm());
      // The speed profile is smooth everywhere; the direction follows the path's own corners and curves.
      max_dspeed = std::max(max_dspeed, std::abs(now.velocity_per_s.norm() - prev.velocity_per_s.norm()));
      max_dv = std::max(max_dv, (now.velocity_per_s - prev.velocity_per_s).norm());
      const double fd_speed = (now.position - prev.position).norm() / dt;
      // Where a sample straddles a sharp bend the chord is shorter than the arc, so count outliers.
      if (std::abs(fd_speed - 0.5 * (now.velocity_per_s.norm() + prev.velocity_per_s.norm())) > 0.02 * cruise) ++fd_outliers;
      ++samples;
      prev = now;
    }
    EXPECT_LT(max_dp, 1.01 * cruise * dt) << name;  // no position jump
    EXPECT_LT(max_dspeed, 0.01 * cruise) << name;   // start, stop and turn-round without a speed jump
    EXPECT_LT(fd_outliers, samples / 50) << name;  // the velocity is the derivative of the position
    if (name == "stroke-horizontal") {
      EXPECT_LT(max_dv, 0.01 * cruise);  // reversal through rest
    }
  }
}

TEST(PathTiming, a_closed_path_repeats_forwards_without_stopping) {
  std::string error;
  const auto loop = makeCustomPath("loop", {{0.2, 0.2}, {0.8, 0.2}, {0.8, 0.8}, {0.2, 0.8}, {0.2, 0.2}}, &error);
  ASSERT_TRUE(loop.has_value()) << error;
  TimingSpec spec;
  spec.pass_duration_s = 10.0;
  spec.repetitions = 2;
  const PathTiming t = timed(*loop, spec);
  EXPECT_EQ(t.order(), RepetitionOrder::Forward);
  EXPECT_GT(t.at(10.0).velocity_per_s.norm(), 0.1);  // still moving at the seam
  EXPECT_DOUBLE_EQ(t.totalDuration_s(), 20.0);
}

TEST(PathTiming, bad_specifications_are_refused_with_a_message) {
  std::string error;
  TimingSpec spec;
  spec.pass_duration_s = 0.0;
  EXPECT_FALSE(PathTiming::create(libraryPath("sinusoid"), spec, &error));
  EXPECT_NE(error.find("duration"), std::string::npos);
  spec = {};
  spec.repetitions = 0;
  EXPECT_FALSE(PathTiming::create(libraryPath("sinusoid"), spec, &error));
  EXPECT_NE(error.find("repetitions"), std::string::npos);
  spec = {};
  spec.pace = PaceMode::Speed;
  spec.speed_per_s = -1.0;
  EXPECT_FALSE(PathTiming::create(libraryPath("sinusoid"), spec, &error));
  EXPECT_FALSE(PathTiming::create(CanonicalPath(), TimingSpec{}, &error));
}

// Bands: each band is passed round the limb `passes` times near one place along it, the passes
// joined at the side by half circles; consecutive bands step along the limb.
TEST(PathLibrary, bands_pass_round_the_limb_at_each_place_the_requested_times) {
  const CanonicalPath p = libraryPath("bands", {{"bands", 3}, {"passes", 3}, {"margin", 0.1}});
  // Crossings of the centre line x = 0.5, grouped where they lie close along the limb.
  std::vector<std::vector<double>> groups;
  const auto& pts = p.points();
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if ((pts[i - 1].x() - 0.5) * (pts[i].x() - 0.5) < 0.0) {
      if (groups.empty() || pts[i].y() - groups.back().back() > 0.1) groups.emplace_back();
      groups.back().push_back(pts[i].y());
    }
    EXPECT_GE(pts[i].y(), pts[i - 1].y() - 1e-9) << "bands go one way along the limb";
  }
  ASSERT_EQ(groups.size(), 3u);
  for (const auto& g : groups) {
    EXPECT_EQ(g.size(), 3u);
    EXPECT_LT(g.back() - g.front(), 0.1);
  }
  EXPECT_NEAR(pts.front().y(), 0.1, 1e-9);
  EXPECT_NEAR(pts.back().y(), 0.9, 1e-9);
}

// Helix: y advances all the way while x goes to a side and back once per turn.
TEST(PathLibrary, helix_advances_along_the_limb_while_it_goes_round_and_back) {
  const CanonicalPath p = libraryPath("helix", {{"turns", 3}, {"margin", 0.1}});
  const auto& pts = p.points();
  int reversals = 0;
  for (std::size_t i = 2; i < pts.size(); ++i) {
    EXPECT_GT(pts[i].y(), pts[i - 1].y()) << "a helix always advances, at " << i;
    if ((pts[i].x() - pts[i - 1].x()) * (pts[i - 1].x() - pts[i - 2].x()) < 0.0) ++reversals;
  }
  EXPECT_EQ(reversals, 2 * 3 - 1);
  EXPECT_NEAR(pts.front().y(), 0.1, 1e-9);
  EXPECT_NEAR(pts.back().y(), 0.9, 1e-9);
  EXPECT_NEAR(pts.front().x(), 0.1, 1e-9);
  EXPECT_NEAR(pts.back().x(), 0.1, 1e-9);  // whole turns end on the side they began
  const auto [lo, hi] = std::minmax_element(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  EXPECT_NEAR(lo->x(), 0.1, 2e-3);
  EXPECT_NEAR(hi->x(), 0.9, 2e-3);
}

}  // namespace
}  // namespace bath
