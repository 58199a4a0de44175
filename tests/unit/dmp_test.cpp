// Discrete and rhythmic DMPs: learning a drawing, temporal scaling, start/goal change, limit-cycle
// convergence and the JSON round-trip used by routine files.
#include "engine/dmp_discrete.h"
#include "engine/dmp_json.h"
#include "engine/dmp_rhythmic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace bath {
namespace {

constexpr double kPi = std::numbers::pi;

// A carer's stroke as a 60 Hz canvas gives it: an S-shaped wipe with a smooth (minimum-jerk) start and stop.
std::vector<TimedPoint> drawnStroke(double duration_s = 2.0) {
  std::vector<TimedPoint> demo;
  const int n = static_cast<int>(duration_s * 60.0);
  for (int i = 0; i <= n; ++i) {
    const double t = duration_s * i / n;
    const double s = t / duration_s;
    const double m = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);  // 0..1, rest at both ends
    demo.push_back({t, {0.2 + 0.6 * m, 0.5 + 0.25 * std::sin(2 * kPi * m)}});
  }
  return demo;
}

double rmsAgainst(const std::vector<TimedPoint>& replay, const std::vector<TimedPoint>& demo, double time_scale) {
  // Compares replay(time_scale * t) with demo(t), interpolating the replay.
  double sum = 0.0;
  for (const auto& d : demo) {
    const double t = d.t_s * time_scale;
    std::size_t i = 1;
    while (i + 1 < replay.size() && replay[i].t_s < t) ++i;
    const double w = std::clamp((t - replay[i - 1].t_s) / (replay[i].t_s - replay[i - 1].t_s), 0.0, 1.0);
    const Eigen::Vector2d y = replay[i - 1].p + w * (replay[i].p - replay[i - 1].p);
    sum += (y - d.p).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(demo.size()));
}

TEST(DiscreteDmp, a_learned_drawing_is_reproduced_within_half_a_percent_rms) {
  const auto demo = drawnStroke();
  std::string error;
  auto dmp = DiscreteDmp::learnFromDemonstration(demo, 40, &error);
  ASSERT_TRUE(dmp.has_value()) << error;
  ASSERT_TRUE(dmp->isValid());
  EXPECT_EQ(dmp->parameters().scaling[0], ForcingScale::GoalDistance);
  EXPECT_EQ(dmp->parameters().scaling[1], ForcingScale::Unscaled);  // the wipe ends at the height it started
  const auto replay = dmp->rollout(0.01, 2.0);
  const double rms = rmsAgainst(replay, demo, 1.0);
  EXPECT_LT(rms, 0.005);
  std::printf("[ measured ] discrete DMP, 40 basis functions: RMS reproduction error %.5f canonical units\n", rms);
}

TEST(DiscreteDmp, tau_two_takes_twice_as_long_along_the_same_curve) {
  const auto demo = drawnStroke();
  std::string error;
  auto dmp = DiscreteDmp::learnFromDemonstration(demo, 40, &error);
  ASSERT_TRUE(dmp.has_value()) << error;
  const auto nominal = dmp->rollout(0.01, 2.0);
  dmp->setTau(2.0 * dmp->parameters().tau_s);
  const auto slow = dmp->rollout(0.01, 4.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < nominal.size(); ++k) {
    worst = std::max(worst, (slow[2 * k].p - nominal[k].p).norm());
  }
  EXPECT_LT(worst, 1e-3);
  // Half-way in time the slow replay is only where the nominal one was at a quarter.
  EXPECT_LT((slow[100].p - nominal[50].p).norm(), 1e-3);
  EXPECT_GT((slow[100].p - nominal[100].p).norm(), 0.05);
  std::printf("[ measured ] tau x2: largest gap between y_2tau(2t) and y_tau(t) %.2e\n", worst);
}

