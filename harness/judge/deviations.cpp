#include "harness/judge/deviations.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "harness/base/suggest.h"
#include "harness/judge/deviation_rules.h"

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

bool valid_id(const std::string& id) {
  if (id.empty()) return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

// "<rule> | <predicate> | <section> | <reason>" -> Deviation, or an error naming the missing part.
Deviation parse_line(const std::string& raw, const std::string& path, int line) {
  const std::string form = "expected '<rule id> | <predicate> | <spec section> | <reason>'";
  size_t cut[3];
  size_t from = 0;
  for (int k = 0; k < 3; ++k) {
    cut[k] = raw.find('|', from);
    if (cut[k] == std::string::npos) fail(path, line, std::to_string(k) + " '|' where 3 are needed: " + form);
    from = cut[k] + 1;
  }
  Deviation d;
  d.rule = trim(raw.substr(0, cut[0]));
  d.predicate = trim(raw.substr(cut[0] + 1, cut[1] - cut[0] - 1));
  d.section = trim(raw.substr(cut[1] + 1, cut[2] - cut[1] - 1));
  d.reason = trim(raw.substr(cut[2] + 1));
  d.line = line;
  d.file = path;
  if (!valid_id(d.rule)) fail(path, line, "rule id '" + d.rule + "' must be [a-z0-9-]+: " + form);
  if (!is_deviation_predicate(d.predicate))
    fail(path, line,
         "unknown predicate '" + d.predicate + "' for rule '" + d.rule + "'; " +
             did_you_mean(d.predicate, deviation_predicate_names()) +
             "predicates: " + join_names(deviation_predicate_names()));
  if (d.section.empty()) fail(path, line, "empty spec section for rule '" + d.rule + "': " + form);
  if (d.reason.empty()) fail(path, line, "empty reason for rule '" + d.rule + "': " + form);
  return d;
}

}  // namespace

std::string describe_parts(PartSet s) {
  static const char* kText[] = {
#define FF_X(id, text) text,
      FF_FAILURE_PARTS(FF_X)
#undef FF_X
  };
  std::string out;
  for (unsigned i = 0; i < sizeof kText / sizeof kText[0]; ++i)
    if (s & (1u << i)) out += (out.empty() ? "" : ", ") + std::string(kText[i]);
  return out;
}

const Deviation* DeviationList::find(const std::string& ruleId) const {
  for (const Deviation& d : rules)
    if (d.rule == ruleId) return &d;
  return nullptr;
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
    if (const Deviation* prev = list.find(d.rule))
      fail(path, line, "rule '" + d.rule + "' is already defined at line " + std::to_string(prev->line));
    list.rules.push_back(std::move(d));
  }
  return list;
}

DeviationList load_deviations(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) throw DeviationFileError(path + ": " + std::strerror(errno));
    DeviationList empty;
    empty.file = path;
    return empty;
  }
  if (!S_ISREG(st.st_mode)) throw DeviationFileError(path + ": not a regular file");
  if (static_cast<std::size_t>(st.st_size) > kMaxDeviationFileBytes)
    throw DeviationFileError(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                             std::to_string(kMaxDeviationFileBytes) + "-byte limit of a deviation list");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw DeviationFileError(path + ": cannot open: " + std::strerror(errno));
  std::string text(kMaxDeviationFileBytes + 1, '\0');
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(f.gcount()));
  if (text.size() > kMaxDeviationFileBytes) throw DeviationFileError(path + ": grew past the size limit while read");
  return parse_deviations(text, path);
}

std::string deviations_path(const std::string& root, const std::string& backend) {
  return (root.empty() ? std::string(".") : root) + "/golden/deviations/" + backend + ".txt";
}

}  // namespace ff
