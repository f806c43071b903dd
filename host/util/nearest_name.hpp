// "Did you mean …?" for a misspelt option, value or command: the known name
// closest to a word by edit distance (optimal string alignment: insert,
// delete, substitute, swap two neighbours, each 1), when it is close
// enough to be what was meant: at most 1 edit in words of 2 to 4 letters
// (leading dashes not counted), 2 up to 8, 3 beyond, none for a single
// letter. A word that is a prefix of exactly one
// name, or that a name is a prefix of (--size vs --sizes), also matches.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

namespace vkrt {

inline size_t edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

// The known name meant by `word`, or "" when none is close (see above).
// Leading dashes count as characters, so "-size" finds "--size".
inline std::string nearest_name(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  size_t best_distance = SIZE_MAX;
  for (const std::string& name : names) {
    size_t d = edit_distance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  const size_t letters = word.size() - std::min(word.find_first_not_of('-'), word.size());
  const size_t allowed = letters <= 4 ? 1 : letters <= 8 ? 2 : 3;
  // A single letter ("-x") is too short to guess from.
  if (!best.empty() && letters >= 2 && best_distance <= allowed && best_distance < word.size()) return best;
  std::string prefixed;
  size_t matches = 0;
  for (const std::string& name : names)
    if (word.size() >= 3 && (name.rfind(word, 0) == 0 || word.rfind(name, 0) == 0) && name.size() >= 3) {
      prefixed = name;
      ++matches;
    }
  return matches == 1 ? prefixed : "";
}

// "did you mean X? " or "".
inline std::string did_you_mean(const std::string& word, const std::vector<std::string>& names) {
  std::string n = nearest_name(word, names);
  return n.empty() ? "" : "did you mean " + n + "? ";
}

// The one message for a name not in a list: "unknown WHAT 'word' (did you
// mean X? known: a, b, c)".
inline std::string unknown_name_message(const std::string& what, const std::string& word,
                                        const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  return "unknown " + what + " '" + word + "' (" + did_you_mean(word, names) + "known: " + known + ")";
}

}  // namespace vkrt
