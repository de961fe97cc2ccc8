// The report's order. Expected values: the verdict order and badness worked by hand
// (1 + log10(1 + overshoot in bounds) per failed layer).
#include "harness/report/severity.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ff {
namespace {

TEST(Severity, VerdictOrderCoversTheWholeEnumeration) {
  const auto& o = verdicts_in_report_order();
  ASSERT_GE(o.size(), 8u);
  EXPECT_EQ(verdict_name(o[0]), "FAIL");
  EXPECT_EQ(verdict_name(o[1]), "CRASH");
  EXPECT_EQ(verdict_name(o[2]), "TIMEOUT");
  EXPECT_EQ(verdict_name(o[3]), "BAD-OUTPUT");
  EXPECT_EQ(verdict_name(o[4]), "UNEXPECTED-PASS");
  EXPECT_EQ(verdict_name(o.back()), "PASS");
  EXPECT_LT(verdict_rank(Verdict::UnexpectedPass), verdict_rank(Verdict::KnownDeviation));
  for (int i = 0; verdict_name(static_cast<Verdict>(i)) != "?"; ++i)  // each verdict has a place
    EXPECT_LT(verdict_rank(static_cast<Verdict>(i)), static_cast<int>(o.size()));
  EXPECT_FALSE(verdict_is_problem(Verdict::Pass));
  EXPECT_FALSE(verdict_is_problem(Verdict::Unsupported));
  EXPECT_TRUE(verdict_is_problem(Verdict::KnownDeviation));
}

TEST(Severity, BadnessCountsFailedLayersAndOvershoot) {
  CaseResult pass;
  pass.cmp.vertices = LayerResult{true, true, "", 0.01, 0};
  EXPECT_EQ(badness(pass), 0);
  CaseResult cov = pass;  // a coverage-only failure: 9 wrong pixels -> 1 + log10(10) = 2
  cov.cmp.coverage = LayerResult{true, false, "", 0.01, 9};
  EXPECT_DOUBLE_EQ(badness(cov), 2.0);
  EXPECT_DOUBLE_EQ(worst_margin(cov), 0.01);  // why margin alone misleads
  CaseResult col;                             // colour over by 9 bounds: margin -9 * 0.5 -> 1 + log10(10) = 2
  col.bounds.pixelColor = 0.5;
  col.cmp.color = LayerResult{true, false, "", -4.5, 3};
  EXPECT_DOUBLE_EQ(badness(col), 2.0);
  CaseResult both = cov;  // two failed layers outrank one
  both.bounds.pixelColor = 0.5;
  both.cmp.color = col.cmp.color;
  EXPECT_DOUBLE_EQ(badness(both), 4.0);
  CaseResult vtx;  // a vertex row 0.75 past a bound of 0.25: overshoot 3 -> 1 + log10(4)
  vtx.cmp.vertices = LayerResult{true, false, "", -0.75, 1};
  vtx.cmp.rows = {VertexRow{0, 0, "x", 1, 2, 1, 0.25, -0.75, false}};
  EXPECT_DOUBLE_EQ(badness(vtx), 1 + std::log10(4.0));
}

TEST(Severity, OrderIsVerdictThenBadnessThenName) {
  std::vector<CaseResult> v(4);
  v[0].caseName = "z", v[0].verdict = Verdict::Pass;
  v[1].caseName = "a", v[1].verdict = Verdict::KnownDeviation;
  v[2].caseName = "m", v[2].verdict = Verdict::Fail;
  v[2].cmp.coverage = LayerResult{true, false, "", 0, 1};  // badness 1 + log10 2
  v[3].caseName = "n", v[3].verdict = Verdict::Fail;
  v[3].cmp.coverage = LayerResult{true, false, "", 0, 99};  // badness 3: first
  EXPECT_EQ(severity_order(v), (std::vector<size_t>{3, 2, 1, 0}));
}

}  // namespace
}  // namespace ff
