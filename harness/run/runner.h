// `ffconform run`: discovers cases, runs each against the reference and every backend, judges,
// and writes results.json, junit.xml, images and report.html.
#pragma once
#include <string>
#include <vector>

#include "harness/play/ref_context.h"
#include "harness/report/results.h"

namespace ff {

struct RunOptions {
  std::vector<std::string> inputs;          // case files or folders (recursive); default: cases/
  std::vector<std::string> backends = {"osmesa", "egl"};   // also "ref:<tier>", "mutant:<name>"
  std::string outDir = "out";
  std::string root = ".";                   // repository root: golden/ and golden/deviations/ live here
  int jobs = 1;
  double timeoutSeconds = 60;               // per child: the reference's, then each backend's
  std::size_t maxMemoryBytes = 0;           // per child (RLIMIT_AS); 0: default_max_memory(jobs)
  bool isolate = false;                     // one GL process per case instead of one per backend and job
  Tier tier = Tier::Double;                 // the live reference tier compared against
  bool useGolden = true;                    // compare against the oracle's golden when present and fresh
  bool quiet = false;
  bool writeReport = true;
  bool requireAgreement = false;            // the real-GL backends must give every case the same verdict
  std::string benchJson = "out/bench/bench.json";  // embedded in the report when the file exists
  int shardIndex = 0, shardCount = 1;       // --shard i/n (also GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS)
  std::string command;                      // the command line, for the record
};

// Sorted, de-duplicated list of *.case files under the inputs, and every entry that cannot be read
// (each becomes that entry's error when run or checked: harness/run/discover.h).
std::vector<std::string> discover_cases(const std::vector<std::string>& inputs);

// Runs everything; returns the process exit status (0 only when every result is PASS,
// KNOWN-DEVIATION or UNSUPPORTED). Never throws for a bad case: it becomes that case's result.
int run_cases(const RunOptions& opt);

// "case: backend=VERDICT ..." for each case whose real-GL backends gave different verdicts.
std::vector<std::string> backend_disagreements(const RunResults& r);

// Judges one case on one backend (exposed for tests and the mutant table).
CaseResult run_one(const std::string& caseFile, const std::string& backend, const RunOptions& opt,
                   bool writeImages);

}  // namespace ff
