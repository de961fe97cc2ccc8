#include "harness/judge/deviations.h"

#include <fstream>
#include <sstream>

namespace ff {
namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw DeviationFileError(path + ":" + std::to_string(line) + ": " + what);
}

// "<case> | <section> | <reason>" -> Deviation, or an error naming the missing part.
Deviation parse_line(const std::string& raw, const std::string& path, int line) {
  const std::string form = "expected '<case name> | <spec section> | <reason>'";
  size_t p1 = raw.find('|');
  if (p1 == std::string::npos) fail(path, line, "no '|': " + form);
  size_t p2 = raw.find('|', p1 + 1);
  if (p2 == std::string::npos) fail(path, line, "only one '|' (section or reason missing): " + form);
  Deviation d{trim(raw.substr(0, p1)), trim(raw.substr(p1 + 1, p2 - p1 - 1)), trim(raw.substr(p2 + 1)), line};
  if (d.caseName.empty()) fail(path, line, "empty case name: " + form);
  if (d.section.empty()) fail(path, line, "empty spec section for '" + d.caseName + "': " + form);
  if (d.reason.empty()) fail(path, line, "empty reason for '" + d.caseName + "': " + form);
  return d;
}

}  // namespace

const Deviation* DeviationList::find(const std::string& caseName) const {
  auto it = byCase.find(caseName);
  return it == byCase.end() ? nullptr : &it->second;
}

DeviationList parse_deviations(const std::string& text, const std::string& path) {
  DeviationList list;
  list.file = path;
  std::istringstream in(text);
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    std::string t = trim(raw);
    if (t.empty() || t[0] == '#') continue;
    Deviation d = parse_line(raw, path, line);
    if (const Deviation* prev = list.find(d.caseName))
      fail(path, line, "'" + d.caseName + "' is already listed at line " + std::to_string(prev->line));
    list.byCase.emplace(d.caseName, std::move(d));
  }
  return list;
}

DeviationList load_deviations(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    DeviationList empty;
    empty.file = path;
    return empty;
  }
  std::ostringstream s;
  s << f.rdbuf();
  return parse_deviations(s.str(), path);
}

std::string deviations_path(const std::string& root, const std::string& backend) {
  return (root.empty() ? std::string(".") : root) + "/golden/deviations/" + backend + ".txt";
}

}  // namespace ff
