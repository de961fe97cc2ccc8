#include "harness/report/severity.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string_view>
#include <tuple>

namespace ff {
namespace {

// Verdicts by name, so the list below reads like the order; a name the enumeration lacks
// is skipped, a verdict this list lacks is placed by verdict_is_failure.
constexpr std::string_view kFailureOrder[] = {"FAIL", "CRASH", "TIMEOUT", "BAD-OUTPUT", "UNEXPECTED-PASS"};
constexpr std::string_view kRestOrder[] = {"UNSUPPORTED", "PASS"};

std::vector<Verdict> enumerate_verdicts() {
  std::vector<Verdict> all;
  // The enumeration is dense from 0; verdict_name answers "?" past its end.
  for (int i = 0; i < 64 && verdict_name(static_cast<Verdict>(i)) != "?"; ++i) all.push_back(static_cast<Verdict>(i));
  return all;
}

std::vector<Verdict> build_order() {
  const std::vector<Verdict> all = enumerate_verdicts();
  std::vector<Verdict> o;
  auto take = [&](std::string_view name) {
    for (Verdict v : all)
      if (verdict_name(v) == name && std::find(o.begin(), o.end(), v) == o.end()) o.push_back(v);
  };
  auto named = [&](Verdict v) {
    const std::string_view n = verdict_name(v);
    return std::find(std::begin(kFailureOrder), std::end(kFailureOrder), n) != std::end(kFailureOrder) ||
           std::find(std::begin(kRestOrder), std::end(kRestOrder), n) != std::end(kRestOrder) || n == "KNOWN-DEVIATION";
  };
  for (std::string_view n : kFailureOrder) take(n);
  for (Verdict v : all)
    if (!named(v) && verdict_is_failure(v)) o.push_back(v);
  take("KNOWN-DEVIATION");
  for (Verdict v : all)
    if (!named(v) && !verdict_is_failure(v)) o.push_back(v);
  for (std::string_view n : kRestOrder) take(n);
  return o;
}

double excess_score(double excess) {
  if (!std::isfinite(excess)) excess = 1e6;
  return 1 + std::log10(1 + std::max(excess, 0.0));
}

}  // namespace

const std::vector<Verdict>& verdicts_in_report_order() {
  static const std::vector<Verdict> order = build_order();
  return order;
}

int verdict_rank(Verdict v) {
  const auto& o = verdicts_in_report_order();
  return static_cast<int>(std::find(o.begin(), o.end(), v) - o.begin());
}

bool verdict_is_problem(Verdict v) {
  const std::string_view n = verdict_name(v);
  return n != "PASS" && n != "UNSUPPORTED";
}

double worst_margin(const CaseResult& c) {
  double m = INFINITY;
  for (const LayerResult* l : c.cmp.layers())
    if (l->ran) m = std::isnan(l->worstMargin) ? -INFINITY : std::min(m, l->worstMargin);
  return m;
}

double badness(const CaseResult& c) {
  double b = 0;
  const CompareResult& k = c.cmp;
  auto relative = [](double margin, double bound) { return bound > 0 ? -margin / bound : -margin * 255.0; };
  if (k.vertices.ran && !k.vertices.pass) {
    // The worst failing row relative to its own bound (rows mix colour, position and depth).
    double e = 0;
    for (const VertexRow& r : k.rows)
      if (!r.pass) e = std::max(e, std::isnan(r.margin) ? INFINITY : relative(r.margin, r.bound));
    b += excess_score(e);
  }
  if (k.coverage.ran && !k.coverage.pass) b += excess_score(static_cast<double>(k.coverage.failures));
  if (k.color.ran && !k.color.pass) b += excess_score(relative(k.color.worstMargin, c.bounds.pixelColor));
  if (k.image.ran && !k.image.pass) b += excess_score(-k.image.worstMargin);
  return b;
}

bool worse_than(const CaseResult& a, const CaseResult& b) {
  const int ra = verdict_rank(a.verdict), rb = verdict_rank(b.verdict);
  if (ra != rb) return ra < rb;
  const double ba = badness(a), bb = badness(b);
  if (ba != bb) return ba > bb;
  return std::tie(a.caseName, a.backend) < std::tie(b.caseName, b.backend);
}

std::vector<size_t> severity_order(const std::vector<CaseResult>& cases) {
  std::vector<size_t> idx(cases.size());
  std::iota(idx.begin(), idx.end(), size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](size_t x, size_t y) { return worse_than(cases[x], cases[y]); });
  return idx;
}

}  // namespace ff
