// Tests of the comparison layers. Every expected value is worked out by hand from the inputs
// written here (no value is taken from the code under test); the comment at each says how.
#include "harness/judge/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "harness/judge/image_stats.h"

namespace ff {
namespace {

OutVertex V(double x, double y, double z = 0.5, double r = 0.5, double g = 0.25, double b = 0.75, double a = 1) {
  OutVertex v;
  v.x = x, v.y = y, v.z = z;
  v.color[0] = r, v.color[1] = g, v.color[2] = b, v.color[3] = a;
  return v;
}

OutPrimitive P(PrimKind k, std::vector<OutVertex> v, int draw = 0) {
  OutPrimitive p;
  p.kind = k;
  p.v = std::move(v);
  p.drawIndex = draw;
  return p;
}

// Bounds chosen so that each sits on a value exactly representable in double.
CompareBounds bounds() {
  CompareBounds b;
  b.color = 1.0 / 64;  // 0.015625
  b.position = 0.5;
  b.depth = 1.0 / 1024;
  b.pixelColor = 2.0 / 256;
  b.derivation = "test";
  return b;
}

Scene scene_expecting(bool vertices, bool coverage = false, bool color = false) {
  Scene s;
  s.expect.vertices = vertices;
  s.expect.coverage = coverage;
  s.expect.color = color;
  return s;
}

Outputs points(std::vector<OutVertex> vs) {
  Outputs o;
  for (auto& v : vs) o.primitives.push_back(P(PrimKind::Point, {v}));
  return o;
}

const double kUp = std::numeric_limits<double>::infinity();

// ---- vertex layer -------------------------------------------------------------------------------

TEST(VertexLayer, IdenticalOutputsPassWithTheSmallestBoundAsMargin) {
  Outputs r = points({V(10, 20), V(30, 40)});
  CompareResult c = compare_outputs(scene_expecting(true), r, r, bounds());
  EXPECT_TRUE(c.vertices.ran);
  EXPECT_TRUE(c.vertices.pass) << c.vertices.summary;
  EXPECT_EQ(c.rows.size(), 14u);                  // 2 vertices x (x,y,z,r,g,b,a)
  EXPECT_EQ(c.vertices.worstMargin, 1.0 / 1024);  // every diff is 0: margin = smallest bound (depth)
  EXPECT_FALSE(c.coverage.ran);
  EXPECT_TRUE(c.passed());
}

TEST(VertexLayer, NotRunUnlessExpected) {
  Outputs r = points({V(10, 20)}), a = points({V(99, 20)});
  CompareResult c = compare_outputs(scene_expecting(false), r, a, bounds());
  EXPECT_FALSE(c.vertices.ran);
  EXPECT_TRUE(c.passed());
}

// x: ref 10, bound 0.5. 10.5 is exactly on the bound (inclusive: passes with margin 0);
// the next double above 10.5 fails by one ulp(10.5) = 2^-49.
TEST(VertexLayer, PositionOnTheBoundPassesOneUlpPastFails) {
  Outputs r = points({V(10, 20)});
  CompareResult in = compare_outputs(scene_expecting(true), r, points({V(10.5, 20)}), bounds());
  EXPECT_TRUE(in.vertices.pass);
  EXPECT_EQ(in.rows[0].field, "x");
  EXPECT_EQ(in.rows[0].margin, 0.0);
  CompareResult out = compare_outputs(scene_expecting(true), r, points({V(std::nextafter(10.5, 11.0), 20)}), bounds());
  EXPECT_FALSE(out.vertices.pass);
  EXPECT_EQ(out.vertices.failures, 1);
  EXPECT_EQ(out.rows[0].margin, -std::ldexp(1.0, -49));
  EXPECT_FALSE(out.rows[0].pass);
}

// y below: ref 20, actual 19.5 - 2^-20 fails by 2^-20; 19.5 + 2^-20 passes with margin 2^-20.
TEST(VertexLayer, PositionBelowJustInsideAndJustPast) {
  Outputs r = points({V(10, 20)});
  const double e = std::ldexp(1.0, -20);
  CompareResult in = compare_outputs(scene_expecting(true), r, points({V(10, 19.5 + e)}), bounds());
  EXPECT_TRUE(in.vertices.pass);
  EXPECT_EQ(in.rows[1].margin, e);
  CompareResult out = compare_outputs(scene_expecting(true), r, points({V(10, 19.5 - e)}), bounds());
  EXPECT_FALSE(out.vertices.pass);
  EXPECT_EQ(out.rows[1].field, "y");
  EXPECT_EQ(out.rows[1].margin, -e);
}

// z: ref 0.5, depth bound 2^-10; colour: ref g 0.25, bound 2^-6. Offsets of the bound ± 2^-20.
TEST(VertexLayer, DepthAndColourJustInsideAndJustPast) {
  Outputs r = points({V(10, 20)});
  const double e = std::ldexp(1.0, -20), dz = 1.0 / 1024, dc = 1.0 / 64;
  auto run = [&](OutVertex v) { return compare_outputs(scene_expecting(true), r, points({v}), bounds()); };
  EXPECT_TRUE(run(V(10, 20, 0.5 + dz - e)).vertices.pass);
  EXPECT_FALSE(run(V(10, 20, 0.5 + dz + e)).vertices.pass);
  EXPECT_TRUE(run(V(10, 20, 0.5, 0.5, 0.25 - dc + e)).vertices.pass);
  CompareResult past = run(V(10, 20, 0.5, 0.5, 0.25 - dc - e));
  EXPECT_FALSE(past.vertices.pass);
  EXPECT_EQ(past.rows[4].field, "g");
  EXPECT_EQ(past.rows[4].diff, -(dc + e));
  EXPECT_EQ(past.vertices.worstMargin, -e);
  EXPECT_TRUE(run(V(10, 20, 0.5, 0.5, 0.25, 0.75, 1 - dc)).vertices.pass);       // alpha on the bound
  EXPECT_FALSE(run(V(10, 20, 0.5, 0.5, 0.25, 0.75, 1 - dc - e)).vertices.pass);  // alpha past it
}

TEST(VertexLayer, NaNFailsUnlessBothSidesAreNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CompareResult both = compare_outputs(scene_expecting(true), points({V(nan, 20)}), points({V(nan, 20)}), bounds());
  EXPECT_TRUE(both.vertices.pass);
  CompareResult one = compare_outputs(scene_expecting(true), points({V(10, 20)}), points({V(nan, 20)}), bounds());
  EXPECT_FALSE(one.vertices.pass);
  EXPECT_EQ(one.rows[0].margin, -kUp);
  CompareResult other = compare_outputs(scene_expecting(true), points({V(nan, 20)}), points({V(10, 20)}), bounds());
  EXPECT_FALSE(other.vertices.pass);
}

TEST(VertexLayer, EqualInfinitiesMatch) {
  CompareResult c = compare_outputs(scene_expecting(true), points({V(kUp, 20)}), points({V(kUp, 20)}), bounds());
  EXPECT_TRUE(c.vertices.pass);
  EXPECT_EQ(c.rows[0].diff, 0.0);
  CompareResult d = compare_outputs(scene_expecting(true), points({V(kUp, 20)}), points({V(1e300, 20)}), bounds());
  EXPECT_FALSE(d.vertices.pass);
}

TEST(VertexLayer, CountMismatchFailsAndNamesTheDraw) {
  Outputs r, a;
  r.primitives = {P(PrimKind::Point, {V(1, 1)}, 0), P(PrimKind::Point, {V(2, 2)}, 1), P(PrimKind::Point, {V(3, 3)}, 1)};
  a.primitives = {P(PrimKind::Point, {V(1, 1)}, 0), P(PrimKind::Point, {V(2, 2)}, 1)};
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_FALSE(c.vertices.pass);
  EXPECT_NE(c.vertices.summary.find("draw 1: reference has 2 primitives, GL has 1"), std::string::npos)
      << c.vertices.summary;
  EXPECT_EQ(c.vertices.summary.find("draw 0"), std::string::npos) << c.vertices.summary;
}

TEST(VertexLayer, ExtraGLPrimitiveFails) {
  CompareResult c = compare_outputs(scene_expecting(true), points({V(1, 1)}), points({V(1, 1), V(2, 2)}), bounds());
  EXPECT_FALSE(c.vertices.pass);
  EXPECT_NE(c.vertices.summary.find("reference has 1 primitives, GL has 2"), std::string::npos);
}

TEST(VertexLayer, GLWithoutDrawIndicesIsMatchedAsOneStream) {
  Outputs r, a;
  r.primitives = {P(PrimKind::Point, {V(1, 1)}, 0), P(PrimKind::Point, {V(2, 2)}, 1)};
  a.primitives = {P(PrimKind::Point, {V(1, 1)}, 0), P(PrimKind::Point, {V(2, 2)}, 0)};
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_TRUE(c.vertices.pass) << c.vertices.summary;
  EXPECT_FALSE(c.notes.empty());
}

TEST(VertexLayer, KindMustMatch) {
  Outputs r, a;
  r.primitives = {P(PrimKind::Point, {V(1, 1)})};
  a.primitives = {P(PrimKind::Line, {V(1, 1), V(5, 1)})};
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_FALSE(c.vertices.pass);
  EXPECT_NE(c.vertices.summary.find("reference POINT, GL LINE"), std::string::npos) << c.vertices.summary;
}

// LINE and LINE_RESET tokens differ only in the stipple counter (§5.3): the same primitive.
TEST(VertexLayer, LineAndLineResetAreTheSameKind) {
  Outputs r, a;
  r.primitives = {P(PrimKind::Line, {V(1, 1), V(5, 1)})};
  a.primitives = {P(PrimKind::LineReset, {V(1, 1), V(5, 1)})};
  EXPECT_TRUE(compare_outputs(scene_expecting(true), r, a, bounds()).vertices.pass);
}

// A line's endpoints are ordered: the reversed segment is not the same primitive in feedback.
TEST(VertexLayer, LineVertexOrderIsNotRotated) {
  Outputs r, a;
  r.primitives = {P(PrimKind::Line, {V(1, 1), V(5, 1)})};
  a.primitives = {P(PrimKind::Line, {V(5, 1), V(1, 1)})};
  EXPECT_FALSE(compare_outputs(scene_expecting(true), r, a, bounds()).vertices.pass);
}

// Quad v0..v3 (distinct positions and colours so a wrong pairing cannot pass).
std::vector<OutVertex> quad() {
  return {V(0, 0, 0.1, 0.1), V(10, 0, 0.2, 0.2), V(10, 10, 0.3, 0.3), V(0, 10, 0.4, 0.4)};
}

TEST(VertexLayer, PolygonFanSplitAccepted) {
  auto q = quad();
  Outputs r, a;
  r.primitives = {P(PrimKind::Polygon, q)};
  a.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[2]}), P(PrimKind::Polygon, {q[0], q[2], q[3]})};
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_TRUE(c.vertices.pass) << c.vertices.summary;
  EXPECT_EQ(c.rows.size(), 42u);  // 2 triangles x 3 vertices x 7 fields
  EXPECT_EQ(c.rows.back().prim, 1);
}

