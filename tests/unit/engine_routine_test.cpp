// The routine file of `bathassist-cli run --routine FILE`.
#include "engine/routine.h"

#include <gtest/gtest.h>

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

TEST(RoutineJson, AMissingFileIsReportedByName) {
  std::string error;
  EXPECT_FALSE(loadRoutineFile("/nonexistent/routine.json", &error));
  EXPECT_EQ(error, "/nonexistent/routine.json: cannot be opened");
}

}  // namespace
}  // namespace bath
