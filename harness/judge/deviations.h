// Known deviations of a backend from the GL 2.1 specification: golden/deviations/<backend>.txt.
//
// Format, one line per case:      <case name> | <spec section> | <reason>
//   - '#' as the first non-blank character makes the line a comment; blank lines are ignored;
//   - the reason is everything after the second '|' (it may contain '|' and '#');
//   - every field is trimmed and must be non-empty; a case may appear once.
// A malformed line is an error "file:line: ..." (DeviationFileError), never silently skipped.
#pragma once
#include <map>
#include <stdexcept>
#include <string>

namespace ff {

struct Deviation {
  std::string caseName, section, reason;
  int line = 0;  // where it is listed
};

struct DeviationList {
  std::string file;  // where it was read from ("" when built in memory)
  std::map<std::string, Deviation> byCase;
  const Deviation* find(const std::string& caseName) const;
};

class DeviationFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A missing file is an empty list (a backend with no known deviations).
DeviationList load_deviations(const std::string& path);
// The same, from text already read; `path` only names the source in errors.
DeviationList parse_deviations(const std::string& text, const std::string& path);

// golden/deviations/<backend>.txt under `root` (the repository root).
std::string deviations_path(const std::string& root, const std::string& backend);

}  // namespace ff
