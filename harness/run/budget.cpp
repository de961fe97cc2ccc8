#include "harness/run/budget.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ff {

void apply_row_budget(CaseResult& c) {
  std::vector<VertexRow>& rows = c.cmp.rows;
  const std::size_t total = rows.size();
  const bool pass = c.verdict == Verdict::Pass;
  const std::size_t keep = pass ? kPassRowsKept : kOtherRowsKept;
  if (total <= keep) return;
  if (pass) {
    // The smallest margins first (a NaN margin sorts first: it is the least certain), ties in order.
    auto key = [](const VertexRow& r) { return std::isnan(r.margin) ? -INFINITY : r.margin; };
    std::stable_sort(rows.begin(), rows.end(), [&](const VertexRow& a, const VertexRow& b) { return key(a) < key(b); });
  } else {
    rows = failing_first(rows);
  }
  rows.resize(keep);
  rows.shrink_to_fit();
  c.cmp.notes.push_back("vertex rows: " + std::to_string(keep) + " of " + std::to_string(total) + " kept (" +
                        (pass ? "a PASS keeps the smallest margins" : "failing rows first") + ")");
}

}  // namespace ff
