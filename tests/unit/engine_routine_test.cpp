// The routine file of `bathassist-cli run --routine FILE`.
#include "engine/path_library.h"
#include "engine/routine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace bath {
namespace {

TEST(RoutineJson, ReadsEveryKey) {
  std::string error;
  auto r = parseRoutineJson(
      R"({"path": "sinusoid", "speed_m_s": 0.04, "duration_s": 30, "repetitions": 3, "standoff_m": 0.15,
          "region": "arm"})",
      "r.json", &error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->path_name, "sinusoid");
  EXPECT_FALSE(r->path.empty());
  EXPECT_DOUBLE_EQ(r->speed_m_s, 0.04);
  EXPECT_DOUBLE_EQ(r->duration_s, 30.0);
  EXPECT_EQ(r->repetitions, 3);
  EXPECT_DOUBLE_EQ(r->standoff_m, 0.15);
  EXPECT_EQ(r->region, "arm");
}

TEST(RoutineJson, OnlyThePathIsRequired) {
  std::string error;
  auto r = parseRoutineJson(R"({"path":"sinusoid"})", "r.json", &error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->repetitions, 1);
  EXPECT_DOUBLE_EQ(r->standoff_m, 0.20);
}

TEST(RoutineJson, BadInputGivesOneLineNamingTheFile) {
  const char* cases[][2] = {
      {R"({"speed_m_s": 0.1})", "\"path\""},
      {R"({"path": "nope"})", "unknown path"},
      {R"({"path": "sinusoid", "sped": 1})", "unknown key \"sped\""},
      {R"({"path": "sinusoid", "speed_m_s": "fast"})", "speed_m_s"},
      {R"({"path": "sinusoid", "repetitions": 1.5})", "repetitions"},
      {R"({"path": "sinusoid", "speed_m_s": -1})", "speed_m_s"},
      {R"({"path": "sinusoid",)", "line 1"},
      {"", "expected '{'"},
  };
  for (const auto& c : cases) {
    std::string error;
    EXPECT_FALSE(parseRoutineJson(c[0], "my.json", &error)) << c[0];
    EXPECT_EQ(error.rfind("my.json: ", 0), 0u) << error;
    EXPECT_NE(error.find(c[1]), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

// Written by hand as widgets/routine_document.cpp's routineToJson() writes it (QJsonDocument
// indented output: keys sorted, integers without a decimal point).
constexpr const char* kGuiRoutine = R"({
    "format": "bathassist-routine",
    "path": {
        "name": "raster"
    },
    "region": {
        "preset": "back",
        "rect": [
            40,
            30,
            400,
            380
        ]
    },
    "repetitions": 3,
    "schema_version": 2,
    "sensitive_areas": [
        {
            "angle_rad": 0,
            "centre": [
                0.3,
                0.4
            ],
            "radius_x": 0.08,
            "radius_y": 0.08
        },
        {
            "angle_rad": 0.5,
            "centre": [
                0.7,
                0.7
            ],
            "radius_x": 0.1,
            "radius_y": 0.05
        }
    ],
    "speed_cm_s": 4.5
}
)";

TEST(RoutineJson, ReadsTheGuiRoutineDocument) {
  std::string error;
  auto r = parseRoutineJson(kGuiRoutine, "gui.json", &error);
  ASSERT_TRUE(r) << error;
  // What MainWindow::engineRoutine() hands the engine for the same document.
  auto raster = makeLibraryPath("raster", &error);
  ASSERT_TRUE(raster) << error;
  EXPECT_EQ(r->path_name, "raster");
  ASSERT_EQ(r->path.points().size(), raster->points().size());
  for (std::size_t i = 0; i < raster->points().size(); ++i) EXPECT_EQ(r->path.points()[i], raster->points()[i]) << i;
  EXPECT_DOUBLE_EQ(r->speed_m_s, 0.045);
  EXPECT_DOUBLE_EQ(r->duration_s, 0.0);
  EXPECT_EQ(r->repetitions, 3);
  EXPECT_EQ(r->region, "back");
  EXPECT_EQ(r->region_spec, "rect:40,30,400,380");
  ASSERT_EQ(r->obstacles.size(), 2u);
  EXPECT_EQ(r->obstacles[0].shape, ObstacleShape::Disk);
  EXPECT_EQ(r->obstacles[0].centre, Eigen::Vector2d(0.3, 0.4));
  EXPECT_DOUBLE_EQ(r->obstacles[0].semi_axes.x(), 0.08);
  EXPECT_DOUBLE_EQ(r->obstacles[0].margin, Routine::kSensitiveAreaMargin);
  EXPECT_EQ(r->obstacles[1].shape, ObstacleShape::Ellipse);
  EXPECT_DOUBLE_EQ(r->obstacles[1].semi_axes.x(), 0.1);
  EXPECT_DOUBLE_EQ(r->obstacles[1].semi_axes.y(), 0.05);
  EXPECT_DOUBLE_EQ(r->obstacles[1].angle_rad, 0.5);
  EXPECT_DOUBLE_EQ(r->obstacles[1].margin, Routine::kSensitiveAreaMargin);
}

TEST(RoutineJson, ReadsAGuiDrawingAndAnArmRegion) {
  // A drawn stroke across the square, 40 points over 2 s; the arm preset needs the carer's box.
  std::string points, times;
  for (int i = 0; i < 40; ++i) {
    const double x = 0.1 + 0.8 * i / 39.0;
    points += (i ? ", " : "") + std::string("[") + std::to_string(x) + ", " + std::to_string(0.5 + 0.2 * std::sin(6.0 * x)) + "]";
    times += (i ? ", " : "") + std::to_string(0.05 * i);
  }
  const std::string text = R"({"format": "bathassist-routine", "schema_version": 2,
      "region": {"preset": "left-upper-arm", "rect": [10, 20, 200, 300]},
      "path": {"name": "custom", "drawn_points": [)" + points + R"(], "drawn_times_s": [)" + times + R"(]},
      "sensitive_areas": [], "speed_cm_s": 3, "repetitions": 1})";
  std::string error;
  auto r = parseRoutineJson(text, "drawn.json", &error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->path_name, "custom");
  EXPECT_GT(r->path.points().size(), 10u);
  EXPECT_NEAR(r->path.at(0.0).x(), 0.1, 0.02);
  EXPECT_NEAR(r->path.at(1.0).x(), 0.9, 0.02);
  EXPECT_EQ(r->region, "arm");
  EXPECT_EQ(r->region_spec, "rect:10,20,200,300");
  EXPECT_DOUBLE_EQ(r->speed_m_s, 0.03);
  EXPECT_TRUE(r->obstacles.empty());
}

