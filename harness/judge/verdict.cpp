#include "harness/judge/verdict.h"

#include <array>
#include <utility>

namespace ff {
namespace {

constexpr std::array<std::pair<Verdict, std::string_view>, 9> kNames{{
    {Verdict::Pass, "PASS"},
    {Verdict::Fail, "FAIL"},
    {Verdict::KnownDeviation, "KNOWN-DEVIATION"},
    {Verdict::UnexpectedPass, "UNEXPECTED-PASS"},
    {Verdict::Crash, "CRASH"},
    {Verdict::Timeout, "TIMEOUT"},
    {Verdict::Unsupported, "UNSUPPORTED"},
    {Verdict::BadOutput, "BAD-OUTPUT"},
    {Verdict::ResourceLimit, "RESOURCE-LIMIT"},
}};

Verdict from_worker(WorkerStatus w) {
  switch (w) {
    case WorkerStatus::Crash: return Verdict::Crash;
    case WorkerStatus::Timeout: return Verdict::Timeout;
    case WorkerStatus::Unsupported: return Verdict::Unsupported;
    case WorkerStatus::BadOutput: return Verdict::BadOutput;
    case WorkerStatus::ResourceLimit: return Verdict::ResourceLimit;
    case WorkerStatus::Ok: break;
  }
  return Verdict::Pass;
}

// Rule 3: the comparison's pass, plus "no NaN in the image" for robustness cases.
bool comparison_passed(const Scene& scene, const CompareResult* cmp) {
  if (!cmp) return true;  // only reached for robustness cases
  return cmp->passed() && (!scene.expect.noCrash || cmp->nanPixels == 0);
}

}  // namespace

std::string_view verdict_name(Verdict v) {
  for (auto& [k, n] : kNames)
    if (k == v) return n;
  return "?";
}

std::optional<Verdict> verdict_from_name(std::string_view s) {
  for (auto& [k, n] : kNames)
    if (n == s) return k;
  return std::nullopt;
}

bool verdict_is_failure(Verdict v) {
  return v == Verdict::Fail || v == Verdict::UnexpectedPass || v == Verdict::Crash || v == Verdict::Timeout ||
         v == Verdict::BadOutput || v == Verdict::ResourceLimit;
}

Verdict decide(const Scene& scene, WorkerStatus worker, const CompareResult* cmp, const Deviation* dev) {
  if (worker != WorkerStatus::Ok) return from_worker(worker);
  if (!cmp && !scene.expect.noCrash) return Verdict::BadOutput;
  bool passed = comparison_passed(scene, cmp);
  if (scene.expectFail) passed = !passed;
  if (dev) return passed ? Verdict::UnexpectedPass : Verdict::KnownDeviation;
  return passed ? Verdict::Pass : Verdict::Fail;
}

Verdict decide(const Scene& scene, bool workerOk, const CompareResult* cmp, const Deviation* dev) {
  return decide(scene, workerOk ? WorkerStatus::Ok : WorkerStatus::Crash, cmp, dev);
}

}  // namespace ff
