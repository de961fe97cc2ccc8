// libFuzzer target: arbitrary bytes -> parse_deviations, the reader of golden/deviations/<backend>.txt.
// A DeviationFileError (a bad line, named by file and line) is the reader's defined answer to bad text
// and is not a finding; anything else that escapes (another exception, a crash, a sanitizer report, a
// hang) is. A list that parses must name only known predicates and keep its rule ids unique: the
// reader promises both, so a violation aborts (a finding).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

#include "harness/judge/deviation_rules.h"
#include "harness/judge/deviations.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ff::DeviationList list;
  try {
    list = ff::parse_deviations(text, "fuzz/deviations.txt");
  } catch (const ff::DeviationFileError&) {
    return 0;
  }
  std::set<std::string> ids;
  for (const ff::Deviation& d : list.rules) {
    if (!ff::is_deviation_predicate(d.predicate)) std::abort();
    if (!ids.insert(d.rule).second) std::abort();
    if (list.find(d.rule) == nullptr) std::abort();
  }
  return 0;
}
