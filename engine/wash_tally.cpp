#include "engine/wash_tally.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace bath {

std::string describeTally(const WashTally& tally) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.0f %% of the path washed", std::floor(100.0 * tally.washed + 1e-9));
  std::string text = buf;
  static constexpr const char* kWhy[] = {
      "skipped, the camera could not see it",
      "gone round, the camera could not see it",
      "gone round sensitive areas",
  };
  for (int i = 0; i < static_cast<int>(WashLoss::kCount); ++i) {
    const double f = tally.lost[i];
    if (!(f > 1e-6)) continue;
    const Eigen::Vector2d at = tally.where(static_cast<WashLoss>(i));
    std::snprintf(buf, sizeof buf, "; %.0f %% %s (around canonical (%.2f, %.2f))", std::ceil(100.0 * f - 1e-9), kWhy[i],
                  at.x(), at.y());
    text += buf;
  }
  return text;
}

namespace {
constexpr const char* kFieldNames[] = {"skipped_unseen", "gone_round_unseen", "gone_round_sensitive"};
}

std::string tallyFields(const WashTally& tally) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "washed=%.4f", tally.washed);
  std::string text = buf;
  for (int i = 0; i < static_cast<int>(WashLoss::kCount); ++i) {
    std::snprintf(buf, sizeof buf, " %s=%.4f", kFieldNames[i], tally.lost[i]);
    text += buf;
    if (tally.lost[i] > 0.0) {
      const Eigen::Vector2d at = tally.where(static_cast<WashLoss>(i));
      std::snprintf(buf, sizeof buf, "@%.3f,%.3f", at.x(), at.y());
      text += buf;
    }
  }
  return text;
}

bool parseTallyFields(const std::string& text, WashTally* tally) {
  const std::size_t start = text.find("washed=");
  if (start == std::string::npos || !tally) return false;
  WashTally t;
  const auto number = [&](const std::string& key, double* value, Eigen::Vector2d* at) {
    const std::size_t k = text.find(key + "=", start);
    if (k == std::string::npos) return false;
    const char* p = text.c_str() + k + key.size() + 1;
    char* end = nullptr;
    *value = std::strtod(p, &end);
    if (end == p || !std::isfinite(*value) || *value < 0.0 || *value > 1.0 + 1e-6) return false;
    if (at && *end == '@') {
      const char* q = end + 1;
      const double x = std::strtod(q, &end);
      if (end != q && *end == ',') {
        const char* r = end + 1;
        const double y = std::strtod(r, &end);
        if (end != r && std::isfinite(x) && std::isfinite(y)) *at = Eigen::Vector2d(x, y);
      }
    }
    return true;
  };
  if (!number("washed", &t.washed, nullptr)) return false;
  for (int i = 0; i < static_cast<int>(WashLoss::kCount); ++i) {
    Eigen::Vector2d at = Eigen::Vector2d::Constant(0.5);
    if (!number(kFieldNames[i], &t.lost[i], &at)) return false;
    t.lost_at[i] = t.lost[i] * at;
  }
  *tally = t;
  return true;
}

}  // namespace bath