// The same quad split about v3: (v0,v1,v3), (v1,v2,v3) = fan (v3,v0,v1), (v3,v1,v2), rotated.
TEST(VertexLayer, PolygonFanAboutAnotherApexAccepted) {
  auto q = quad();
  Outputs r, a;
  r.primitives = {P(PrimKind::Polygon, q)};
  a.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[3]}), P(PrimKind::Polygon, {q[1], q[2], q[3]})};
  EXPECT_TRUE(compare_outputs(scene_expecting(true), r, a, bounds()).vertices.pass);
}

TEST(VertexLayer, PolygonSplitThatIsNoFanFails) {
  auto q = quad();
  Outputs r, a;
  r.primitives = {P(PrimKind::Polygon, q)};
  a.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[2]}), P(PrimKind::Polygon, {q[0], q[1], q[3]})};
  EXPECT_FALSE(compare_outputs(scene_expecting(true), r, a, bounds()).vertices.pass);
}

TEST(VertexLayer, PolygonSplitWithATriangleMissingFailsAsCount) {
  auto q = quad();
  Outputs r, a;
  r.primitives = {P(PrimKind::Polygon, q)};
  a.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[2]})};
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_FALSE(c.vertices.pass);
  EXPECT_NE(c.vertices.summary.find("GL has 1"), std::string::npos) << c.vertices.summary;
}

