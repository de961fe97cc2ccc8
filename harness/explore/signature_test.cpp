#include "harness/explore/signature.h"

#include <gtest/gtest.h>

#include <csignal>

namespace ff::explore {
namespace {

CaseResult failing_vertices(std::initializer_list<VertexRow> rows, long extraProblems = 0) {
  CaseResult c;
  c.backend = "osmesa-llvmpipe";
  c.verdict = Verdict::Fail;
  c.cmp.vertices.ran = true;
  c.cmp.vertices.pass = false;
  c.cmp.rows = rows;
  for (const VertexRow& r : rows) c.cmp.vertices.failures += !r.pass;
  c.cmp.vertices.failures += extraProblems;
  return c;
}

VertexRow row(const char* field, double ref, double actual, bool pass) {
  return VertexRow{0, 0, field, ref, actual, actual - ref, 0.01, 0, pass};
}

TEST(ExploreSignature, VertexKinds) {
  EXPECT_EQ(outcome_kind(failing_vertices({row("r", 1, 0, false), row("g", 1, 0.5, false)})), "vertices-color-low");
  EXPECT_EQ(outcome_kind(failing_vertices({row("b", 0.25, 1, false), row("r", 1, 1, true)})), "vertices-color-high");
  EXPECT_EQ(outcome_kind(failing_vertices({row("r", 1, 0, false), row("g", 0, 1, false)})), "vertices-color-mixed");
  EXPECT_EQ(outcome_kind(failing_vertices({row("y", 22.0469, 22, false), row("r", 1, 0, false)})), "vertices-pos");
  EXPECT_EQ(outcome_kind(failing_vertices({row("z", 0.5, 0.6, false)})), "vertices-depth");
  EXPECT_EQ(outcome_kind(failing_vertices({}, 1)), "vertices-count");  // a count mismatch has no row
}

TEST(ExploreSignature, OtherKinds) {
  CaseResult c;
  c.verdict = Verdict::Pass;
  EXPECT_EQ(outcome_kind(c), "");
  c.verdict = Verdict::Crash;
  c.signal = SIGSEGV;
  EXPECT_EQ(outcome_kind(c), "crash-SIGSEGV");
  c.verdict = Verdict::Timeout;
  EXPECT_EQ(outcome_kind(c), "timeout");
  c.verdict = Verdict::KnownDeviation;
  c.cmp.coverage.ran = true;
  c.cmp.coverage.pass = false;
  c.cmp.coverageMask = {kOkEmpty, kExtra, kOkCovered, kMissing};
  EXPECT_EQ(outcome_kind(c), "coverage-extra+missing");
  c.cmp.coverageMask = {kOkEmpty, kMissing};
  EXPECT_EQ(outcome_kind(c), "coverage-missing");
  // Explained by a deviation rule: the rule is the class, whatever layer shows it.
  Deviation d;
  d.rule = "spot-edge-strict";
  c.deviation = d;
  EXPECT_EQ(outcome_kind(c), "rule-spot-edge-strict");
  EXPECT_TRUE(matches_known({"osmesa-llvmpipe", "rule-spot-edge-strict", bit(kSpot)},
                            {"osmesa-llvmpipe", "rule-spot-edge-strict", 0}));
  EXPECT_FALSE(matches_known({"egl-llvmpipe", "rule-spot-edge-strict", bit(kSpot)},
                             {"osmesa-llvmpipe", "rule-spot-edge-strict", 0}));
  c.verdict = Verdict::ResourceLimit;
  EXPECT_EQ(outcome_kind(c), "resource-limit");
}

// By hand from GL's initial state (§2.14.1, tables 6.9/6.10): LIGHT0 is white diffuse and specular,
// the material's specular is black, so a lit draw has no specular term until Material SPECULAR is set.
TEST(ExploreSignature, FeaturesFromText) {
  EXPECT_EQ(describe(scan_features("Begin POINTS\nVertex 0 0\nEnd\n")), "points");
  EXPECT_EQ(describe(scan_features("Begin POINTS\nEnd\n")), "none");  // no vertex: no draw
  const char* spot =
      "Enable LIGHTING\nEnable LIGHT0\nLight LIGHT0 POSITION 1 2 3 1\nLight LIGHT0 SPOT_CUTOFF 90\n"
      "Begin LINES\nVertex 0 0\nVertex 1 1\nEnd\n";
  EXPECT_EQ(describe(scan_features(spot)), "lighting+positional+spot+lines");
  const char* back =
      "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_TWO_SIDE 1\n"
      "Material BACK SPECULAR 1 1 1 1\nShadeModel FLAT\nLineWidth 2\n"
      "Begin TRIANGLES\nMaterial BACK DIFFUSE 1 0 0 1\nVertex 0 0\nEnd\n";
  EXPECT_EQ(describe(scan_features(back)), "lighting+specular+two-side+back-material+flat+polygons");
  const char* off = "Enable LIGHTING\nDisable LIGHTING\nPointSize 3\nBegin POINTS\nVertex 0 0 0 2\nEnd\n";
  EXPECT_EQ(describe(scan_features(off)), "wide-point+clip-w+points");
  EXPECT_EQ(describe(scan_features("Enable LIGHTING\nShadeModel FLAT\n@mesh sphere\n")), "lighting+flat+polygons");
  EXPECT_EQ(parse_features("lighting+spot+lines"), scan_features(spot) & ~bit(kPositional));
  EXPECT_THROW(parse_features("lighting+nonsense"), std::invalid_argument);
}

TEST(ExploreSignature, ExplainedAndKnown) {
  Signature minimal{"osmesa-llvmpipe", "vertices-color-low", bit(kLighting) | bit(kSpot)};
  Signature scene{"osmesa-llvmpipe", "vertices-color-low", bit(kLighting) | bit(kSpot) | bit(kTwoSide) | bit(kLines)};
  EXPECT_TRUE(explained_by(scene, minimal));
  EXPECT_FALSE(explained_by(minimal, scene));
  Signature other = scene;
  other.kind = "vertices-color-high";
  EXPECT_FALSE(explained_by(other, minimal));
  Signature known{"osmesa-llvmpipe", "vertices-color-low",
                  bit(kLighting) | bit(kSpot) | bit(kPositional) | bit(kPoints)};
  Signature found{"osmesa-llvmpipe", "vertices-color-low", bit(kLighting) | bit(kSpot) | bit(kLines)};
  EXPECT_TRUE(matches_known(found, known));  // the primitive kind is where it shows, not why
  found.features |= bit(kTwoSide);
  EXPECT_FALSE(matches_known(found, known));
  // Pure geometry: the primitive kind must match (a polygon's clip is not the far-endpoint line clip).
  Signature farLine{"osmesa-llvmpipe", "vertices-pos", bit(kLines)};
  EXPECT_FALSE(matches_known({"osmesa-llvmpipe", "vertices-pos", bit(kPolygons)}, farLine));
  EXPECT_TRUE(matches_known({"osmesa-llvmpipe", "vertices-pos", bit(kLines) | bit(kPoints)}, farLine));
  // A "mixed" known class explains one-sided findings of the same mechanism, not the reverse.
  Signature flatMixed{"osmesa-llvmpipe", "vertices-color-mixed", bit(kFlat) | bit(kLines)};
  Signature flatLow{"osmesa-llvmpipe", "vertices-color-low", bit(kFlat) | bit(kPolygons)};
  EXPECT_TRUE(matches_known(flatLow, flatMixed));
  EXPECT_FALSE(matches_known({"osmesa-llvmpipe", "vertices-color-mixed", bit(kSpot)},
                             {"osmesa-llvmpipe", "vertices-color-low", bit(kSpot)}));
  EXPECT_EQ(minimal.name(), "osmesa-llvmpipe.vertices-color-low.lighting+spot");
}

}  // namespace
}  // namespace ff::explore
