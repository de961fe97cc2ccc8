#include "harness/judge/verdict.h"

#include <cmath>
#include <cstdlib>

#include "harness/judge/deviation_rules.h"

namespace ff {
namespace {

struct VerdictRow {
  Verdict v;
  std::string_view name;
  bool failure;
};
constexpr VerdictRow kVerdicts[] = {
#define FF_X(id, name, failure) {Verdict::id, name, failure},
    FF_VERDICTS(FF_X)
#undef FF_X
};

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

bool nan_failure(const Scene& scene, const CompareResult* cmp) {
  return cmp && scene.expect.noCrash && cmp->nanPixels > 0;
}

// The failing layers' summaries, "; "-joined, after the NaN sentence of a robustness case.
std::string failure_text(const Scene& scene, const CompareResult& cmp) {
  std::string m;
  if (nan_failure(scene, &cmp))
    m = std::to_string(cmp.nanPixels) +
        " NaN pixel(s) in the image: a robustness case must leave defined colours (GL 2.1 §2.14.9 converts "
        "final colours to fixed point, which has no NaN)";
  for (const LayerResult* l : cmp.layers())
    if (l->ran && !l->pass) m += (m.empty() ? "" : "; ") + l->summary;
  return m;
}

std::string rule_names(const RuleMatch& m) {
  std::string s;
  for (const Deviation* d : m.rules) s += (s.empty() ? "" : ", ") + d->rule;
  return s;
}

}  // namespace

std::string_view verdict_name(Verdict v) {
  for (const VerdictRow& r : kVerdicts)
    if (r.v == v) return r.name;
  return "?";
}

std::optional<Verdict> verdict_from_name(std::string_view s) {
  for (const VerdictRow& r : kVerdicts)
    if (r.name == s) return r.v;
  return std::nullopt;
}

bool verdict_is_failure(Verdict v) {
  for (const VerdictRow& r : kVerdicts)
    if (r.v == v) return r.failure;
  return true;
}

bool requirement_met(const std::string& req, const Outputs& gl) {
  auto get = [&](const std::string& k) {
    for (auto& [key, v] : gl.info)
      if (key == k) return v;
    return std::string();
  };
  if (!get("ffconform.models-every-requirement").empty()) return true;  // a reference tier or mutant
  if (req.rfind("GL ", 0) == 0) {
    const double want = std::atof(req.c_str() + 3), have = std::atof(get("GL_VERSION").c_str());
    return have + 1e-9 >= want;
  }
  // An extension name is a whole word of GL_EXTENSIONS (GL_ARB_x must not match GL_ARB_x_y).
  const std::string ext = " " + get("GL_EXTENSIONS") + " ";
  return ext.find(" " + req + " ") != std::string::npos;
}

// GL 3.2 §2.19 Table 2.12: a flat QUADS or QUAD_STRIP drawn under FIRST_VERTEX_CONVENTION takes the
// implementation-dependent quads rule; the reference models QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION =
// FALSE (ref/assembly.h), so a driver answering TRUE is not compared on such a scene.
static bool quads_follow_unmodelled(const Scene& s, const Outputs& gl) {
  bool first = false, flat = false, quads = false;
  for (const Call& c : s.calls) {
    if (c.e.empty()) continue;
    first = first || (c.op == Op::ProvokingVertex && c.e[0] == gl::FIRST_VERTEX_CONVENTION);
    flat = flat || (c.op == Op::ShadeModel && c.e[0] == gl::FLAT);
    const bool draw =
        c.op == Op::Begin || c.op == Op::DrawArrays || c.op == Op::DrawElements || c.op == Op::DrawRangeElements;
    quads = quads || (draw && (c.e[0] == gl::QUADS || c.e[0] == gl::QUAD_STRIP));
  }
  if (!(first && flat && quads)) return false;
  for (const auto& [key, v] : gl.info)
    if (key == "GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION") return v != "0";
  return false;
}

bool within_loose_bound(const Scene& scene, const CompareResult& cmp, const CompareBounds& tight,
                        const ref::LooseBounds& loose) {
  const PartSet precision =
      part_bit(FailurePart::VertexColor) | part_bit(FailurePart::VertexPosition) | part_bit(FailurePart::PixelColor);
  const PartSet failing = failing_parts(scene, cmp);
  if (!failing || (failing & ~precision)) return false;
  for (const VertexRow& r : cmp.rows) {
    if (r.pass) continue;
    const double bound = r.field == "x" || r.field == "y" ? loose.position : r.field == "z" ? loose.depth : loose.color;
    if (!(std::fabs(r.diff) <= bound)) return false;  // NaN: never within
  }
  if (cmp.color.ran && !cmp.color.pass) {
    // The colour layer's worst margin is tight.pixelColor − max |diff|.
    const double worst = tight.pixelColor - cmp.color.worstMargin;
    const double loosePixel = loose.color + (tight.pixelColor - tight.color);
    if (!(worst <= loosePixel)) return false;
  }
  return true;
}

Judgement judge(const Scene& scene, const WorkerOutcome& worker, const CompareResult* cmp, const JudgeContext& ctx) {
  Judgement j;
  if (worker.status != WorkerStatus::Ok) {
    j.verdict = from_worker(worker.status);
    j.message = worker.message;
    return j;
  }
  if (worker.gl)
    for (const std::string& req : scene.requires_)
      if (!requirement_met(req, *worker.gl)) {
        j.verdict = Verdict::Unsupported;
        j.message = "@requires " + req + " not met";
        return j;
      }
  if (worker.gl && quads_follow_unmodelled(scene, *worker.gl)) {
    j.verdict = Verdict::Unsupported;
    j.message =
        "QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is TRUE: flat quads under FIRST_VERTEX_CONVENTION take "
        "vertex 1 there, the reference models FALSE (GL 3.2 Table 2.12)";
    return j;
  }
  if (!cmp) {
    if (scene.expect.noCrash) {
      j.verdict = scene.expectFail ? Verdict::UnexpectedPass : Verdict::Pass;
      j.message = "defined outcome (no comparison needed)";
    } else {
      j.verdict = Verdict::BadOutput;
      j.message = "no comparison ran";
    }
    return j;
  }
  bool passed = cmp->passed() && !nan_failure(scene, cmp);
  const std::string why = failure_text(scene, *cmp);
  if (scene.expectFail) {
    j.verdict = passed ? Verdict::UnexpectedPass : Verdict::Pass;
    j.message = "expect_fail case: " + (passed ? std::string("all layers within bounds, so the checker let a wrong "
                                                             "scene through")
                                               : why);
    return j;
  }
  if (passed) {
    j.verdict = Verdict::Pass;
    j.message = "all layers within bounds";
    return j;
  }
  if (ctx.rules && ctx.ref && worker.gl) {
    const RuleMatch m = match_rules(*ctx.rules, RuleInput{scene, *cmp, *ctx.ref, *worker.gl, ctx.clipMagnitude});
    if (m.complete()) {
      j.verdict = Verdict::KnownDeviation;
      j.deviation = *m.rules.front();
      j.message = "rule " + rule_names(m) + " explains it (" + describe_parts(m.failing) + "): " + why;
      return j;
    }
    if (!m.rules.empty()) {
      j.verdict = Verdict::Fail;
      j.message = "rule " + rule_names(m) + " explains the " + describe_parts(m.explained) + ", not the " +
                  describe_parts(m.failing & ~m.explained) + ": " + why;
      return j;
    }
  }
  if (ctx.loose && ctx.bounds && within_loose_bound(scene, *cmp, *ctx.bounds, *ctx.loose)) {
    j.verdict = Verdict::QualityWarning;
    j.message = "beyond the tight bound, within §2.1.1's loose bound (position " + std::to_string(ctx.loose->position) +
                " px, colour " + std::to_string(ctx.loose->color) + "): " + why;
    return j;
  }
  j.verdict = Verdict::Fail;
  j.message = why;
  return j;
}

}  // namespace ff
