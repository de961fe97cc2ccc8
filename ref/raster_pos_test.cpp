// The current raster position (GL 2.1 §2.13) through ref::Machine: expected values by hand.
#include "ref/raster_pos.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ref/machine.h"

namespace ff::ref {
namespace {

// Ortho 0 16 0 16 -1 1 on a 16x16 window: window x, y = eye x, y; z_w = (1 - z_e)/2 (§2.11.1, §2.11.2).
Machine<double> ortho16() {
  Machine<double> m(16, 16);
  const float o[6] = {0, 16, 0, 16, -1, 1};
  m.matrix_mode(gl::PROJECTION);
  m.ortho(o);
  m.matrix_mode(gl::MODELVIEW);
  return m;
}

TEST(RasterPos, InsideTransformedLikeAVertex) {
  Machine<double> m = ortho16();
  m.color(1, 0.5f, 0.25f, 0.75f);
  m.secondary_color(0.25f, 0.5f, 0.75f);
  m.raster_pos(4.5f, 5.5f, 0.25f, 1);
  const Outputs o = m.finish();
  ASSERT_EQ(o.rasterPos.size(), 1u);
  const RasterPosRecord& r = o.rasterPos[0];
  EXPECT_TRUE(r.valid);
  EXPECT_NEAR(r.pos[0], 4.5, 1e-12);
  EXPECT_NEAR(r.pos[1], 5.5, 1e-12);
  EXPECT_NEAR(r.pos[2], 0.375, 1e-12);  // (1 - 0.25)/2
  EXPECT_EQ(r.pos[3], 1);
  EXPECT_EQ(r.color[0], 1);  // unlit: the current colour (§2.13)
  EXPECT_EQ(r.color[1], 0.5);
  EXPECT_EQ(r.color[3], 0.75);
  EXPECT_EQ(r.secondary[2], 0.75);
  EXPECT_NEAR(r.distance, std::sqrt(4.5 * 4.5 + 5.5 * 5.5 + 0.25 * 0.25), 1e-12);  // 7.1107...
  EXPECT_NEAR(r.zDistance, 0.25, 1e-12);
  EXPECT_GT(r.wBound, 0);
  EXPECT_GT(r.distanceBound, 0);
  EXPECT_LT(r.distanceBound, 1e-2);
  EXPECT_TRUE(o.primitives.empty());  // no primitive: nothing for feedback (§5.3)
}

TEST(RasterPos, OutsideTheViewVolumeOrAClipPlaneIsInvalid) {
  Machine<double> m = ortho16();
  m.raster_pos(20, 5, 0, 1);             // x_ndc = 1.5
  m.raster_pos(8, 8, 2, 1);              // z_ndc = -2: beyond the near plane
  m.raster_pos(16, 0, 1, 1);             // on three planes at once: the volume is closed
  const float plane[4] = {1, 0, 0, -8};  // keeps x_e >= 8 (§2.12)
  m.clip_plane(gl::CLIP_PLANE0, plane);
  m.enable(gl::CLIP_PLANE0, true);
  m.raster_pos(4, 4, 0, 1);
  m.raster_pos(12, 4, 0, 1);
  m.raster_pos(8, 4, 0, 1);  // on the plane: p·e = 0 is kept
  const Outputs o = m.finish();
  ASSERT_EQ(o.rasterPos.size(), 6u);
  const bool want[6] = {false, false, true, false, true, true};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(o.rasterPos[i].valid, want[i]) << i;
}

TEST(RasterPos, HomogeneousW) {
  Machine<double> m = ortho16();
  m.raster_pos(8, 8, 0, 2);     // the point (4, 4, 0)
  m.raster_pos(-4, -4, 0, -1);  // the same kind of point with w < 0: clip w < 0, outside (§2.12)
  const Outputs o = m.finish();
  const RasterPosRecord& r = o.rasterPos[0];
  EXPECT_TRUE(r.valid);
  EXPECT_NEAR(r.pos[0], 4, 1e-12);
  EXPECT_NEAR(r.pos[1], 4, 1e-12);
  EXPECT_NEAR(r.pos[2], 0.5, 1e-12);
  EXPECT_EQ(r.pos[3], 2);                           // clip w
  EXPECT_NEAR(r.distance, std::sqrt(32.0), 1e-12);  // |(8, 8, 0)/2|
  EXPECT_FALSE(o.rasterPos[1].valid);
}

// Default material and LIGHT0 (Tables 6.9/6.10): ambient scene 0.2 × material ambient 0.2 = 0.04, light
// diffuse 1 × material diffuse 0.8 × max(n·L, 0). Two-sided lighting does not choose the back colour:
// the normal facing away lights the front colour with n·L = -1 -> 0.04 only (§2.13: front colours).
TEST(RasterPos, LitWithFrontColoursEvenTwoSided) {
  Machine<double> m = ortho16();
  m.enable(gl::LIGHTING, true);
  m.enable(gl::LIGHT0, true);
  const float one[4] = {1, 0, 0, 0};
  m.light_model(gl::LIGHT_MODEL_TWO_SIDE, one);
  m.normal(0, 0, 1);
  m.raster_pos(4, 4, 0, 1);
  m.normal(0, 0, -1);
  m.raster_pos(4, 4, 0, 1);
  const Outputs o = m.finish();
  EXPECT_NEAR(o.rasterPos[0].color[0], 0.84, 1e-7);
  EXPECT_NEAR(o.rasterPos[0].color[3], 1, 1e-12);  // the diffuse material's alpha
  EXPECT_NEAR(o.rasterPos[1].color[0], 0.04, 1e-7);
  EXPECT_NEAR(o.rasterPos[1].color[2], 0.04, 1e-7);
}

}  // namespace
}  // namespace ff::ref