// A clipper that repeats the vertex lying on a clip plane (v1 here) returns the quad as the fan of
// (v0, v1, v1, v2, v3): triangles (v0,v1,v1), (v0,v1,v2), (v0,v2,v3). §2.12 leaves the repeat open, so
// the zero-area triangle is left out and the rest is the quad's fan (by hand: 2 triangles x 21 values).
TEST(VertexLayer, ZeroAreaClipTriangleFromARepeatedVertexIsLeftOut) {
  auto q = quad();
  Outputs r, a;
  r.primitives = {P(PrimKind::Polygon, q)};
  a.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[1]}), P(PrimKind::Polygon, {q[0], q[1], q[2]}),
                  P(PrimKind::Polygon, {q[0], q[2], q[3]})};
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_TRUE(c.vertices.pass) << c.vertices.summary;
  EXPECT_EQ(c.rows.size(), 42u);
  ASSERT_FALSE(c.notes.empty());
}

// An extra triangle with area is still an extra primitive; so is a zero-area one the count does not need.
TEST(VertexLayer, ExtraTriangleWithAreaStillFails) {
  auto q = quad();
  Outputs r, a;
  r.primitives = {P(PrimKind::Polygon, q)};
  a.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[3]}), P(PrimKind::Polygon, {q[0], q[1], q[2]}),
                  P(PrimKind::Polygon, {q[0], q[2], q[3]})};
  EXPECT_FALSE(compare_outputs(scene_expecting(true), r, a, bounds()).vertices.pass);
  Outputs r1, a1;
  r1.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[1]})};  // the reference's own degenerate triangle
  a1.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[1]})};
  EXPECT_TRUE(compare_outputs(scene_expecting(true), r1, a1, bounds()).vertices.pass);
}

