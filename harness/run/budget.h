// Size budget of a result: a PASS keeps its layer summaries and worst margins but only the few
// vertex rows closest to their bounds; any other verdict keeps its rows (failing first) up to a
// cap. So results.json of a large passing case (the documented mesh maximum, 10^6 points) stays
// small, and a failing one stays readable.
#pragma once
#include <cstddef>

#include "harness/report/results.h"

namespace ff {

inline constexpr std::size_t kPassRowsKept = 8;         // rows of a PASS: the smallest margins
inline constexpr std::size_t kOtherRowsKept = 100'000;  // rows of any other verdict, failing first

// Trims c.cmp.rows as above and, when rows were dropped, says so in c.cmp.notes.
void apply_row_budget(CaseResult& c);

}  // namespace ff