TEST(RoutineJson, BadGuiDocumentsGiveOneLineNamingTheFile) {
  const char* cases[][2] = {
      {R"({"schema_version": 4, "format": "bathassist-routine"})", "newer version"},
      {R"({"schema_version": 2, "format": "other", "path": {"name": "sinusoid"}})", "\"format\""},
      {R"({"schema_version": 2, "format": "bathassist-routine"})", "\"path\""},
      {R"({"schema_version": 2, "format": "bathassist-routine", "path": {"name": "sinusoid"}, "speed_cm_s": 40})",
       "speed_cm_s"},
      {R"({"schema_version": 2, "format": "bathassist-routine", "path": {"name": "sinusoid"}, "region": {"preset": "face"}})",
       "rect"},
      {R"({"schema_version": 2, "format": "bathassist-routine", "path": {"name": "custom", "drawn_points": [[0.1, 0.2]]}})",
       "drawn"},
      {R"({"schema_version": 2, "format": "bathassist-routine", "path": {"name": "sinusoid"},
           "sensitive_areas": [{"centre": [0.5, 0.5], "radius_x": 0.1}, {"centre": [0.52, 0.5], "radius_x": 0.1}]})",
       "overlap"},
      {R"({"schema_version": 2, "format": "bathassist-routine", "path": {"name": "sinusoid"},
           "sensitive_areas": [{"centre": [1.5, 0.5], "radius_x": 0.1}]})",
       "sensitive_areas"},
      {R"({"schema_version": 2, "format": "bathassist-routine", "path": {"name": "sinusoid"}, "repetitions": 2.5})",
       "repetitions"},
      {"{\"a\": [[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]}", "nested too deeply"},
      {R"({"path": "sinusoid", "path": "raster"})", "twice"},
  };
  for (const auto& c : cases) {
    std::string error;
    EXPECT_FALSE(parseRoutineJson(c[0], "gui.json", &error)) << c[0];
    EXPECT_EQ(error.rfind("gui.json: ", 0), 0u) << error;
    EXPECT_NE(error.find(c[1]), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

// Schema version 3: a wash of steps in order.
constexpr const char* kTwoSteps = R"({"format": "bathassist-routine", "schema_version": 3, "transfer_distance_m": 0.32,
    "steps": [
      {"name": "left of the back", "region": {"spec": "rect:60,80,250,330"}, "path": {"name": "raster"},
       "speed_cm_s": 4, "repetitions": 2, "standoff_m": 0.18,
       "sensitive_areas": [{"centre": [0.5, 0.5], "radius_x": 0.1}]},
      {"region": {"preset": "left-upper-arm", "rect": [300, 80, 420, 300]}, "path": {"name": "sinusoid"},
       "duration_s": 15},
      {"region": {"spec": "box:-0.3,0.3,-0.4,0.4,0.5,1.5", "body": "leg"}, "path": {"name": "spiral"}}
    ]})";

