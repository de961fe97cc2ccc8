// How badly a result failed: the order of the report's tables and of `--baseline` comparisons.
// Verdicts are taken from judge/verdict.h's list (verdict_name), so a verdict added there slots
// in without an edit here: a failure verdict not named below goes after the named failures, any
// other non-PASS verdict after KNOWN-DEVIATION; PASS and UNSUPPORTED are "the rest".
#pragma once
#include <string>
#include <vector>

#include "harness/report/results.h"

namespace ff {

// Every verdict of the enumeration, in the report's order: FAIL, CRASH, TIMEOUT, BAD-OUTPUT,
// UNEXPECTED-PASS, (other failures), KNOWN-DEVIATION, (other non-PASS), UNSUPPORTED, PASS.
const std::vector<Verdict>& verdicts_in_report_order();
// Position in that order (0 = worst).
int verdict_rank(Verdict v);
// Shown in the first table (everything but PASS and UNSUPPORTED).
bool verdict_is_problem(Verdict v);

// The smallest margin to tolerance over the layers that ran (negative: failed by that much);
// +∞ when none ran. A NaN margin counts as −∞.
double worst_margin(const CaseResult& c);

// Badness over all layers, ≥ 0, 0 for a result whose layers all passed: for each failed layer
// 1 + log10(1 + excess), excess being the layer's worst overshoot in units of its bound
// (vertices and colour: −worstMargin / bound; image: −worstMargin in 1/255 steps; coverage: the
// number of wrong pixels). So two failed layers outrank one, and within one layer a larger
// overshoot ranks higher. A NaN or infinite overshoot counts as 1e6 bounds.
double badness(const CaseResult& c);

// The report's order: verdict rank, then badness (larger first), then case name, then backend.
bool worse_than(const CaseResult& a, const CaseResult& b);
// Indices of r.cases in that order.
std::vector<size_t> severity_order(const std::vector<CaseResult>& cases);

}  // namespace ff
