// Two runs of (mostly) the same cases compared, as piglit's summary and dEQP's Cherry do:
// regressions, fixes, new and removed results, margins that moved. `ffconform report --baseline`.
#pragma once
#include <string>
#include <vector>

#include "harness/report/results.h"

namespace ff {

enum class ChangeKind {
  Regression,  // was not a failure (verdict_is_failure), now is
  Fix,         // was a failure, now is not
  Changed,     // another verdict change (e.g. PASS -> KNOWN-DEVIATION, FAIL -> CRASH)
  Margin,      // same verdict, worst margin moved by more than the threshold
  New,         // in the new run only
  Removed,     // in the old run only
};
std::string_view change_kind_name(ChangeKind k);  // "regression", "fix", ...

struct RunChange {
  ChangeKind kind;
  std::string caseName, backend;
  std::string oldVerdict, newVerdict;  // "" where absent
  double oldMargin = 0, newMargin = 0;
  std::string message;  // the new run's message (or the old one's for Removed)
};

struct RunComparison {
  std::vector<RunChange> changes;  // regressions first, then fixes, changed, margins, new, removed
  long regressions = 0, fixes = 0, changed = 0, margins = 0, added = 0, removed = 0, unchanged = 0;
};

// Matches results by (case name, backend). A margin change counts when both margins are finite and
// differ by more than marginThreshold (in the margin's own units), or one is finite and the other
// not. A (case, backend) twice in one run is std::invalid_argument.
RunComparison compare_runs(const RunResults& oldRun, const RunResults& newRun, double marginThreshold = 1e-6);

// One line per change and a count line, for the terminal.
std::string comparison_text(const RunComparison& c);

}  // namespace ff