TEST(WashPlanJson, ReadsTheStepsInOrder) {
  std::string error;
  auto plan = parseWashPlanJson(kTwoSteps, "wash.json", &error);
  ASSERT_TRUE(plan) << error;
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_DOUBLE_EQ(plan->transfer_distance_m, 0.32);
  const Routine& a = plan->steps[0];
  EXPECT_EQ(a.step_name, "left of the back");
  EXPECT_EQ(a.region_spec, "rect:60,80,250,330");
  EXPECT_EQ(a.region, "back");
  EXPECT_EQ(a.path_name, "raster");
  EXPECT_DOUBLE_EQ(a.speed_m_s, 0.04);
  EXPECT_EQ(a.repetitions, 2);
  EXPECT_DOUBLE_EQ(a.standoff_m, 0.18);
  EXPECT_EQ(a.obstacles.size(), 1u);
  const Routine& b = plan->steps[1];
  EXPECT_EQ(b.region_spec, "rect:300,80,420,300");
  EXPECT_EQ(b.region, "arm");
  EXPECT_DOUBLE_EQ(b.duration_s, 15.0);
  EXPECT_DOUBLE_EQ(b.standoff_m, 0.20);
  EXPECT_EQ(plan->steps[2].region, "leg");
  EXPECT_EQ(plan->steps[2].path_name, "spiral");
  EXPECT_EQ(describeStep(*plan, 0), "step 1 (left of the back)");
  EXPECT_EQ(describeStep(*plan, 1), "step 2");
  // The one-step reader refuses several steps.
  EXPECT_FALSE(parseRoutineJson(kTwoSteps, "wash.json", &error));
  EXPECT_EQ(error, "wash.json: the routine has 3 steps; one was expected here");
}

TEST(WashPlanJson, OlderVersionsReadAsOneStep) {
  std::string error;
  auto flat = parseWashPlanJson(R"({"path": "sinusoid", "standoff_m": 0.25})", "v1.json", &error);
  ASSERT_TRUE(flat) << error;
  ASSERT_EQ(flat->steps.size(), 1u);
  EXPECT_EQ(flat->steps[0].path_name, "sinusoid");
  EXPECT_GT(flat->transfer_distance_m, 0.25);
  EXPECT_TRUE(flat->validate().empty());
  auto gui = parseWashPlanJson(kGuiRoutine, "v2.json", &error);
  ASSERT_TRUE(gui) << error;
  ASSERT_EQ(gui->steps.size(), 1u);
  EXPECT_EQ(gui->steps[0].region_spec, "rect:40,30,400,380");
}