TEST(VertexLayer, TriangleRotationAcceptedReflectionNot) {
  auto q = quad();
  Outputs r, rot, refl;
  r.primitives = {P(PrimKind::Polygon, {q[0], q[1], q[2]})};
  rot.primitives = {P(PrimKind::Polygon, {q[1], q[2], q[0]})};
  refl.primitives = {P(PrimKind::Polygon, {q[0], q[2], q[1]})};  // opposite winding
  EXPECT_TRUE(compare_outputs(scene_expecting(true), r, rot, bounds()).vertices.pass);
  EXPECT_FALSE(compare_outputs(scene_expecting(true), r, refl, bounds()).vertices.pass);
}

// In the fan-split comparison a value just past the bound still fails (x of v2 + 0.5 + 2^-20).
TEST(VertexLayer, PolygonFanSplitStillChecksValues) {
  auto q = quad();
  Outputs r, a;
  r.primitives = {P(PrimKind::Polygon, q)};
  OutVertex bad = q[2];
  bad.x += 0.5 + std::ldexp(1.0, -20);
  a.primitives = {P(PrimKind::Polygon, {q[0], q[1], bad}), P(PrimKind::Polygon, {q[0], bad, q[3]})};
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_FALSE(c.vertices.pass);
  EXPECT_EQ(c.vertices.worstMargin, -std::ldexp(1.0, -20));
}

TEST(VertexLayer, SecondaryColourIsNotComparedButNoted) {
  Outputs r = points({V(1, 1)}), a = points({V(1, 1)});
  r.primitives[0].v[0].secondary[1] = 0.5;  // GL feedback cannot report it
  CompareResult c = compare_outputs(scene_expecting(true), r, a, bounds());
  EXPECT_TRUE(c.vertices.pass);
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("secondary"), std::string::npos);
}

