#include "widgets/wash_summary.h"

#include "widgets/routine_panel.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>

#include <algorithm>

#include <cmath>

namespace bath {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("bath", text); }

// Where on the area a loss lay, from its canonical y (0 = the top of the area).
QString partOf(double canonical_y, const QString& region) {
  if (canonical_y < 1.0 / 3.0) return tr("the upper part of %1").arg(region);
  if (canonical_y > 2.0 / 3.0) return tr("the lower part of %1").arg(region);
  return tr("the middle of %1").arg(region);
}

}  // namespace

int washedPercent(const WashTally& tally) {
  return static_cast<int>(std::floor(100.0 * std::clamp(tally.washed, 0.0, 1.0) + 1e-6));
}

int lostPercent(const WashTally& tally, WashLoss why) {
  const double f = std::clamp(tally.lostTo(why), 0.0, 1.0);
  return f > 1e-6 ? static_cast<int>(std::ceil(100.0 * f - 1e-6)) : 0;
}

QString presetNameInSentence(const QString& preset) {
  const bool keep_case = QLocale().language() == QLocale::German;
  for (const auto& p : RoutinePanel::regionPresets())
    if (p.first == preset) return keep_case ? p.second : p.second.toLower();
  return {};
}

QString regionNameInSentence(const QString& preset) {
  const QString name = presetNameInSentence(preset);
  return name.isEmpty() ? tr("the area") : tr("the %1").arg(name);
}

QString lossesText(const WashTally& tally, const QString& region_preset) {
  const QString region = regionNameInSentence(region_preset);
  QStringList parts;
  if (const int p = lostPercent(tally, WashLoss::Unseen))
    parts << tr("%L1 % skipped (the camera could not see %2)").arg(p).arg(partOf(tally.where(WashLoss::Unseen).y(), region));
  if (const int p = lostPercent(tally, WashLoss::UnseenDetour))
    parts << tr("%L1 % gone round (the camera could not see %2)")
                 .arg(p)
                 .arg(partOf(tally.where(WashLoss::UnseenDetour).y(), region));
  if (const int p = lostPercent(tally, WashLoss::Sensitive)) parts << tr("%L1 % gone round the sensitive areas").arg(p);
  return parts.join(QStringLiteral("; "));
}

QString progressBarText(const WashTally& tally) {
  // Rounded up as a whole (not part by part), so washed and left out add up to 100 at the end.
  const double not_washed = std::clamp(tally.notWashed(), 0.0, 1.0);
  const int left_out = not_washed > 1e-6 ? static_cast<int>(std::ceil(100.0 * not_washed - 1e-6)) : 0;
  if (left_out == 0) return tr("%L1 % washed").arg(washedPercent(tally));
  return tr("%L1 % washed · %L2 % left out").arg(washedPercent(tally)).arg(left_out);
}

QString finishedText(const WashTally& tally, const QString& region_preset) {
  const QString losses = lossesText(tally, region_preset);
  if (losses.isEmpty())
    return tr("Finished: %L1 % of the path washed. The arm is holding still.").arg(washedPercent(tally));
  return tr("Finished: %L1 % of the path washed; %2. The arm is holding still.").arg(washedPercent(tally)).arg(losses);
}

}  // namespace bath
