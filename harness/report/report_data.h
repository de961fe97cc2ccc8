// The report's per-case data: what the page's script renders each case panel from (one compact
// JSON object per result, each case text once), and the rule for which files the report may read.
// Internal to harness/report (report.cpp is its only user; report_test.cpp tests it).
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/report/report.h"

namespace ff {

// Where the report may read files from. Images: a regular file whose canonical path lies inside
// one of `roots` (the results' own folders). Case texts: a regular "*.case" file inside one of
// `roots` or `caseRoots` (where the run read its cases). Anything else is not read: a hostile
// results.json cannot pull the merging machine's files into the page.
struct FileRules {
  std::vector<std::string> roots, caseRoots;
  // `path` as given (relative to the current directory) or under each root; "" when refused or absent.
  std::string image(const std::string& path) const;
  std::string case_text(const std::string& path) const;
};
FileRules file_rules(const ReportOptions& o);

// The case text shown in a panel: at most maxBytes (cut at a line end) and the number of lines left out.
struct CaseText {
  std::string text;
  long moreLines = 0;
  bool found = false;
};
CaseText read_case_text(const FileRules& rules, const std::string& file, size_t maxBytes);

// Strings many results share (bounds derivations), stored once: the data holds their index.
struct Strings {
  std::vector<std::string> list;
  std::map<std::string, int> index;
  int id(const std::string& s);
};

// One result as the panel's data (keys documented in docs/report.md). PASS results keep fewer
// vertex rows (ReportOptions::maxPassVertexRows). The page's script builds the rerun command
// ("ffconform run FILE --backend BACKEND --out out/rerun") from "f" and "b".
nlohmann::json case_data(const CaseResult& c, const ReportOptions& o, const FileRules& rules, Strings& strings);

// Where the backend's deviation list lives, relative to the repository root.
std::string deviation_file(const std::string& backend);

// A deviation's spec section as shown: "§" added only when the text has none ("2.14.1" -> "§2.14.1",
// "GL 2.1 §2.12" stays).
std::string section_text(const std::string& section);

}  // namespace ff
