// Verdicts: what a (case, backend) run comes to, from the worker's fate, the comparison and the
// backend's list of known deviations.
#pragma once
#include <optional>
#include <string_view>

#include "harness/judge/compare.h"
#include "harness/judge/deviations.h"
#include "harness/case/scene.h"
#include "harness/worker/worker.h"

namespace ff {

enum class Verdict { Pass, Fail, KnownDeviation, UnexpectedPass, Crash, Timeout, Unsupported, BadOutput, ResourceLimit };

// "PASS","FAIL","KNOWN-DEVIATION","UNEXPECTED-PASS","CRASH","TIMEOUT","UNSUPPORTED","BAD-OUTPUT",
// "RESOURCE-LIMIT" (a child went over the per-case memory limit, --max-memory)
std::string_view verdict_name(Verdict);
std::optional<Verdict> verdict_from_name(std::string_view);

// Whether CI should count it as a failure: FAIL, UNEXPECTED-PASS, CRASH, TIMEOUT, BAD-OUTPUT, RESOURCE-LIMIT.
bool verdict_is_failure(Verdict);

// How the worker process ended (the caller knows; decide() cannot tell a crash from a timeout).
// WorkerStatus comes from the worker (harness/worker/worker.h).

// The rules, in order:
//   1. worker not Ok: Crash / Timeout / Unsupported / BadOutput as reported (a deviation entry
//      does not excuse a crash);
//   2. no comparison (cmp == nullptr) for a case that needs one: BadOutput; a robustness case
//      (scene.expect.noCrash) needs none;
//   3. passed = cmp->passed(), and for a robustness case also no NaN in GL's image
//      (cmp->nanPixels == 0);
//   4. scene.expectFail inverts it: an expect_fail case must fail (failing = pass, passing = fail);
//   5. with a deviation listed: passed -> UnexpectedPass, failed -> KnownDeviation;
//      without: Pass / Fail.
Verdict decide(const Scene& scene, WorkerStatus worker, const CompareResult* cmp, const Deviation* dev);
// workerOk == false is WorkerStatus::Crash.
Verdict decide(const Scene& scene, bool workerOk, const CompareResult* cmp, const Deviation* dev);

}  // namespace ff
