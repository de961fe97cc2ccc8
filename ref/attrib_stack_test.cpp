// The attribute stack (GL 2.1 §6.1.14) on the reference machine. Expected values come from the spec's
// group tables and hand calculation: an unlit vertex's colour is the current colour (§2.14.6 with
// LIGHTING off), so a point's feedback colour shows which CURRENT_BIT state a pop brought back.
#include "ref/attrib_stack.h"

#include <gtest/gtest.h>

#include "ref/machine.h"

namespace ff::ref {
namespace {

// Draws one point at the window's centre (its colour is then read from the outputs).
void draw_point(Machine<double>& m) {
  m.begin(gl::POINTS);
  m.vertex(0, 0, 0, 1);
  m.end();
}

TEST(AttribStack, CurrentBitRestoresTheColourOnly) {
  Machine<double> m(8, 8);
  m.color(1, 0, 0, 1);
  m.point_size(3);
  m.push_attrib(gl::CURRENT_BIT);
  m.color(0, 1, 0, 1);
  m.point_size(5);  // POINT_BIT was not pushed: stays 5
  m.pop_attrib();
  draw_point(m);
  const Outputs o = m.finish();
  ASSERT_EQ(o.primitives.size(), 1u);
  EXPECT_EQ(o.primitives[0].v[0].color[0], 1.0f);  // red again (hand: the saved current colour)
  EXPECT_EQ(o.primitives[0].v[0].color[1], 0.0f);
  EXPECT_TRUE(o.glErrors.empty());
  // Size 5 (not 3): a 5x5 square centred on pixel (4,4) covers pixels 2..6 (§3.3.1, hand count).
  EXPECT_GT(o.image.at(2, 2)[0], 0.5f);
}

TEST(AttribStack, EnableBitRestoresEnablesNotParameters) {
  Machine<double> m(8, 8);
  const float diffuse[4] = {0.5f, 0.25f, 0.125f, 1};
  m.push_attrib(gl::ENABLE_BIT);
  m.enable(gl::LIGHTING, true);
  m.enable(gl::LIGHT3, true);
  m.enable(gl::CULL_FACE, true);
  m.material(gl::FRONT, gl::DIFFUSE, diffuse);  // LIGHTING_BIT state: not restored by ENABLE_BIT
  m.pop_attrib();
  EXPECT_FALSE(m.lighting().enabled);
  EXPECT_FALSE(m.lighting().lights[3].enabled);
  EXPECT_EQ(m.lighting().material[0].diffuse.y, double(0.25f));
}

TEST(AttribStack, LightingBitRestoresLightsMaterialAndTheirEnables) {
  Machine<double> m(8, 8);
  const float red[4] = {1, 0, 0, 1};
  m.enable(gl::LIGHT0, true);
  m.push_attrib(gl::LIGHTING_BIT);
  m.enable(gl::LIGHT0, false);
  m.enable(gl::LIGHTING, true);
  m.light(gl::LIGHT0, gl::DIFFUSE, red);
  m.pop_attrib();
  EXPECT_TRUE(m.lighting().lights[0].enabled);  // LIGHTi enables are in both groups (§6.1.14)
  EXPECT_FALSE(m.lighting().enabled);
  EXPECT_EQ(m.lighting().lights[0].diffuse.y, 1.0);  // LIGHT0's initial diffuse (1,1,1,1), Table 6.12
}

TEST(AttribStack, SixteenPushesThenOverflowAndUnderflowChangeNothing) {
  Machine<double> m(8, 8);
  m.color(1, 0, 0, 1);
  for (int i = 0; i < 16; ++i) m.push_attrib(gl::CURRENT_BIT);  // MAX_ATTRIB_STACK_DEPTH = 16
  m.color(0, 1, 0, 1);
  m.push_attrib(gl::ALL_ATTRIB_BITS);  // the 17th: STACK_OVERFLOW, nothing pushed
  m.color(0, 0, 1, 1);
  m.pop_attrib();  // pops the 16th entry: red, not the green the 17th would have saved
  draw_point(m);
  for (int i = 0; i < 15; ++i) m.pop_attrib();
  m.color(0, 0, 1, 1);
  m.pop_attrib();  // empty: STACK_UNDERFLOW, the colour stays blue
  draw_point(m);
  const Outputs o = m.finish();
  ASSERT_EQ(o.primitives.size(), 2u);
  EXPECT_EQ(o.primitives[0].v[0].color[0], 1.0f);
  EXPECT_EQ(o.primitives[1].v[0].color[2], 1.0f);
  EXPECT_EQ(o.glErrors, (std::vector<std::uint32_t>{gl::STACK_OVERFLOW, gl::STACK_UNDERFLOW}));
}

TEST(AttribStack, TransformBitRestoresMatrixModeAndClipPlanesNotMatrices) {
  Machine<double> m(8, 8);
  const float plane[4] = {1, 0, 0, 0};
  m.push_attrib(gl::TRANSFORM_BIT);
  m.matrix_mode(gl::PROJECTION);
  m.clip_plane(gl::CLIP_PLANE0, plane);
  m.enable(gl::CLIP_PLANE0, true);
  m.translate(0.5f, 0, 0);  // the projection matrix: in no attribute group, kept
  m.pop_attrib();
  m.translate(0.25f, 0, 0);  // back in MODELVIEW mode: the point moves by 0.25 + 0.5 in NDC
  draw_point(m);
  const Outputs o = m.finish();
  ASSERT_EQ(o.primitives.size(), 1u);  // not clipped: CLIP_PLANE0 off again
  // Window x = (0.75 + 1) * 8 / 2 = 7 (hand: §2.11.1 with viewport 0 0 8 8).
  EXPECT_EQ(o.primitives[0].v[0].x, 7.0f);
}

}  // namespace
}  // namespace ff::ref