TEST(DiscreteDmp, a_new_start_and_goal_are_met_and_the_shape_is_kept) {
  const auto demo = drawnStroke();
  std::string error;
  auto dmp = DiscreteDmp::learnFromDemonstration(demo, 40, &error);
  ASSERT_TRUE(dmp.has_value()) << error;
  const Eigen::Vector2d start(0.1, 0.3);
  const Eigen::Vector2d goal(0.5, 0.3);  // a shorter wipe, higher up
  dmp->reset(start, goal);
  const auto replay = dmp->rollout(0.01, 3.0);
  EXPECT_LT((replay.front().p - start).norm(), 1e-12);
  EXPECT_LT((replay.back().p - goal).norm(), 2e-3);
  // x is scaled by (g - y0): at mid-time it is about half-way; y keeps the demonstrated wave amplitude.
  double max_y = 0.0;
  for (const auto& p : replay) max_y = std::max(max_y, p.p.y() - 0.3);
  EXPECT_NEAR(max_y, 0.25, 0.02);
  EXPECT_NEAR(replay[100].p.x(), 0.1 + 0.4 * 0.5, 0.03);
}

TEST(DiscreteDmp, bad_demonstrations_are_refused_with_one_line) {
  std::string error;
  EXPECT_FALSE(DiscreteDmp::learnFromDemonstration({{0, {0.1, 0.1}}, {1, {0.2, 0.2}}}, 10, &error));
  EXPECT_NE(error.find("at least"), std::string::npos) << error;
  auto demo = drawnStroke();
  demo[10].t_s = demo[9].t_s;
  EXPECT_FALSE(DiscreteDmp::learnFromDemonstration(demo, 10, &error));
  EXPECT_NE(error.find("increase"), std::string::npos) << error;
  demo = drawnStroke();
  demo[3].p.x() = std::nan("");
  EXPECT_FALSE(DiscreteDmp::learnFromDemonstration(demo, 10, &error));
  EXPECT_NE(error.find("finite"), std::string::npos) << error;
  EXPECT_FALSE(DiscreteDmp::learnFromDemonstration(drawnStroke(), 1, &error));
  EXPECT_EQ(error.find('\n'), std::string::npos);
  DiscreteDmp invalid{DmpParameters{}};
  EXPECT_FALSE(invalid.isValid());
}

// One period of a figure-of-eight scrub about (0.5, 0.5), as a 60 Hz drawing.
std::vector<TimedPoint> drawnScrub(double period_s, int periods) {
  std::vector<TimedPoint> demo;
  const int n = static_cast<int>(60 * period_s * periods);
  for (int i = 0; i <= n; ++i) {
    const double t = period_s * periods * i / n;
    const double w = 2 * kPi * t / period_s;
    demo.push_back({t, {0.5 + 0.2 * std::sin(w), 0.5 + 0.1 * std::sin(2 * w)}});
  }
  return demo;
}

TEST(RhythmicDmp, reproduces_a_scrub_and_converges_to_its_limit_cycle_from_off_the_cycle) {
  const double period = 1.5;
  const auto demo = drawnScrub(period, 1);
  std::string error;
  auto dmp = RhythmicDmp::learnFromDemonstration(demo, 0.0, 40, &error);
  ASSERT_TRUE(dmp.has_value()) << error;
  EXPECT_NEAR(dmp->period_s(), period, 1e-12);
  EXPECT_LT((dmp->parameters().goal - Eigen::Vector2d(0.5, 0.5)).norm(), 2e-3);
  dmp->reset({0.8, 0.2});  // well off the cycle, at rest
  const double dt = 0.01;
  const auto replay = dmp->rollout(dt, 10 * period);
  const auto periodSamples = static_cast<std::size_t>(std::lround(period / dt));
  // Gap between consecutive periods: shrinks as the state settles on the limit cycle.
  std::vector<double> gaps;
  for (int k = 1; k < 10; ++k) {
    double worst = 0.0;
    for (std::size_t i = 0; i < periodSamples; ++i) {
      worst = std::max(worst, (replay[k * periodSamples + i].p - replay[(k - 1) * periodSamples + i].p).norm());
    }
    gaps.push_back(worst);
  }
  EXPECT_GT(gaps.front(), 0.01);
  EXPECT_LT(gaps.back(), 1e-4);
  for (std::size_t k = 1; k < gaps.size(); ++k) EXPECT_LE(gaps[k], gaps[k - 1] + 1e-9);
  // The final period matches the demonstration.
  double sum = 0.0;
  for (std::size_t i = 0; i < periodSamples; ++i) {
    const auto& r = replay[9 * periodSamples + i];
    const double w = 2 * kPi * (r.t_s - 9 * period) / period;
    sum += (r.p - Eigen::Vector2d(0.5 + 0.2 * std::sin(w), 0.5 + 0.1 * std::sin(2 * w))).squaredNorm();
  }
  const double rms = std::sqrt(sum / periodSamples);
  EXPECT_LT(rms, 0.005);
  std::printf("[ measured ] rhythmic DMP: period-to-period gap %.3f -> %.1e, last-period RMS %.5f\n", gaps.front(),
              gaps.back(), rms);
}