TEST(VertexLayer, FailingRowsFirst) {
  CompareResult c = compare_outputs(scene_expecting(true), points({V(1, 1)}), points({V(1, 3)}), bounds());
  auto rows = failing_first(c.rows);
  EXPECT_EQ(rows[0].field, "y");
  EXPECT_FALSE(rows[0].pass);
  EXPECT_EQ(rows[1].field, "x");
}

// ---- images ---------------------------------------------------------------------------------

Image image(int w, int h, float r = 0, float g = 0, float b = 0, float a = 0) {
  Image im;
  im.width = w, im.height = h;
  im.rgba.resize(static_cast<size_t>(w) * h * 4);
  for (size_t i = 0; i < im.rgba.size(); i += 4)
    im.rgba[i] = r, im.rgba[i + 1] = g, im.rgba[i + 2] = b, im.rgba[i + 3] = a;
  return im;
}

void set(Image& im, int x, int y, float r, float g, float b, float a) {
  float* p = im.at(x, y);
  p[0] = r, p[1] = g, p[2] = b, p[3] = a;
}

// 4x1 strip, classes Must, MustNot, May, Must.
Outputs coverage_ref() {
  Outputs o;
  o.image = image(4, 1);
  set(o.image, 0, 0, 1, 1, 1, 1);
  set(o.image, 3, 0, 1, 1, 1, 1);
  o.coverage = {Coverage::Must, Coverage::MustNot, Coverage::May, Coverage::Must};
  return o;
}

TEST(CoverageLayer, IdenticalPasses) {
  Outputs r = coverage_ref();
  CompareResult c = compare_outputs(scene_expecting(false, true), r, r, bounds());
  EXPECT_TRUE(c.coverage.ran);
  EXPECT_TRUE(c.coverage.pass) << c.coverage.summary;
  EXPECT_EQ(c.coverageMask, (std::vector<std::uint8_t>{kOkCovered, kOkEmpty, kMay, kOkCovered}));
}

TEST(CoverageLayer, MissingExtraAndMay) {
  Outputs r = coverage_ref(), a;
  a.image = image(4, 1);
  set(a.image, 0, 0, 0, 0, 0, 1);     // alpha only: covered (differs from clear 0,0,0,0)
  set(a.image, 1, 0, 0.2f, 0, 0, 0);  // red only, alpha 0: covered too -> extra on a MUST-NOT
  set(a.image, 2, 0, 1, 1, 1, 1);     // MAY covered: fine
  // pixel 3 left at the clear colour: a MUST pixel missing
  CompareResult c = compare_outputs(scene_expecting(false, true), r, a, bounds());
  EXPECT_FALSE(c.coverage.pass);
  EXPECT_EQ(c.coverage.failures, 2);
  EXPECT_EQ(c.coverageMask, (std::vector<std::uint8_t>{kOkCovered, kExtra, kMay, kMissing}));
  EXPECT_NE(c.coverage.summary.find("1 extra, 1 missing, 1 MAY"), std::string::npos) << c.coverage.summary;
}

TEST(CoverageLayer, MayPixelUncoveredIsFine) {
  Outputs r = coverage_ref(), a = coverage_ref();
  set(a.image, 2, 0, 0, 0, 0, 0);
  EXPECT_TRUE(compare_outputs(scene_expecting(false, true), r, a, bounds()).coverage.pass);
}

TEST(CoverageLayer, CoveredMeansDiffersFromTheClearColour) {
  Scene s = scene_expecting(false, true);
  Call cc;
  cc.op = Op::ClearColor;
  cc.v = {0.25f, 0.25f, 0.25f, 2.0f};  // alpha clamps to 1 (§4.2.3)
  Call clear;
  clear.op = Op::Clear;
  s.calls = {cc, clear};
  float k[4];
  scene_clear_color(s, k);
  EXPECT_EQ(k[3], 1.0f);
  Outputs r = coverage_ref(), a;
  a.image = image(4, 1, 0.25f, 0.25f, 0.25f, 1);  // all clear colour: nothing covered
  set(a.image, 0, 0, 1, 1, 1, 1);
  CompareResult c = compare_outputs(s, r, a, bounds());
  EXPECT_EQ(c.coverageMask, (std::vector<std::uint8_t>{kOkCovered, kOkEmpty, kMay, kMissing}));
}

