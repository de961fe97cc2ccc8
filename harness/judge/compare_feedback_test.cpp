// Tests of the raster-position and feedback layers. Expected verdicts are worked out by hand from the
// inputs written here; token values are GL 2.1's (Table 5.3 / glenum.h).
#include <gtest/gtest.h>

#include "harness/judge/compare.h"
#include "ref/glenum.h"

namespace ff {
namespace {

CompareBounds bounds() {
  CompareBounds b;
  b.color = 1.0 / 64;
  b.position = 0.5;
  b.depth = 1.0 / 1024;
  b.clipW = 1.0 / 1024;
  return b;
}

RasterPosRecord raster(bool valid, double x, double y) {
  RasterPosRecord r;
  r.valid = valid;
  r.pos[0] = x, r.pos[1] = y, r.pos[2] = 0.5, r.pos[3] = 1;
  r.color[0] = 0.5;
  r.distance = 5, r.zDistance = 3, r.distanceBound = 1e-3, r.wBound = 1e-3;
  return r;
}

Scene raster_scene(int n) {
  Scene s;
  s.expect.rasterPos = true;
  for (int i = 0; i < n; ++i) s.calls.push_back(Call{Op::RasterPos, {}, {1, 2, 0, 1}, 10 + i});
  return s;
}

TEST(RasterLayer, WithinBoundsAndTheDistanceApproximation) {
  Outputs ref, gl;
  ref.rasterPos = {raster(true, 1, 2)};
  gl.rasterPos = {raster(true, 1.25, 2)};  // 0.25 px off, bound 0.5
  gl.rasterPos[0].distance = 3.0005;       // §3.10's |z_e| (3) within 1e-3
  CompareResult out;
  compare_raster_pos(raster_scene(1), ref, gl, bounds(), out);
  EXPECT_TRUE(out.rasterPos.ran);
  EXPECT_TRUE(out.rasterPos.pass) << out.rasterPos.summary;
  // valid + x y z w + r g b a + sr sg sb + distance = 13 values
  EXPECT_EQ(out.rows.size(), 13u);
}

TEST(RasterLayer, ValidBitColourAndCount) {
  Outputs ref, gl;
  ref.rasterPos = {raster(true, 1, 2), raster(false, 0, 0), raster(true, 3, 3)};
  gl.rasterPos = {raster(false, 1, 2), raster(false, 9, 9), raster(true, 3, 3)};
  gl.rasterPos[2].color[0] = 0.5 + 1.0 / 32;  // twice the colour bound
  CompareResult out;
  compare_raster_pos(raster_scene(3), ref, gl, bounds(), out);
  EXPECT_FALSE(out.rasterPos.pass);
  EXPECT_EQ(out.rasterPos.failures, 2);  // record 0's valid bit; record 2's red. Record 1: indeterminate
  EXPECT_NE(out.rasterPos.summary.find("line 10"), std::string::npos) << out.rasterPos.summary;
  gl.rasterPos.pop_back();
  CompareResult out2;
  compare_raster_pos(raster_scene(3), ref, gl, bounds(), out2);
  EXPECT_FALSE(out2.rasterPos.pass);  // 3 against 2 records
}

OutVertex V(double x, double y, double z) {
  OutVertex v;
  v.x = x, v.y = y, v.z = z;
  return v;
}

// One LINE_STRIP of three vertices: two segments of draw 0.
Scene strip_scene(gl::Enum type) {
  Scene s;
  s.expect.feedbackType = type;
  s.calls = {Call{Op::Begin, {gl::LINE_STRIP}, {}}, Call{Op::End, {}, {}}};
  return s;
}

Outputs strip_ref() {
  Outputs r;
  r.primitives = {OutPrimitive{PrimKind::Line, {V(1, 1, 0.5), V(5, 2, 0.5)}, 0},
                  OutPrimitive{PrimKind::Line, {V(5, 2, 0.5), V(9, 7, 0.25)}, 0}};
  return r;
}

Outputs strip_gl(float firstToken, gl::Enum type) {
  Outputs g;
  g.feedbackType = type;
  const float line = static_cast<float>(gl::LINE_TOKEN);
  if (type == gl::FB_2D)
    g.feedback = {float(gl::PASS_THROUGH_TOKEN), 0, firstToken, 1, 1, 5, 2, line, 5, 2, 9, 7};
  else
    g.feedback = {float(gl::PASS_THROUGH_TOKEN), 0, firstToken, 1, 1, 0.5f, 5, 2, 0.5f, line, 5, 2, 0.5f, 9, 7, 0.25f};
  return g;
}

TEST(FeedbackLayer, StripWithItsResetToken) {
  for (gl::Enum t : {gl::FB_2D, gl::FB_3D}) {
    CompareResult out;
    compare_feedback(strip_scene(t), strip_ref(), strip_gl(float(gl::LINE_RESET_TOKEN), t), bounds(), out);
    EXPECT_TRUE(out.feedback.pass) << out.feedback.summary;
    // 2 lines × 2 vertices × (x y, or x y z)
    EXPECT_EQ(out.rows.size(), t == gl::FB_2D ? 8u : 12u);
    EXPECT_EQ(out.rows[0].field, "fb.x");
  }
}

TEST(FeedbackLayer, FirstStripSegmentWithoutResetFails) {
  CompareResult out;
  compare_feedback(strip_scene(gl::FB_3D), strip_ref(), strip_gl(float(gl::LINE_TOKEN), gl::FB_3D), bounds(), out);
  EXPECT_FALSE(out.feedback.pass);
  EXPECT_NE(out.feedback.summary.find("LINE_RESET_TOKEN"), std::string::npos) << out.feedback.summary;
}

TEST(FeedbackLayer, WrongTypeOrStrayTokens) {
  CompareResult out;
  compare_feedback(strip_scene(gl::FB_3D_COLOR), strip_ref(), strip_gl(float(gl::LINE_RESET_TOKEN), gl::FB_3D),
                   bounds(), out);
  EXPECT_FALSE(out.feedback.pass);  // GL answered another type
  Outputs g = strip_gl(float(gl::LINE_RESET_TOKEN), gl::FB_3D);
  g.feedback.insert(g.feedback.end(), {float(gl::BITMAP_TOKEN), 1, 1, 0});  // a raster-position block
  CompareResult out2;
  compare_feedback(strip_scene(gl::FB_3D), strip_ref(), g, bounds(), out2);
  EXPECT_FALSE(out2.feedback.pass);
  Outputs cut = strip_gl(float(gl::LINE_RESET_TOKEN), gl::FB_3D);
  cut.feedback.pop_back();  // the last vertex cut short
  CompareResult out3;
  compare_feedback(strip_scene(gl::FB_3D), strip_ref(), cut, bounds(), out3);
  EXPECT_FALSE(out3.feedback.pass);
}

// 3D_COLOR_TEXTURE: texture coordinates are (0,0,0,1) exactly; anything else fails.
TEST(FeedbackLayer, TextureCoordinatesAreExact) {
  Scene s;
  s.expect.feedbackType = gl::FB_3D_COLOR_TEXTURE;
  s.calls = {Call{Op::Begin, {gl::POINTS}, {}}, Call{Op::End, {}, {}}};
  Outputs r;
  r.primitives = {OutPrimitive{PrimKind::Point, {V(2, 3, 0.5)}, 0}};
  Outputs g;
  g.feedbackType = gl::FB_3D_COLOR_TEXTURE;
  g.feedback = {float(gl::PASS_THROUGH_TOKEN), 0, float(gl::POINT_TOKEN), 2, 3, 0.5f, 0, 0, 0, 1, 0, 0, 0, 1};
  CompareResult ok;
  compare_feedback(s, r, g, bounds(), ok);
  EXPECT_TRUE(ok.feedback.pass) << ok.feedback.summary;
  g.feedback[13] = 0.5f;  // q
  CompareResult bad;
  compare_feedback(s, r, g, bounds(), bad);
  EXPECT_FALSE(bad.feedback.pass);
}

}  // namespace
}  // namespace ff
