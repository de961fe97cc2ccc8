// Size budget (issue 15 item 2): a PASS keeps its few closest rows, other verdicts keep failing rows
// first up to the cap.
#include "harness/run/budget.h"

#include <gtest/gtest.h>

namespace ff {
namespace {

CaseResult with_rows(Verdict v, std::size_t n) {
  CaseResult c;
  c.verdict = v;
  for (std::size_t i = 0; i < n; ++i) {
    VertexRow r;
    r.prim = static_cast<int>(i);
    r.margin = 1000.0 - static_cast<double>(i % 1000);  // smallest margins at i = 999, 1999, ...
    r.pass = r.margin > 5;
    c.cmp.rows.push_back(r);
  }
  return c;
}

TEST(RowBudget, APassKeepsOnlyTheSmallestMargins) {
  CaseResult c = with_rows(Verdict::Pass, 3000);
  c.cmp.vertices.worstMargin = 1;
  apply_row_budget(c);
  ASSERT_EQ(c.cmp.rows.size(), kPassRowsKept);
  // Margins 1 (rows 999, 1999, 2999), then 2 (998, 1998, 2998), then 3 (997, 1997): hand-listed.
  const int want[] = {999, 1999, 2999, 998, 1998, 2998, 997, 1997};
  for (std::size_t i = 0; i < kPassRowsKept; ++i) EXPECT_EQ(c.cmp.rows[i].prim, want[i]) << i;
  EXPECT_EQ(c.cmp.vertices.worstMargin, 1);  // the summary stays
  ASSERT_EQ(c.cmp.notes.size(), 1u);
  EXPECT_EQ(c.cmp.notes[0], "vertex rows: 8 of 3000 kept (a PASS keeps the smallest margins)");
}

TEST(RowBudget, OtherVerdictsKeepEveryRowUpToTheCapFailingFirst) {
  CaseResult small = with_rows(Verdict::Fail, 3000);
  apply_row_budget(small);
  EXPECT_EQ(small.cmp.rows.size(), 3000u);
  EXPECT_TRUE(small.cmp.notes.empty());
  CaseResult big = with_rows(Verdict::Fail, kOtherRowsKept + 10);
  apply_row_budget(big);
  ASSERT_EQ(big.cmp.rows.size(), kOtherRowsKept);
  EXPECT_FALSE(big.cmp.rows.front().pass);  // rows with margin <= 5 come first
}

}  // namespace
}  // namespace ff
