// What of the routine's path was washed, in the carer's words and the current language: the
// status line, the progress bar and the session browser say it the same way. Rounding never
// flatters: "washed" is rounded down and what was left out up, so nothing skipped ever shows as
// "100 % washed".
#pragma once

#include "engine/wash_tally.h"

#include <QString>

namespace bath {

int washedPercent(const WashTally& tally);
int lostPercent(const WashTally& tally, WashLoss why);
// A region preset's name inside a sentence: lower case, except in German, where nouns keep their
// capital ("back", "left upper arm"); empty for a preset that is not in the list.
QString presetNameInSentence(const QString& preset);
// The same with its article ("the back"), or "the area" for a preset that is not in the list.
QString regionNameInSentence(const QString& preset);
// "19 % skipped (the camera could not see the lower part of the back); 5 % gone round the
// sensitive areas" — empty when everything was washed.
QString lossesText(const WashTally& tally, const QString& region_preset);
// The progress bar's text: "62 % washed" or "62 % washed · 19 % left out".
QString progressBarText(const WashTally& tally);
// The state line at the end: "Finished: 81 % of the path washed; 19 % skipped (…). The arm is
// holding still."
QString finishedText(const WashTally& tally, const QString& region_preset);

}  // namespace bath
