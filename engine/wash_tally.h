// What became of a routine's path: the part the tool washed, and the parts it left out and why.
// Every figure is a fraction of the whole routine's path length (all repetitions), so "washed"
// can only reach 1 when nothing was skipped or gone round. The motion source keeps the tally; the
// engine publishes it in each snapshot, and the GUI, the sessions and `run` report it.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <string>

namespace bath {

// Why a stretch of the path was not washed.
enum class WashLoss : int {
  Unseen = 0,  // skipped: the camera could not see it (the plan moved on with the arm held, or jumped)
  UnseenDetour,  // gone round: a patch the camera could not see, avoided like a sensitive area
  Sensitive,     // gone round: a sensitive area the carer marked
  kCount
};

struct WashTally {
  double washed = 0.0;
  double lost[static_cast<int>(WashLoss::kCount)] = {};
  // Length-weighted sum of the canonical points of each loss: where it happened (see where()).
  Eigen::Vector2d lost_at[static_cast<int>(WashLoss::kCount)] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                                                 Eigen::Vector2d::Zero()};

  double lostTo(WashLoss why) const { return lost[static_cast<int>(why)]; }
  // Everything not washed: skipped and gone round.
  double notWashed() const {
    double sum = 0.0;
    for (double f : lost) sum += f;
    return sum;
  }
  // The part of the routine accounted for so far (washed or not): 1 at the end of a routine.
  double accounted() const { return washed + notWashed(); }
  // The mean canonical point of a loss (0.5, 0.5 when there is none).
  Eigen::Vector2d where(WashLoss why) const {
    const double f = lostTo(why);
    return f > 0.0 ? Eigen::Vector2d(lost_at[static_cast<int>(why)] / f) : Eigen::Vector2d::Constant(0.5);
  }
  // The biggest reason for what was not washed.
  WashLoss mainLoss() const {
    int best = 0;
    for (int i = 1; i < static_cast<int>(WashLoss::kCount); ++i)
      if (lost[i] > lost[best]) best = i;
    return static_cast<WashLoss>(best);
  }

  // Adds `other` scaled by `weight` (a step's share of a wash).
  void add(const WashTally& other, double weight) {
    washed += weight * other.washed;
    for (int i = 0; i < static_cast<int>(WashLoss::kCount); ++i) {
      lost[i] += weight * other.lost[i];
      lost_at[i] += weight * other.lost_at[i];
    }
  }
  void addWashed(double fraction) {
    if (fraction > 0.0) washed += fraction;
  }
  void addLost(WashLoss why, double fraction, const Eigen::Vector2d& at) {
    if (!(fraction > 0.0)) return;
    lost[static_cast<int>(why)] += fraction;
    lost_at[static_cast<int>(why)] += fraction * at;
  }
};

// One line for logs and session events, e.g. "81 % of the path washed; 19 % skipped, the camera
// could not see it (around canonical (0.50, 0.85))".
std::string describeTally(const WashTally& tally);
// The same as fields a program reads back ("washed=0.8100 skipped_unseen=0.1900
// gone_round_unseen=0.0000 gone_round_sensitive=0.0000", each with "@x,y" of where when not zero),
// e.g. after a session's end reason ("completed; washed=...").
std::string tallyFields(const WashTally& tally);
// Reads tallyFields() text found anywhere in `text`; false when there is none.
bool parseTallyFields(const std::string& text, WashTally* tally);

}  // namespace bath
