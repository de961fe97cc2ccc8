// `ffconform run`: discovers cases, runs each against the reference and every backend, judges, and
// writes results.json, junit.xml, images and report.html. The per-case pipeline is run_one (parse ->
// reference -> run -> compare -> judge -> record); run_cases adds discovery, jobs, shards and the
// exit status (harness/run/exit_status.h).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "harness/judge/deviations.h"
#include "harness/play/backend_spec.h"
#include "harness/play/ref_context.h"
#include "harness/report/results.h"
#include "harness/run/exit_status.h"

namespace ff {

// What one case's pipeline needs to know, and nothing of the CLI's options.
struct CaseContext {
  std::string root;                // project root: golden/cases, golden/deviations ("" = none found)
  bool liveReference = false;      // compare against the live tier; no golden required
  Tier liveTier = Tier::Double;    // that tier
  double timeoutSeconds = 60;      // per child: the reference's, then the backend's
  std::size_t maxMemoryBytes = 0;  // per child (RLIMIT_AS); 0: default_max_memory(1)
  bool isolate = false;            // one GL process per case instead of one kept per backend and job
  std::string imagesDir;           // where non-PASS images go ("" = none written)
  std::string variant;             // also draw this named reference variant beside the images (never judged)
  Tier variantTier = Tier::Double;
  // The deviation rules per backend label, loaded once per run (run_cases fills it; run_one loads
  // a missing entry itself).
  const std::map<std::string, DeviationList>* rules = nullptr;
};

struct RunOptions {
  std::vector<std::string> inputs;  // case files or folders (recursive); default: <root>/cases
  std::vector<Backend> backends;    // parsed once by the CLI; default osmesa, egl
  std::string outDir = "out";
  std::string root;  // --root; "" = the nearest folder above the cases with cases/ and golden/
  int jobs = 1;
  double timeoutSeconds = 60;      // per child: the reference's, then each backend's
  std::size_t maxMemoryBytes = 0;  // per child (RLIMIT_AS); 0: default_max_memory(jobs)
  bool isolate = false;            // one GL process per case instead of one per backend and job
  Tier tier = Tier::Double;        // the live reference tier (--live-reference, or --tier alone)
  bool liveReference = false;      // no golden required: compare against the live tier
  bool quiet = false;
  bool writeReport = true;
  bool requireAgreement = false;                   // the real-GL backends must give every case the same verdict
  bool allowUnsupported = false;                   // a backend that cannot run is not an incomplete run
  bool warningsFail = false;                       // QUALITY-WARNING counts as a failure
  std::string benchJson = "out/bench/bench.json";  // embedded in the report when the file exists
  std::string variant;                             // --variant NAME: also draw that reference variant (not judged)
  int shardIndex = 0, shardCount = 1;              // --shard i/n (also GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS)
  std::string command;                             // the command line, for the record
};

// Sorted, de-duplicated list of *.case files under the inputs, and every entry that cannot be read
// (each becomes that entry's error when run or checked: harness/run/discover.h).
std::vector<std::string> discover_cases(const std::vector<std::string>& inputs);

// The project root for these case files: `explicitRoot` when given (it must hold golden/), else the
// nearest ancestor of the first case file holding both cases/ and golden/; "" when none. Throws
// std::invalid_argument when the cases sit under two different roots or --root lacks golden/.
std::string find_project_root(const std::vector<std::string>& caseFiles, const std::string& explicitRoot);

// Runs everything; never throws for a bad case (it becomes that case's result).
ExitStatus run_cases(const RunOptions& opt);

// "case: backend=VERDICT ..." for each case whose real-GL backends gave different verdicts. One
// difference is documented, not a disagreement: KNOWN-DEVIATION on some backends and PASS on the
// others, when the rule that explained it is absent from every passing backend's list in `rules`
// (label -> its deviation list), i.e. the lists themselves say the fault is one path's (a
// framebuffer of OSMesa's, say, that EGL's FBO does not share).
std::vector<std::string> backend_disagreements(const RunResults& r,
                                               const std::map<std::string, DeviationList>& rules = {});

// Judges one case file on one backend.
CaseResult run_one(const std::string& caseFile, const Backend& backend, const CaseContext& ctx);
// Judges a scene already parsed (the explore search feeds generated scene text through this).
CaseResult run_scene(const Scene& scene, const Backend& backend, const CaseContext& ctx);

// What differs, in a form that groups results by behaviour: "FAIL:vertex colours,coverage" or
// "KNOWN-DEVIATION:spot-edge" (the explore search's novelty key); "PASS" when nothing does.
std::string result_signature(const CaseResult& c);

}  // namespace ff
