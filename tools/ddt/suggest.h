// "Did you mean": the known name closest to a misspelt one, by edit distance.
#ifndef DDT_TOOL_SUGGEST_H
#define DDT_TOOL_SUGGEST_H

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace ddt {

/// Levenshtein distance (insertions, deletions and substitutions of one character).
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// " (did you mean X?)" for the candidate nearest to `word` if it is near enough (at most a third
/// of its characters changed, at least one allowed), else "".
template <class Names> std::string did_you_mean(const std::string& word, const Names& candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best = &candidate;
      best_distance = d;
    }
  }
  return best ? " (did you mean " + *best + "?)" : std::string();
}

} // namespace ddt

#endif // DDT_TOOL_SUGGEST_H
