// libFuzzer target: arbitrary bytes -> results_from_json, the reader `ffconform report` and shard
// merging use, then what a report run does with what it read: merged as a shard, written as
// results.json, junit.xml and report.html again. An InputFileError (not JSON, too deep, a field of
// the wrong kind, an unknown verdict) is the reader's defined answer, and a duplicate (case, backend)
// is merge_shards' (std::invalid_argument); neither is a finding. Anything else that escapes is. What
// was read and written again must read back to the same JSON (a round trip): a difference aborts.
// The report is rendered with no folder it may read from, so a hostile path reads nothing.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "harness/report/json_input.h"
#include "harness/report/report.h"
#include "harness/report/results.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ff::RunResults r;
  try {
    r = ff::results_from_json(text, "fuzz/results.json");
  } catch (const ff::InputFileError&) {
    return 0;
  }
  const std::string once = ff::results_to_json(r);
  std::string twice;
  try {
    twice = ff::results_to_json(ff::results_from_json(once, "fuzz/round-trip.json"));
  } catch (const ff::InputFileError&) {
    std::abort();  // what the writer wrote, the reader must read
  }
  if (once != twice) std::abort();
  try {
    r = ff::merge_shards({r});
  } catch (const std::invalid_argument&) {
    return 0;
  }
  ff::ReportOptions opt;
  opt.baseDir = "fuzz-no-such-folder";
  opt.resultRoots = {opt.baseDir};
  opt.caseRoots.clear();
  volatile std::size_t sink = ff::results_to_junit(r).size() + ff::report_html(r, opt).size();
  (void)sink;
  return 0;
}
