// Run comparison: expected changes are the ones planted by hand in the two runs below.
#include "harness/report/run_compare.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ff {
namespace {

CaseResult result(const std::string& name, const std::string& backend, Verdict v, double margin = 0.5) {
  CaseResult c;
  c.caseName = name, c.backend = backend, c.verdict = v;
  c.cmp.vertices = LayerResult{true, v != Verdict::Fail, "", margin, v == Verdict::Fail ? 1L : 0L};
  return c;
}

RunResults base() {
  RunResults r;
  for (const char* n : {"a", "b", "c", "d"})
    for (const char* b : {"egl", "osmesa"}) r.cases.push_back(result(n, b, Verdict::Pass));
  return r;
}

TEST(CompareRuns, OnePlantedRegressionIsReportedAlone) {
  const RunResults old = base();
  RunResults now = base();
  now.cases[2] = result("b", "egl", Verdict::Fail, -0.25);  // the regression
  const RunComparison c = compare_runs(old, now);
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].kind, ChangeKind::Regression);
  EXPECT_EQ(c.changes[0].caseName, "b");
  EXPECT_EQ(c.changes[0].backend, "egl");
  EXPECT_EQ(c.regressions, 1);
  EXPECT_EQ(c.unchanged, 7);
  EXPECT_NE(comparison_text(c).find("regression: b [egl] PASS -> FAIL"), std::string::npos);
}

TEST(CompareRuns, FixesNewRemovedChangedAndMargins) {
  RunResults old = base(), now = base();
  old.cases[0] = result("a", "egl", Verdict::Fail, -1);           // fixed now
  now.cases[1] = result("a", "osmesa", Verdict::KnownDeviation);  // changed, not a failure
  now.cases[3].cmp.vertices.worstMargin = 0.5 + 1e-3;             // margin moved beyond 1e-6
  now.cases[4].cmp.vertices.worstMargin = 0.5 + 1e-9;             // within the threshold: unchanged
  now.cases.pop_back();                                           // d [osmesa] removed
  now.cases.push_back(result("e", "egl", Verdict::Pass));         // new
  const RunComparison c = compare_runs(old, now);
  EXPECT_EQ(c.regressions, 0);
  EXPECT_EQ(c.fixes, 1);
  EXPECT_EQ(c.changed, 1);
  EXPECT_EQ(c.margins, 1);
  EXPECT_EQ(c.added, 1);
  EXPECT_EQ(c.removed, 1);
  EXPECT_EQ(c.unchanged, 4);  // 7 matched - fix - changed - margin
  ASSERT_EQ(c.changes.size(), 5u);
  EXPECT_EQ(c.changes[0].kind, ChangeKind::Fix);  // in kind order
  EXPECT_EQ(c.changes[4].kind, ChangeKind::Removed);
  EXPECT_EQ(c.changes[4].caseName + c.changes[4].backend, "dosmesa");
}

TEST(CompareRuns, DuplicateInOneRunIsAnError) {
  RunResults r = base();
  r.cases.push_back(r.cases[0]);
  EXPECT_THROW(compare_runs(base(), r), std::invalid_argument);
}

}  // namespace
}  // namespace ff