TEST(RhythmicDmp, tau_scales_the_period_and_amplitude_and_anchor_move_the_cycle) {
  const auto demo = drawnScrub(1.0, 2);
  std::string error;
  auto dmp = RhythmicDmp::learnFromDemonstration(demo, 1.0, 30, &error);
  ASSERT_TRUE(dmp.has_value()) << error;
  dmp->setTau(2.0 * dmp->tau());
  EXPECT_NEAR(dmp->period_s(), 2.0, 1e-12);
  dmp->setAnchor({0.4, 0.6});
  dmp->setAmplitude(0.5);
  dmp->reset({0.4, 0.6});
  const auto replay = dmp->rollout(0.01, 20.0);
  double min_x = 1.0;
  double max_x = 0.0;
  for (std::size_t i = replay.size() - 200; i < replay.size(); ++i) {  // the last (2 s) period
    min_x = std::min(min_x, replay[i].p.x());
    max_x = std::max(max_x, replay[i].p.x());
  }
  EXPECT_NEAR(0.5 * (min_x + max_x), 0.4, 0.01);
  EXPECT_NEAR(max_x - min_x, 0.2, 0.02);  // half the demonstrated 0.4 peak-to-peak
  EXPECT_FALSE(RhythmicDmp::learnFromDemonstration(demo, 0.7, 30, &error));
  EXPECT_NE(error.find("whole number of periods"), std::string::npos) << error;
}

TEST(DmpJson, parameters_survive_a_text_round_trip_and_replay_identically) {
  std::string error;
  auto dmp = DiscreteDmp::learnFromDemonstration(drawnStroke(), 25, &error);
  ASSERT_TRUE(dmp.has_value()) << error;
  const std::string text = dmpToJson(dmp->parameters());
  const auto back = dmpFromJson(text, &error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(back->kind, DmpKind::Discrete);
  EXPECT_EQ(back->weights[0], dmp->parameters().weights[0]);
  EXPECT_EQ(back->weights[1], dmp->parameters().weights[1]);
  EXPECT_EQ(back->centres, dmp->parameters().centres);
  EXPECT_EQ(back->scaling, dmp->parameters().scaling);
  DiscreteDmp copy(*back);
  const auto a = dmp->rollout(0.01, 2.0);
  const auto b = copy.rollout(0.01, 2.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].p, b[i].p);

  auto rhythmic = RhythmicDmp::learnFromDemonstration(drawnScrub(1.0, 1), 0.0, 20, &error);
  ASSERT_TRUE(rhythmic.has_value()) << error;
  const auto r = dmpFromJson(dmpToJson(rhythmic->parameters()), &error);
  ASSERT_TRUE(r.has_value()) << error;
  EXPECT_EQ(r->kind, DmpKind::Rhythmic);
  EXPECT_DOUBLE_EQ(r->tau_s, rhythmic->parameters().tau_s);
}

TEST(DmpJson, malformed_text_gives_a_one_line_error_naming_the_problem) {
  std::string error;
  EXPECT_FALSE(dmpFromJson("{\"kind\": \"discrete\",", &error));
  EXPECT_NE(error.find("offset"), std::string::npos) << error;
  EXPECT_FALSE(dmpFromJson("[1, 2]", &error));
  EXPECT_NE(error.find("object"), std::string::npos) << error;
  auto dmp = DiscreteDmp::learnFromDemonstration(drawnStroke(), 10, &error);
  ASSERT_TRUE(dmp.has_value());
  std::string text = dmpToJson(dmp->parameters());
  const auto at = text.find("\"weights_y\": [");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 14, "0.5, ");  // one weight too many
  EXPECT_FALSE(dmpFromJson(text, &error));
  EXPECT_NE(error.find("same length"), std::string::npos) << error;
  std::string wrong_kind = dmpToJson(dmp->parameters());
  wrong_kind.replace(wrong_kind.find("\"discrete\""), 10, "\"wobbly\"");
  EXPECT_FALSE(dmpFromJson(wrong_kind, &error));
  EXPECT_NE(error.find("wobbly"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace bath
