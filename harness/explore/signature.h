// What a non-PASS outcome is, in a few words: the verdict kind, the first layer that failed and what
// differs there (which field and in which direction, which coverage class), and the features the case
// uses. Two outcomes with the same signature are taken to be the same difference.
#pragma once
#include <string>

#include "harness/explore/features.h"
#include "harness/report/results.h"

namespace ff::explore {

// The kind: "crash-SIGSEGV", "timeout", "bad-output", "internal" (the suite threw), or for FAIL and
// KNOWN-DEVIATION the first failing layer in the order vertices, coverage, color, image:
//   vertices-count            primitive or vertex counts or kinds differ (clipping, culling)
//   vertices-pos / -depth     window x, y / z beyond the bound
//   vertices-color-low/-high/-mixed   GL's colour below / above the reference (or both) on every failing value
//   coverage-extra / -missing / -extra+missing   MUST-NOT pixels written / MUST (or NEAR) pixels left empty
//   color, image              a covered pixel's colour, the WPT budget
// "" for PASS, UNSUPPORTED and UNEXPECTED-PASS (nothing differs).
// A KNOWN-DEVIATION is "rule-<id>": the deviation rule that explains it.
std::string outcome_kind(const CaseResult& c);
std::string rule_kind(const std::string& ruleId);

struct Signature {
  std::string backend;  // CaseResult::backend, e.g. "osmesa-llvmpipe"
  std::string kind;     // outcome_kind()
  FeatureSet features = 0;
  bool empty() const { return kind.empty(); }
  // "osmesa-llvmpipe.vertices-color-low.lighting+spot+points": safe as a file name.
  std::string name() const;
  bool operator==(const Signature&) const = default;
};

Signature signature_of(const CaseResult& c, const std::string& caseText);

// `s` shows the same difference as the (minimal) signature `m` on a case that has at least m's
// features: same backend and kind, m.features a subset of s.features.
bool explained_by(const Signature& s, const Signature& m);

// A reduced signature `m` is a class of the known deviation `k` (a catalogue case, not minimal) when
// the kinds agree and every non-primitive feature the minimal case needs is in the catalogue case;
// when the minimal case needs none (a pure geometry difference), they must share a primitive kind.
// A known vertices-color-mixed class also takes vertices-color-low and -high findings. A rule's class
// ("rule-<id>") takes exactly the findings that rule explained on the same backend.
bool matches_known(const Signature& m, const Signature& k);

}  // namespace ff::explore
