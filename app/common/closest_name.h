// The nearest of a list of names to a mistyped one, for "unknown option --obstcale; did you mean
// --obstacle?" in both programs (the CLI and the GUI). Header-only: two tiny functions.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace bath {

// Edits (insert, delete, substitute, swap two neighbours) that turn a into b: the optimal string
// alignment distance. A swap counts once because swapped letters are the commonest typo.
inline std::size_t editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

// The candidate closest to `word`, or "" when none is close enough to be a plausible typo: at most
// a third of the word's letters wrong (at least one, at most three), or `word` an unambiguous start
// of the candidate ("--dur" for "--duration"). Ties go to the first candidate.
inline std::string closestName(const std::string& word, const std::vector<std::string>& candidates) {
  std::string prefix_match;
  int prefix_matches = 0;
  for (const std::string& c : candidates) {
    if (word.size() >= 2 && c.size() > word.size() && c.compare(0, word.size(), word) == 0) {
      prefix_match = c;
      ++prefix_matches;
    }
  }
  if (prefix_matches == 1) return prefix_match;
  const std::size_t allowed = std::clamp<std::size_t>(word.size() / 3, 1, 3);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& c : candidates) {
    const std::size_t distance = editDistance(word, c);
    if (distance < best_distance) {
      best = c;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace bath