TEST(CoverageLayer, SkippedWithoutReferenceClasses) {
  Outputs r = coverage_ref();
  r.coverage.clear();
  CompareResult c = compare_outputs(scene_expecting(false, true), r, r, bounds());
  EXPECT_FALSE(c.coverage.ran);
  EXPECT_FALSE(c.notes.empty());
}

TEST(CoverageLayer, NoGLImageFails) {
  Outputs r = coverage_ref(), a;
  CompareResult c = compare_outputs(scene_expecting(false, true), r, a, bounds());
  EXPECT_FALSE(c.coverage.pass);
  EXPECT_NE(c.coverage.summary.find("GL produced no image"), std::string::npos);
}

// Colour layer, pixelColor bound 2/256 = 2^-7: ref 0.5 at the Must pixel 0. Offsets ± 2^-12 are
// far above float's ulp at 0.5 (2^-24), so the perturbed float values stay on their side.
TEST(ColorLayer, CoveredMustPixelsWithinTheBound) {
  const float e = std::ldexp(1.0f, -12), bound = 1.0f / 128;
  Outputs r = coverage_ref();
  set(r.image, 0, 0, 0.5f, 0.5f, 0.5f, 1);
  Outputs a = r;
  CompareResult same = compare_outputs(scene_expecting(false, false, true), r, a, bounds());
  EXPECT_TRUE(same.color.ran);
  EXPECT_TRUE(same.color.pass);
  EXPECT_EQ(same.color.worstMargin, 1.0 / 128);
  set(a.image, 0, 0, 0.5f + bound - e, 0.5f, 0.5f, 1);
  CompareResult in = compare_outputs(scene_expecting(false, false, true), r, a, bounds());
  EXPECT_TRUE(in.color.pass) << in.color.summary;
  EXPECT_DOUBLE_EQ(in.color.worstMargin, e);
  set(a.image, 0, 0, 0.5f + bound + e, 0.5f, 0.5f, 1);
  CompareResult out = compare_outputs(scene_expecting(false, false, true), r, a, bounds());
  EXPECT_FALSE(out.color.pass);
  EXPECT_EQ(out.color.failures, 1);
  EXPECT_DOUBLE_EQ(out.color.worstMargin, -e);
}

// The MAY pixel 2 and uncovered GL pixels take no part in the colour layer.
TEST(ColorLayer, OnlyMustPixelsCoveredByGL) {
  Outputs r = coverage_ref(), a = coverage_ref();
  set(a.image, 2, 0, 0.9f, 0.1f, 0.1f, 1);  // MAY pixel, any colour
  set(a.image, 3, 0, 0, 0, 0, 0);           // missing: a coverage matter, not a colour one
  CompareResult c = compare_outputs(scene_expecting(false, false, true), r, a, bounds());
  EXPECT_TRUE(c.color.pass) << c.color.summary;
  EXPECT_NE(c.color.summary.find("1 of 1 covered"), std::string::npos) << c.color.summary;
}

// Writer counts (Outputs::writers) decide which pixels the colour layer compares: pixel 0 (Must, one
// writer) and pixel 2 (May, one writer, written by both) are compared; pixel 3 (Must, two writers)
// is not, since GL may legally show the other primitive's fragment there.
TEST(ColorLayer, ComparesOnlyWhereOnePrimitiveMayWrite) {
  Outputs r = coverage_ref();
  r.writers = {1, 0, 1, 2};
  set(r.image, 2, 0, 0.6f, 0.6f, 0.6f, 1);
  Outputs a = r;
  a.writers.clear();
  set(a.image, 3, 0, 0.5f, 0.2f, 0.2f, 1);  // another primitive's colour where two may write
  CompareResult c = compare_outputs(scene_expecting(false, false, true), r, a, bounds());
  EXPECT_TRUE(c.color.pass) << c.color.summary;
  EXPECT_NE(c.color.summary.find("2 of 2 covered"), std::string::npos) << c.color.summary;
  EXPECT_NE(c.color.summary.find("1 covered pixels two primitives may write not compared"), std::string::npos)
      << c.color.summary;
  set(a.image, 2, 0, 0.9f, 0.6f, 0.6f, 1);  // the one writer's colour is determined: 0.3 off fails
  EXPECT_FALSE(compare_outputs(scene_expecting(false, false, true), r, a, bounds()).color.pass);
}

