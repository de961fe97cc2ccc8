#include "harness/explore/signature.h"

#include <csignal>
#include <cstring>

namespace ff::explore {
namespace {

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGBUS: return "SIGBUS";
    case SIGKILL: return "SIGKILL";
    case SIGTRAP: return "SIGTRAP";
    case 0: return "exit";
    default: return "signal" + std::to_string(sig);
  }
}

std::string vertex_kind(const CompareResult& cmp) {
  long failingRows = 0;
  bool pos = false, depth = false, low = false, high = false;
  for (const VertexRow& r : cmp.rows) {
    if (r.pass) continue;
    ++failingRows;
    if (r.field == "x" || r.field == "y")
      pos = true;
    else if (r.field == "z")
      depth = true;
    else
      (r.diff < 0 || r.actual != r.actual ? low : high) = true;  // a NaN colour counts as low
  }
  // compare_vertices counts each count or kind mismatch as one failure without a row.
  if (cmp.vertices.failures > failingRows) return "vertices-count";
  if (pos) return "vertices-pos";
  if (depth) return "vertices-depth";
  return low && high ? "vertices-color-mixed" : low ? "vertices-color-low" : "vertices-color-high";
}

std::string coverage_kind(const CompareResult& cmp) {
  bool extra = false, missing = false;
  for (std::uint8_t m : cmp.coverageMask) {
    extra |= m == kExtra;
    missing |= m == kMissing;
  }
  if (!extra && !missing) return "coverage";  // the layer failed without a mask (no image)
  return std::string("coverage-") + (extra && missing ? "extra+missing" : extra ? "extra" : "missing");
}

}  // namespace

std::string outcome_kind(const CaseResult& c) {
  switch (c.verdict) {
    case Verdict::Pass:
    case Verdict::Unsupported:
    case Verdict::UnexpectedPass: return "";
    case Verdict::Crash: return "crash-" + signal_name(c.signal);
    case Verdict::Timeout: return "timeout";
    case Verdict::BadOutput: return "bad-output";
    case Verdict::ResourceLimit: return "resource-limit";
    case Verdict::KnownDeviation:
      if (c.deviation) return rule_kind(c.deviation->rule);
      break;
    case Verdict::Fail:
    case Verdict::QualityWarning: break;
  }
  if (c.message.rfind("internal error", 0) == 0 || c.message.rfind("bad case file", 0) == 0) return "internal";
  const CompareResult& cmp = c.cmp;
  if (cmp.vertices.ran && !cmp.vertices.pass) return vertex_kind(cmp);
  if (cmp.coverage.ran && !cmp.coverage.pass) return coverage_kind(cmp);
  if (cmp.color.ran && !cmp.color.pass) return "color";
  if (cmp.image.ran && !cmp.image.pass) return "image";
  return "fail";  // e.g. NaN pixels in a robustness case
}

std::string rule_kind(const std::string& ruleId) { return "rule-" + ruleId; }

std::string Signature::name() const { return backend + "." + kind + "." + describe(features); }

Signature signature_of(const CaseResult& c, const std::string& caseText) {
  Signature s;
  s.backend = c.backend;
  s.kind = outcome_kind(c);
  if (!s.kind.empty()) s.features = scan_features(caseText);
  return s;
}

bool explained_by(const Signature& s, const Signature& m) {
  return s.backend == m.backend && s.kind == m.kind && (m.features & ~s.features) == 0;
}

bool matches_known(const Signature& m, const Signature& k) {
  if (k.kind.rfind("rule-", 0) == 0) return m.backend == k.backend && m.kind == k.kind;
  // A known class that shows colours both above and below the reference explains either direction.
  const bool colorFamily = k.kind == "vertices-color-mixed" && m.kind.rfind("vertices-color-", 0) == 0;
  if (m.backend != k.backend || (m.kind != k.kind && !colorFamily)) return false;
  const FeatureSet prim = primitive_bits(), state = m.features & ~prim;
  if (state & ~k.features) return false;
  // With no state feature at all the difference is one of geometry (clipping, rasterization), and
  // then the primitive kind is the mechanism: a polygon's clip is not a line's.
  return state != 0 || (m.features & k.features & prim) != 0;
}

}  // namespace ff::explore
