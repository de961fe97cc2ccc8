#include "harness/base/suggest.h"

#include <algorithm>
#include <cctype>

namespace ff {
namespace {

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];  // row[i-1][j-1]
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest_name(std::string_view word, std::span<const std::string_view> candidates) {
  const std::string w = upper(word);
  const std::size_t limit = std::max<std::size_t>(2, w.size() / 2);
  std::string best;
  std::size_t bestDist = limit + 1;
  for (std::string_view c : candidates) {
    std::size_t d;
    if (w.size() >= 3 && c.size() >= w.size() && upper(c.substr(0, w.size())) == w) {
      d = c.size() == w.size() ? 0 : 1;  // an abbreviation counts as 1 edit (the word itself as 0)
    } else {
      // The distance is at least the difference in length: a candidate that cannot beat the best
      // so far is skipped without the O(|w|·|c|) table (hints are built for every bad token).
      const std::size_t lengthGap = c.size() > w.size() ? c.size() - w.size() : w.size() - c.size();
      if (lengthGap >= bestDist) continue;
      d = edit_distance(w, upper(c));
    }
    if (d < bestDist) bestDist = d, best = std::string(c);
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& valid) {
  const std::vector<std::string_view> views(valid.begin(), valid.end());
  const std::string s = nearest_name(word, views);
  return s.empty() ? "" : "did you mean '" + s + "'? ";
}

std::string join_names(const std::vector<std::string>& names, std::string_view sep) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : std::string(sep)) + n;
  return out;
}

}  // namespace ff
