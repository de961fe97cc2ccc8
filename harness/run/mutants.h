// `ffconform mutants`: every mutant reference run as the implementation under test over the
// conformance cases; a case kills a mutant when its verdict is FAIL. Legal controls (alternatives the
// spec allows) must be killed by none.
#pragma once
#include <string>
#include <vector>

#include "harness/run/runner.h"

namespace ff {

struct MutantTable {
  size_t files = 0, eligible = 0;
  std::string killTable, controlTable;  // Markdown
  std::string sensitivityTables;        // Markdown: kills and blind cases per sensitivity mutant
  int survivors = 0, rejectedControls = 0;
  int unexplainedBlind = 0;  // blind cases with no reason
};

// Eligible cases: conformance cases (no @robustness, no expect_fail) that the clean float-tier
// reference passes; a mutant runs at float, as a GL implementation would, so a kill is its error and
// never float's own imprecision. Progress goes to stderr.
MutantTable run_mutant_table(const std::vector<std::string>& files, const CaseContext& ctx);

// The Markdown file `ffconform mutants --out FILE` writes: the tables, then `keptProse` (the text
// after kGeneratedEnd in the previous file, hand-written explanations).
std::string mutant_table_markdown(const MutantTable& t, const std::string& outName, const std::string& keptProse);
inline constexpr std::string_view kGeneratedEnd =
    "\n<!-- end of generated tables: text below is kept by `ffconform mutants --out` -->\n";
// The hand-written text after the marker in `oldText` ("" when absent, with a warning on stderr).
std::string kept_prose(const std::string& oldText, const std::string& path);

}  // namespace ff
