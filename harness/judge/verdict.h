// Verdicts: what a (case, backend) run comes to. One function, judge(), decides it from the scene, the
// worker's outcome, the comparison and the backend's deviation rules, and says why in one line.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/case/scene.h"
#include "harness/judge/compare.h"
#include "harness/judge/deviations.h"
#include "harness/worker/worker.h"
#include "ref/precision_bound.h"

namespace ff {

// id, name in results/reports, whether CI counts it as a failure
#define FF_VERDICTS(X)                        \
  X(Pass, "PASS", false)                      \
  X(Fail, "FAIL", true)                       \
  X(KnownDeviation, "KNOWN-DEVIATION", false) \
  X(QualityWarning, "QUALITY-WARNING", false) \
  X(UnexpectedPass, "UNEXPECTED-PASS", true)  \
  X(Crash, "CRASH", true)                     \
  X(Timeout, "TIMEOUT", true)                 \
  X(Unsupported, "UNSUPPORTED", false)        \
  X(BadOutput, "BAD-OUTPUT", true)            \
  X(ResourceLimit, "RESOURCE-LIMIT", true) /* a child went over the per-case memory limit (--max-memory) */

enum class Verdict {
#define FF_X(id, name, failure) id,
  FF_VERDICTS(FF_X)
#undef FF_X
};

inline constexpr Verdict kAllVerdicts[] = {
#define FF_X(id, name, failure) Verdict::id,
    FF_VERDICTS(FF_X)
#undef FF_X
};

std::string_view verdict_name(Verdict);
std::optional<Verdict> verdict_from_name(std::string_view);

// Whether CI counts it as a failure: FAIL, UNEXPECTED-PASS, CRASH, TIMEOUT, BAD-OUTPUT, RESOURCE-LIMIT. QUALITY-WARNING
// is a failure only under --warnings-fail and UNSUPPORTED only without --allow-unsupported (the runner's
// policy, harness/run/exit_status.h).
bool verdict_is_failure(Verdict);

// How the implementation under test ended.
struct WorkerOutcome {
  WorkerStatus status = WorkerStatus::Ok;
  std::string message;          // the worker's words for a non-Ok status
  const Outputs* gl = nullptr;  // its outputs when Ok (GL_VERSION, GL_EXTENSIONS for @requires)
};

// What the reference side knows beyond the comparison: its outputs and the draws' magnitudes.
struct JudgeContext {
  const Outputs* ref = nullptr;
  const DeviationList* rules = nullptr;   // the backend's deviation rules (may be null: none)
  const CompareBounds* bounds = nullptr;  // the tight bounds the comparison used
  std::optional<ref::LooseBounds> loose;  // the loose precision bound; none: no QUALITY-WARNING
  double clipMagnitude = 0;
};

struct Judgement {
  Verdict verdict = Verdict::Fail;
  std::string message;                 // one line: why
  std::optional<Deviation> deviation;  // the first rule that explained the failure, copied
};

// The rules, in order:
//   1. worker not Ok: Crash / Timeout / Unsupported / BadOutput with the worker's message (no rule
//      excuses a crash);
//   2. a @requires the backend does not meet: Unsupported;
//   3. no comparison (cmp == nullptr) for a case that needs one: BadOutput; a robustness case
//      (scene.expect.noCrash) needs none;
//   4. passed = cmp->passed(), and for a robustness case also no NaN in GL's image (the message says
//      so: §2.14.9 converts final colours to fixed point, which has no NaN);
//   5. scene.expectFail inverts it: an expect_fail case must fail (one that passes is UnexpectedPass);
//   6. failed: when the deviation rules explain every failing part, KnownDeviation naming the rule;
//      else when every failure is a value within the loose precision bound, QualityWarning; else Fail,
//      saying which parts a rule explains and which it does not;
//   7. passed with a rule that would have applied to this scene is not an UnexpectedPass: rules are
//      behaviours, not case lists (a scene may meet a rule's precondition and still pass).
Judgement judge(const Scene& scene, const WorkerOutcome& worker, const CompareResult* cmp, const JudgeContext& ctx);

// Whether GL's info meets one @requires line ("GL 2.1", an extension name).
bool requirement_met(const std::string& requirement, const Outputs& gl);

// Whether every failure of `cmp` is a value within the loose bound (vertex rows and pixel colours;
// coverage, structure, image budget and NaN are never precision).
bool within_loose_bound(const Scene& scene, const CompareResult& cmp, const CompareBounds& tight,
                        const ref::LooseBounds& loose);

}  // namespace ff