TEST(WashPlanJson, BadStepsGiveOneLineNamingTheStep) {
  const std::string head = R"({"format": "bathassist-routine", "schema_version": 3, "steps": [{"path": {"name": "raster"}}, )";
  const std::string cases[][2] = {
      {head + R"({"path": {"name": "nope"}}]})", "step 2: "},
      {head + R"({"name": "arm", "path": {"name": "raster"}, "speed_cm_s": 50}]})", "step 2 (arm): \"speed_cm_s\""},
      {head + R"({"path": {"name": "raster"}, "speeed": 1}]})", "step 2: unknown key \"speeed\""},
      {head + R"(7]})", "step 2: must be an object"},
      {head + R"({"path": {"name": "raster"}, "region": {"spec": "rect:1,2"}}]})", "step 2: \"region\""},
      {head + R"({"path": {"name": "raster"}, "region": {"spec": "preset:back", "rect": [1, 2, 3, 4]}}]})", "not both"},
      {head + R"({"path": {"name": "raster"}, "standoff_m": 0.35}]})", "transfer distance 0.30 m is not above the stand-off 0.35 m of step 2"},
      {R"({"format": "bathassist-routine", "schema_version": 3, "steps": []})", "\"steps\" must be a non-empty array"},
      {R"({"format": "bathassist-routine", "schema_version": 3, "transfer_distance_m": 0.1, "steps": [{"path": {"name": "raster"}}, {"path": {"name": "raster"}}]})",
       "transfer distance 0.10 m is not above the stand-off 0.20 m of step 1"},
      {R"({"format": "bathassist-routine", "schema_version": 3, "steps": [{"path": {"name": "raster"}}], "extra": 1})",
       "unknown key \"extra\""},
      {R"({"format": "bathassist-routine", "schema_version": 7, "steps": []})",
       "saved by a newer version of Bath assistant (schema version 7; this version reads up to 3)"},
  };
  for (const auto& c : cases) {
    std::string error;
    EXPECT_FALSE(parseWashPlanJson(c[0], "wash.json", &error)) << c[0];
    EXPECT_EQ(error.rfind("wash.json: ", 0), 0u) << error;
    EXPECT_NE(error.find(c[1]), std::string::npos) << error << " <- " << c[1];
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(RoutineJson, AMissingFileIsReportedByName) {
  std::string error;
  EXPECT_FALSE(loadRoutineFile("/nonexistent/routine.json", &error));
  EXPECT_EQ(error, "/nonexistent/routine.json: cannot be opened");
}

// A carer's drawing: the quarter parabola of the GUI test, at an even pace or with the pen resting
// a while mid-way and at the end (a slow hand, or a busy machine delivering the mouse events late).
std::vector<double> drawingTimes(int n, int rest_at, double rest_s) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(0.01 * i + (i >= rest_at ? rest_s : 0.0));
  return t;
}

TEST(DrawnPath, TheLearnedPathStartsAndEndsWhereTheDrawingDidWhateverItsPace) {
  std::vector<Eigen::Vector2d> drawn;
  for (int i = 0; i <= 40; ++i) {
    const double s = i / 40.0;
    drawn.emplace_back(0.1 + 0.8 * s, 0.2 + 0.6 * s * s);
  }
  drawn.emplace_back(0.9, 0.8);  // the release, where the last move was
  const int n = static_cast<int>(drawn.size());
  for (const auto& [rest_at, rest_s] : std::vector<std::pair<int, double>>{{0, 0.0}, {20, 0.3}, {n - 1, 0.4}, {5, 2.0}}) {
    std::string error;
    const auto path = learnDrawnPath(drawn, drawingTimes(n, rest_at, rest_s), &error);
    ASSERT_TRUE(path) << error;
    const auto& p = path->points();
    EXPECT_LT((p.front() - drawn.front()).norm(), 0.01) << "rest " << rest_s << " s at point " << rest_at;
    EXPECT_LT((p.back() - drawn.back()).norm(), 0.01) << "rest " << rest_s << " s at point " << rest_at;
    // And in between it follows the drawing (every learned point is near the drawn curve).
    double worst = 0.0;
    for (const Eigen::Vector2d& q : p) {
      double nearest = 1e9;
      for (int i = 0; i + 1 < n; ++i) {
        const Eigen::Vector2d a = drawn[i], d = drawn[i + 1] - drawn[i];
        const double u = d.squaredNorm() > 0.0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        nearest = std::min(nearest, (a + u * d - q).norm());
      }
      worst = std::max(worst, nearest);
    }
    EXPECT_LT(worst, 0.03) << "rest " << rest_s << " s at point " << rest_at;
  }
}

}  // namespace
}  // namespace bath
