#include "harness/report/run_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <tuple>

#include "harness/report/severity.h"

namespace ff {
namespace {

using Key = std::pair<std::string, std::string>;

std::map<Key, const CaseResult*> index_of(const RunResults& r, const char* which) {
  std::map<Key, const CaseResult*> m;
  for (const CaseResult& c : r.cases)
    if (!m.emplace(Key{c.caseName, c.backend}, &c).second)
      throw std::invalid_argument(std::string("compare: ") + c.caseName + " [" + c.backend + "] appears twice in the " +
                                  which + " run");
  return m;
}

bool margin_moved(double a, double b, double threshold) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) != std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a != b;
  return std::fabs(a - b) > threshold;
}

}  // namespace

std::string_view change_kind_name(ChangeKind k) {
  switch (k) {
    case ChangeKind::Regression: return "regression";
    case ChangeKind::Fix: return "fix";
    case ChangeKind::Changed: return "changed";
    case ChangeKind::Margin: return "margin";
    case ChangeKind::New: return "new";
    case ChangeKind::Removed: return "removed";
  }
  return "?";
}

RunComparison compare_runs(const RunResults& oldRun, const RunResults& newRun, double marginThreshold) {
  const auto olds = index_of(oldRun, "baseline"), news = index_of(newRun, "new");
  RunComparison out;
  for (auto& [key, n] : news) {
    RunChange ch{ChangeKind::New,  key.first, key.second, "", std::string(verdict_name(n->verdict)), 0,
                 worst_margin(*n), n->message};
    auto it = olds.find(key);
    if (it == olds.end()) {
      ++out.added;
      out.changes.push_back(ch);
      continue;
    }
    const CaseResult& o = *it->second;
    ch.oldVerdict = std::string(verdict_name(o.verdict));
    ch.oldMargin = worst_margin(o);
    const bool wasBad = verdict_is_failure(o.verdict), isBad = verdict_is_failure(n->verdict);
    if (!wasBad && isBad)
      ch.kind = ChangeKind::Regression, ++out.regressions;
    else if (wasBad && !isBad)
      ch.kind = ChangeKind::Fix, ++out.fixes;
    else if (o.verdict != n->verdict)
      ch.kind = ChangeKind::Changed, ++out.changed;
    else if (margin_moved(ch.oldMargin, ch.newMargin, marginThreshold))
      ch.kind = ChangeKind::Margin, ++out.margins;
    else {
      ++out.unchanged;
      continue;
    }
    out.changes.push_back(ch);
  }
  for (auto& [key, o] : olds)
    if (!news.count(key)) {
      ++out.removed;
      out.changes.push_back(RunChange{ChangeKind::Removed, key.first, key.second, std::string(verdict_name(o->verdict)),
                                      "", worst_margin(*o), 0, o->message});
    }
  std::stable_sort(out.changes.begin(), out.changes.end(), [](const RunChange& a, const RunChange& b) {
    return std::tie(a.kind, a.caseName, a.backend) < std::tie(b.kind, b.caseName, b.backend);
  });
  return out;
}

std::string comparison_text(const RunComparison& c) {
  std::string t;
  char buf[96];
  for (const RunChange& ch : c.changes) {
    t += std::string(change_kind_name(ch.kind)) + ": " + ch.caseName + " [" + ch.backend + "] ";
    t += (ch.oldVerdict.empty() ? "-" : ch.oldVerdict) + " -> " + (ch.newVerdict.empty() ? "-" : ch.newVerdict);
    if (ch.kind == ChangeKind::Margin) {
      std::snprintf(buf, sizeof buf, " (margin %.6g -> %.6g)", ch.oldMargin, ch.newMargin);
      t += buf;
    }
    t += "\n";
  }
  std::snprintf(buf, sizeof buf, "%ld regression(s), %ld fix(es), %ld changed, %ld margin(s) moved, ", c.regressions,
                c.fixes, c.changed, c.margins);
  t += buf;
  std::snprintf(buf, sizeof buf, "%ld new, %ld removed, %ld unchanged\n", c.added, c.removed, c.unchanged);
  return t + buf;
}

}  // namespace ff