// §3.4.1 rule 1 in the coverage layer: a 3x3 map with a NEAR centre and MAY around it. GL writing
// only the corner (0,0) leaves the centre empty but a fragment one unit away: moved, pass. GL
// writing nothing: the centre's whole neighbourhood lies inside the window and is empty: missing.
TEST(CoverageLayer, NearPixelIsSatisfiedByAFragmentOneUnitAway) {
  Outputs r;
  r.image = image(3, 3);
  set(r.image, 1, 1, 1, 1, 1, 1);
  r.coverage.assign(9, Coverage::May);
  r.coverage[4] = Coverage::Near;
  Outputs a;
  a.image = image(3, 3);
  set(a.image, 0, 0, 1, 1, 1, 1);
  CompareResult moved = compare_outputs(scene_expecting(false, true), r, a, bounds());
  EXPECT_TRUE(moved.coverage.pass) << moved.coverage.summary;
  EXPECT_EQ(moved.coverageMask[4], kMoved);
  EXPECT_NE(moved.coverage.summary.find("1 line fragments moved by one unit"), std::string::npos)
      << moved.coverage.summary;
  a.image = image(3, 3);
  CompareResult none = compare_outputs(scene_expecting(false, true), r, a, bounds());
  EXPECT_FALSE(none.coverage.pass);
  EXPECT_EQ(none.coverageMask[4], kMissing);
}

Scene scene_with_budget(double lo, double hi, long plo, long phi) {
  Scene s;
  s.expect.image = FuzzyBudget{lo, hi, plo, phi};
  return s;
}

// 2x2 images at 0.2 (8-bit 51). One pixel at 52/255 differs by exactly one 8-bit step.
Outputs grey2x2() {
  Outputs o;
  o.image = image(2, 2, 0.2f, 0.2f, 0.2f, 1);
  return o;
}

TEST(ImageBudget, ZeroZeroMeansIdentical) {
  Outputs r = grey2x2(), a = grey2x2();
  EXPECT_TRUE(compare_outputs(scene_with_budget(0, 0, 0, 0), r, a, bounds()).image.pass);
  set(a.image, 1, 1, 52.0f / 255, 0.2f, 0.2f, 1);
  CompareResult c = compare_outputs(scene_with_budget(0, 0, 0, 0), r, a, bounds());
  EXPECT_FALSE(c.image.pass);
  EXPECT_NE(c.image.summary.find("max difference 1"), std::string::npos) << c.image.summary;
  EXPECT_NE(c.image.summary.find("1 differing pixels"), std::string::npos) << c.image.summary;
}

// 0.2 * 255 = 51.0 and (0.2 + 0.4/255) * 255 = 51.4 both round to 51: below half a step the
// budget sees no difference (it is defined on 8-bit images, as WPT's screenshots are).
TEST(ImageBudget, SubHalfStepDifferenceIsInvisible) {
  Outputs r = grey2x2(), a = grey2x2();
  set(a.image, 0, 0, 0.2f + 0.4f / 255, 0.2f, 0.2f, 1);
  EXPECT_TRUE(compare_outputs(scene_with_budget(0, 0, 0, 0), r, a, bounds()).image.pass);
}

