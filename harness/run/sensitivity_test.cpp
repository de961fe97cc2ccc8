// Tests of the sensitivity mutants (harness/judge/sensitivity.h) and of what they prove on the catalogue:
// a small error fails. Expected values are by construction (the perturbation amounts) or hand
// calculations given beside them.
#include "harness/judge/sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "harness/judge/compare.h"
#include "harness/case/parser.h"
#include "harness/run/runner.h"

namespace ff {
namespace {

Outputs two_pixel_point() {
  Outputs o;
  o.primitives.push_back({PrimKind::Point, {OutVertex{}}, 0});
  o.primitives[0].v[0].x = 1.5, o.primitives[0].v[0].z = 0.25;
  o.primitives[0].v[0].color[0] = 0.75;
  o.image.width = 2, o.image.height = 1;
  o.image.rgba = {0, 0, 0, 0, 0.25f, 0.5f, 0.5f, 1};
  o.coverage = {Coverage::MustNot, Coverage::Must};
  o.writers = {0, 1};
  return o;
}

TEST(Sensitivity, EachMutantMovesItsQuantityByItsAmount) {
  const Scene s;  // clear colour (0,0,0,0)
  Outputs o = two_pixel_point();
  EXPECT_FALSE(apply_sensitivity(ref::Mutant::SenseVertexColor, s, o).empty());
  EXPECT_DOUBLE_EQ(o.primitives[0].v[0].color[0], 0.75 - 2.0 / 255);  // towards the middle of [0,1]
  o = two_pixel_point();
  apply_sensitivity(ref::Mutant::SenseWindowXY, s, o);
  EXPECT_DOUBLE_EQ(o.primitives[0].v[0].x, 1.75);
  o = two_pixel_point();
  apply_sensitivity(ref::Mutant::SenseWindowZ, s, o);
  EXPECT_DOUBLE_EQ(o.primitives[0].v[0].z, 0.25 + 1e-4);
  o = two_pixel_point();
  apply_sensitivity(ref::Mutant::SensePixelColor, s, o);
  EXPECT_FLOAT_EQ(o.image.rgba[4], static_cast<float>(0.25 + 2.0 / 255));  // the one MUST, one-writer pixel
  o = two_pixel_point();
  EXPECT_EQ(apply_sensitivity(ref::Mutant::SensePixelRemoved, s, o), "MUST pixel 1,0 removed");
  for (int c = 0; c < 4; ++c) EXPECT_EQ(o.image.rgba[4 + c], 0.0f);
  Outputs empty;
  EXPECT_EQ(apply_sensitivity(ref::Mutant::SenseVertexColor, s, empty), "");  // nothing to move
}

const std::string kCase = std::string(FF_SOURCE_DIR) + "/cases/lighting/attenuation_k0_zero_linear1.case";

// The must-show scene: CONSTANT_ATTENUATION 0, LINEAR_ATTENUATION 1. Its colour bound is the
// per-vertex one (≈ 0.0024, hand calculation in ref/vertex_bounds_test.cpp for the same light at
// d = 4), so the reference's own outputs pass, and the same outputs with one colour 0.01 off FAIL.
TEST(Sensitivity, ZeroConstantAttenuationSceneFailsAColourOffByOneHundredth) {
  const Scene s = parse_case_file(kCase);
  const RefRun ref = run_reference(s, RefOptions{Tier::Double, {}, true});
  ASSERT_TRUE(ref.bounds.colorTieDraws.empty());
  EXPECT_LT(ref.bounds.color, 0.003);
  CompareBounds b;
  b.color = ref.bounds.color, b.position = ref.bounds.position, b.depth = ref.bounds.depth;
  b.pixelColor = ref.bounds.color + 1.5 * ref.bounds.gradient;
  EXPECT_TRUE(compare_outputs(s, ref.out, ref.out, b).passed());
  for (size_t v = 0; v < ref.out.primitives.size(); ++v) {
    Outputs off = ref.out;
    off.primitives[v].v[0].color[1] += 0.01;  // hand-set: point v's green 0.01 high
    const CompareResult r = compare_outputs(s, ref.out, off, b);
    EXPECT_FALSE(r.vertices.pass) << "vertex " << v;
  }
}

TEST(Sensitivity, ZeroConstantAttenuationCaseKillsTheColourMutant) {
  CaseContext ctx;
  ctx.root = FF_SOURCE_DIR;
  // 2/255 is beyond the case's tight bound (0.00298): seen, as FAIL or, within §2.1.1's loose bound
  // (ref/precision_bound.h), as QUALITY-WARNING; never PASS.
  for (const char* m : {"mutant:sense-vertex-color", "mutant:sense-pixel-color"}) {
    const Verdict v = run_one(kCase, parse_any_backend(m), ctx).verdict;
    EXPECT_TRUE(v == Verdict::Fail || v == Verdict::QualityWarning) << m << ": " << verdict_name(v);
  }
  EXPECT_EQ(run_one(kCase, parse_any_backend("ref:float"), ctx).verdict, Verdict::Pass);  // the unperturbed float tier
}

// Every in-range (non-robustness) case's bounds can see an error users care about: vertex colour
// ≤ 4/255 and window position ≤ 1 px, unless the case overrides that bound with an @tolerance
// (which the parser only accepts with a reason).
TEST(Sensitivity, CatalogueBoundsAreSmallUnlessTheCaseSaysWhy) {
  CaseContext ctx;
  ctx.root = FF_SOURCE_DIR;
  int checked = 0;
  for (const std::string& f : discover_cases({std::string(FF_SOURCE_DIR) + "/cases"})) {
    const Scene s = parse_case_file(f);
    if (s.expect.noCrash) continue;  // robustness cases: no bound is claimed
    bool colorTol = false, positionTol = false;
    for (const ToleranceOverride& t : s.tolerances) {
      colorTol = colorTol || t.name == "color";
      positionTol = positionTol || t.name == "position";
    }
    const CaseResult c = run_one(f, parse_any_backend("ref:double"), ctx);
    ++checked;
    if (!colorTol) {
      EXPECT_LE(c.bounds.color, 4.0 / 255) << s.name << ": " << c.bounds.derivation;
    }
    if (!positionTol) {
      EXPECT_LE(c.bounds.position, 1.0) << s.name << ": " << c.bounds.derivation;
    }
  }
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace ff
