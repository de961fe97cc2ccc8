// Polygon modes (GL 2.1 §3.5.4), edge flags (§2.6.2) and the flags clipping gives new edges, by hand.
#include "ref/polygon_mode.h"

#include <gtest/gtest.h>

#include "ref/clip.h"
#include "ref/machine.h"

namespace ff::ref {
namespace {

Machine<double> machine() {
  Machine<double> m(32, 32);
  const float box[6] = {0, 32, 0, 32, -1, 1};
  m.matrix_mode(gl::PROJECTION);
  m.ortho(box);
  m.matrix_mode(gl::MODELVIEW);
  return m;
}

// Right triangle (4.5,4.5) (24.5,4.5) (4.5,24.5), CCW (front). Its hypotenuse passes through pixel
// (14,14) (centre (14.5,14.5): x + y = 29 on the line), the other edges through (14,4) and (4,14);
// the interior pixel (8,8) is on no edge.
void triangle(Machine<double>& m, bool hypotenuseFlag) {
  m.begin(gl::TRIANGLES);
  m.vertex(4.5f, 4.5f, 0, 1);
  m.edge_flag(hypotenuseFlag);
  m.vertex(24.5f, 4.5f, 0, 1);  // starts the edge to (4.5,24.5), the hypotenuse
  m.edge_flag(true);
  m.vertex(4.5f, 24.5f, 0, 1);
  m.end();
}

TEST(PolygonMode, LineDrawsBoundaryEdgesOnly) {
  Machine<double> m = machine();
  m.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
  triangle(m, false);
  Outputs o = m.finish();
  EXPECT_GT(o.image.at(14, 4)[0], 0.5f);   // bottom edge drawn
  EXPECT_GT(o.image.at(4, 14)[0], 0.5f);   // left edge drawn
  EXPECT_EQ(o.image.at(14, 14)[0], 0.0f);  // hypotenuse flagged FALSE
  EXPECT_EQ(o.image.at(8, 8)[0], 0.0f);    // no fill
  EXPECT_EQ(o.primitives.size(), 2u);      // feedback: two LINE entries (§5.3 after polygon mode)
}

TEST(PolygonMode, PointDrawsVerticesThatStartABoundaryEdge) {
  Machine<double> m = machine();
  m.polygon_mode(gl::FRONT, gl::POINT);
  triangle(m, false);  // the second vertex starts a non-boundary edge: not drawn
  Outputs o = m.finish();
  EXPECT_GT(o.image.at(4, 4)[0], 0.5f);
  EXPECT_EQ(o.image.at(24, 4)[0], 0.0f);
  EXPECT_GT(o.image.at(4, 24)[0], 0.5f);
  EXPECT_EQ(o.image.at(14, 4)[0], 0.0f);
}

TEST(PolygonMode, FacingChoosesTheModeAndCullingComesFirst) {
  Machine<double> m = machine();
  m.polygon_mode(gl::BACK, gl::LINE);  // front stays FILL
  triangle(m, true);
  EXPECT_GT(m.finish().image.at(8, 8)[0], 0.5f);  // front-facing: filled
  Machine<double> c = machine();
  c.polygon_mode(gl::FRONT, gl::LINE);
  c.enable(gl::CULL_FACE, true);
  c.cull_face(gl::FRONT);
  triangle(c, true);
  EXPECT_EQ(c.finish().image.at(14, 4)[0], 0.0f);  // culled before the mode applies
}

TEST(PolygonMode, ClippingFlagsNewEdges) {
  // Clip-space quad (-.5,-.5) (3,-.5) (3,.5) (-.5,.5), w = 1, edge flags 1 1 0 1, cut by x <= w.
  // Sutherland–Hodgman keeps (-.5,-.5) with its flag; the bottom edge leaves at (1,-.5), which starts
  // the edge clipping adds along x = 1 (flag Clip); the top edge from (3,.5) enters at (1,.5), which
  // starts the rest of that edge and so takes its flag, 0; (-.5,.5) keeps its 1 (hand calc).
  ClipPlanes<double> planes;
  std::vector<PipeVertex<double>> q(4);
  const double xy[4][2] = {{-0.5, -0.5}, {3, -0.5}, {3, 0.5}, {-0.5, 0.5}};
  const unsigned char flags[4] = {1, 1, 0, 1};
  for (int i = 0; i < 4; ++i) {
    q[i].clip = Vec4<double>(xy[i][0], xy[i][1], 0, 1);
    q[i].edge = flags[i];
  }
  std::vector<PipeVertex<double>> c = clip_polygon(q, planes);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].edge, 1);
  EXPECT_EQ(c[1].edge, 2);
  EXPECT_EQ(c[1].clip.x, 1.0);
  EXPECT_EQ(c[2].edge, 0);
  EXPECT_EQ(c[2].clip.x, 1.0);
  EXPECT_EQ(c[3].edge, 1);
}

}  // namespace
}  // namespace ff::ref
