#include "harness/explore/reducer.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <vector>

#include "harness/explore/generator.h"

namespace ff::explore {
namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    l = l.substr(0, l.find('#'));
    size_t a = l.find_first_not_of(" \t\r"), b = l.find_last_not_of(" \t\r");
    if (a == std::string::npos) continue;
    l = l.substr(a, b - a + 1);
    if (l.rfind("@title", 0) == 0 || l.rfind("@tags", 0) == 0) continue;
    out.push_back(l);
  }
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

std::string unwords(const std::vector<std::string>& w) {
  std::string s;
  for (const std::string& x : w) s += (s.empty() ? "" : " ") + x;
  return s;
}

// Smaller is simpler: 0, then 1, then -1, then by length, then by magnitude.
std::pair<int, double> complexity(const std::string& t, double v) {
  if (v == 0) return {0, 0};
  if (v == 1) return {1, 0};
  if (v == -1) return {2, 0};
  return {3 + static_cast<int>(t.size()), std::fabs(v)};
}

class Reducer {
 public:
  Reducer(const TextPredicate& valid, const TextPredicate& interesting, const ReduceOptions& opt, ReduceStats& st)
      : valid_(valid), interesting_(interesting), opt_(opt), st_(st), start_(std::chrono::steady_clock::now()) {}

  bool out_of_budget() {
    double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (st_.tests >= opt_.maxTests || el > opt_.maxSeconds) st_.budgetHit = true;
    return st_.budgetHit;
  }

  // Tests a candidate; true (and it becomes current) when it is valid and interesting.
  bool accept(std::vector<std::string>& cur, std::vector<std::string> cand) {
    if (out_of_budget()) return false;
    std::string text = join(cand);
    if (!seen_.insert(text).second) return false;
    if (!valid_(text)) return false;
    ++st_.tests;
    if (!interesting_(text)) return false;
    ++st_.kept;
    cur = std::move(cand);
    return true;
  }

  bool drop_blocks(std::vector<std::string>& cur) {
    bool changed = false;
    for (size_t i = cur.size(); i-- > 0;) {
      if (i >= cur.size() || cur[i].rfind("Begin", 0) != 0) continue;
      size_t j = i;
      while (j < cur.size() && cur[j] != "End") ++j;
      if (j == cur.size()) continue;
      std::vector<std::string> cand(cur.begin(), cur.begin() + i);
      cand.insert(cand.end(), cur.begin() + j + 1, cur.end());
      changed |= accept(cur, std::move(cand));
    }
    return changed;
  }

  // ddmin's "reduce to complement" over the removable lines (every line but @size and @expect).
  bool ddmin(std::vector<std::string>& cur) {
    bool changed = false;
    for (size_t chunk = std::max<size_t>(1, cur.size() / 2);; chunk /= 2) {
      for (size_t start = 0; start < cur.size() && !out_of_budget();) {
        std::vector<std::string> cand;
        bool removedAny = false;
        for (size_t k = 0; k < cur.size(); ++k) {
          bool inChunk = k >= start && k < start + chunk && cur[k][0] != '@';
          if (inChunk)
            removedAny = true;
          else
            cand.push_back(cur[k]);
        }
        if (removedAny && accept(cur, std::move(cand)))
          changed = true;  // same start: the next chunk slid in
        else
          start += chunk;
      }
      if (chunk == 1 || out_of_budget()) break;
    }
    return changed;
  }

  bool simplify_numbers(std::vector<std::string>& cur) {
    bool changed = false;
    for (size_t i = 0; i < cur.size() && !out_of_budget(); ++i) {
      if (cur[i][0] == '@') continue;
      std::vector<std::string> w = words(cur[i]);
      for (size_t k = 1; k < w.size(); ++k)
        for (const std::string& s : simpler_numbers(w[k])) {
          std::vector<std::string> w2 = w;
          w2[k] = s;
          std::vector<std::string> cand = cur;
          cand[i] = unwords(w2);
          if (accept(cur, std::move(cand))) {
            w = std::move(w2);
            changed = true;
            break;
          }
        }
    }
    return changed;
  }

  bool shrink_size(std::vector<std::string>& cur) {
    bool changed = false;
    for (size_t i = 0; i < cur.size(); ++i) {
      std::vector<std::string> w = words(cur[i]);
      if (w.size() != 3 || w[0] != "@size") continue;
      int W = std::atoi(w[1].c_str()), H = std::atoi(w[2].c_str());
      for (int target : {4, 8, 16, 32}) {
        if (target * target >= W * H) break;
        std::vector<std::string> cand = cur;
        cand[i] = "@size " + std::to_string(std::min(W, target)) + " " + std::to_string(std::min(H, target));
        if (accept(cur, std::move(cand))) {
          changed = true;
          break;
        }
      }
    }
    return changed;
  }

 private:
  const TextPredicate& valid_;
  const TextPredicate& interesting_;
  const ReduceOptions& opt_;
  ReduceStats& st_;
  std::chrono::steady_clock::time_point start_;
  std::set<std::string> seen_;
};

}  // namespace

std::vector<std::string> simpler_numbers(const std::string& t) {
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v)) return {};
  auto have = complexity(t, v);
  std::vector<std::string> out;
  std::set<std::string> dup;
  std::vector<double> c = {0, 1, -1, std::trunc(v), std::round(v)};
  for (double scale : {10.0, 100.0, 1000.0}) c.push_back(std::round(v * scale) / scale);
  for (double x : c) {
    if (!std::isfinite(x) || std::fabs(x) > 3.4e38) continue;
    std::string s = format_number(static_cast<float>(x));
    if (complexity(s, x) < have && dup.insert(s).second) out.push_back(s);
  }
  return out;
}

int count_calls(const std::string& text) {
  int n = 0;
  for (const std::string& l : split_lines(text))
    if (l[0] != '@') ++n;
  return n;
}

std::string reduce_case(const std::string& text, const TextPredicate& valid, const TextPredicate& interesting,
                        const ReduceOptions& opt, ReduceStats* statsOut) {
  ReduceStats st;
  st.callsBefore = count_calls(text);
  std::vector<std::string> cur = split_lines(text);
  // Comments and titles are gone; if that alone changes the verdict, reduce the original lines as they are.
  Reducer r(valid, interesting, opt, st);
  if (!valid(join(cur)) || !interesting(join(cur))) {
    std::istringstream in(text);
    cur.clear();
    for (std::string l; std::getline(in, l);) cur.push_back(l);
  }
  for (bool changed = true; changed && !r.out_of_budget();) {
    changed = r.drop_blocks(cur);
    changed |= r.ddmin(cur);
    changed |= r.simplify_numbers(cur);
    changed |= r.shrink_size(cur);
  }
  std::string out = join(cur);
  st.callsAfter = count_calls(out);
  if (statsOut) *statsOut = st;
  return out;
}

}  // namespace ff::explore