TEST(ImageBudget, Ranges) {
  Outputs r = grey2x2(), a = grey2x2();
  set(a.image, 1, 1, 52.0f / 255, 0.2f, 0.2f, 1);  // max diff 1, one pixel
  EXPECT_TRUE(compare_outputs(scene_with_budget(0, 1, 0, 1), r, a, bounds()).image.pass);
  EXPECT_TRUE(compare_outputs(scene_with_budget(1, 1, 1, 1), r, a, bounds()).image.pass);
  EXPECT_FALSE(compare_outputs(scene_with_budget(2, 3, 0, 4), r, a, bounds()).image.pass);  // diff below range
  EXPECT_FALSE(compare_outputs(scene_with_budget(0, 1, 2, 4), r, a, bounds()).image.pass);  // count below range
  set(a.image, 0, 0, 0.2f, 54.0f / 255, 0.2f, 1);  // second pixel, 3 steps in green
  EXPECT_FALSE(compare_outputs(scene_with_budget(0, 2, 0, 4), r, a, bounds()).image.pass);  // 3 > 2
  EXPECT_FALSE(compare_outputs(scene_with_budget(0, 3, 0, 1), r, a, bounds()).image.pass);  // 2 pixels > 1
  EXPECT_TRUE(compare_outputs(scene_with_budget(0, 3, 0, 2), r, a, bounds()).image.pass);
}

// WPT: a lower bound above 0 fails an identical image (the case notices when it starts to match).
TEST(ImageBudget, LowerBoundFailsIdenticalImages) {
  Outputs r = grey2x2();
  EXPECT_FALSE(compare_outputs(scene_with_budget(1, 2, 1, 1), r, r, bounds()).image.pass);
}

TEST(ImageBudget, NaNAgainstANumberIsTheLargestDifference) {
  Outputs r = grey2x2(), a = grey2x2();
  set(a.image, 0, 0, std::nanf(""), 0.2f, 0.2f, 1);
  EXPECT_FALSE(compare_outputs(scene_with_budget(0, 254, 0, 4), r, a, bounds()).image.pass);
  EXPECT_TRUE(compare_outputs(scene_with_budget(0, 255, 0, 4), r, a, bounds()).image.pass);
}

TEST(ImageStatistics, SizeMismatchIsAFailureEvenWithoutImageExpectations) {
  Outputs r = grey2x2(), a;
  a.image = image(2, 3);
  CompareResult c = compare_outputs(scene_expecting(false), r, a, bounds());
  EXPECT_FALSE(c.passed());
  EXPECT_FALSE(c.haveImageStats);
  EXPECT_NE(c.image.summary.find("reference 2x2, GL 2x3"), std::string::npos) << c.image.summary;
}

// Reference all zero, actual one channel of pixel (1,0) at 3/255, 2x2 RGBA = 16 values:
// max 3 steps at (1,0); mean 3/16 = 0.1875; rms sqrt(9/16) = 0.75 steps; failing (> 2/256) 1;
// PSNR = 20 log10(1 / rms) with rms in colour units = 20 log10(255 / 0.75).
TEST(ImageStatistics, HandComputedFigures) {
  Outputs r, a;
  r.image = image(2, 2);
  a.image = image(2, 2);
  set(a.image, 1, 0, 0, 3.0f / 255, 0, 0);
  CompareResult c = compare_outputs(scene_expecting(false), r, a, bounds());
  ASSERT_TRUE(c.haveImageStats);
  EXPECT_NEAR(c.maxError, 3.0, 1e-5);
  EXPECT_EQ(c.maxX, 1);
  EXPECT_EQ(c.maxY, 0);
  EXPECT_NEAR(c.meanError, 0.1875, 1e-6);
  EXPECT_NEAR(c.rmsError, 0.75, 1e-6);
  EXPECT_NEAR(c.psnr, 20 * std::log10(255.0 / 0.75), 1e-4);
  EXPECT_EQ(c.failingPixels, 1);
  EXPECT_FLOAT_EQ(c.diff.at(1, 0)[1], 3.0f / 255);
  EXPECT_EQ(c.nanPixels, 0);
}

TEST(ImageStatistics, CountsNaNPixels) {
  Outputs r = grey2x2(), a = grey2x2();
  set(a.image, 0, 1, 0.2f, 0.2f, 0.2f, std::nanf(""));
  set(a.image, 1, 1, std::nanf(""), std::nanf(""), 0.2f, 1);
  EXPECT_EQ(compare_outputs(scene_expecting(false), r, a, bounds()).nanPixels, 2);
}

}  // namespace
}  // namespace ff
