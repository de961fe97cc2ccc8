#include "harness/base/suggest.h"

#include <algorithm>
#include <cctype>

namespace ff {
namespace {

int distance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string suggest(std::string_view word, const std::vector<std::string>& valid) {
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  std::string best;
  int bestD = limit + 1;
  for (const std::string& v : valid) {
    const int d = distance(word, v);
    if (d < bestD) bestD = d, best = v;
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& valid) {
  const std::string s = suggest(word, valid);
  return s.empty() ? "" : "did you mean '" + s + "'? ";
}

std::string join_names(const std::vector<std::string>& names, std::string_view sep) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : std::string(sep)) + n;
  return out;
}

}  // namespace ff
