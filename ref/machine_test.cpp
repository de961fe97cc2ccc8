// Tests of the reference machine's state handling and its end-to-end pipeline. Expected values are
// hand calculations (shown beside each).
#include "ref/machine.h"

#include <gtest/gtest.h>

namespace ff::ref {
namespace {

const float kOrtho[6] = {-1, 1, -1, 1, -1, 1};

double red(const PipeVertex<double>& v) { return v.front.x; }

TEST(Machine, LightPositionedBeforeAndAfterLookAt) {
  // LookAt eye (5,0,0) → origin, up +y: s = (0,0,-1), u = (0,1,0), -f = (1,0,0) as rows, so the world
  // direction +x maps to eye +z and the object normal +x to eye +z (hand calc of gluLookAt).
  // A light (1,0,0,0) given BEFORE LookAt stays eye-space +x: n·L = 0 -> only 0.04 ambient.
  // Given AFTER LookAt it becomes eye +z: n·L = 1 -> 0.04 + 0.8 = 0.84 (§2.14.2: transformed when set).
  const float lookAt[9] = {5, 0, 0, 0, 0, 0, 0, 1, 0};
  const float dir[4] = {1, 0, 0, 0};
  for (bool after : {false, true}) {
    Machine<double> m(8, 8);
    m.enable(gl::LIGHTING, true);
    m.enable(gl::LIGHT0, true);
    if (!after) m.light(gl::LIGHT0, gl::POSITION, dir);
    m.look_at(lookAt);
    if (after) m.light(gl::LIGHT0, gl::POSITION, dir);
    m.normal(1, 0, 0);
    m.begin(gl::POINTS);
    double expect = double(0.2f) * double(0.2f) + (after ? double(0.8f) : 0.0);
    EXPECT_NEAR(red(m.process_vertex(Vec4<double>(0, 0, 0, 1))), expect, 1e-12) << "after=" << after;
  }
}

TEST(Machine, HeadlampFollowsTheEye) {
  // Headlamp: light (0,0,0,1) under an identity modelview sits at the eye. Vertex at eye (0,0,-2),
  // normal +z faces it: n·VP̂ = 1 -> 0.84 regardless of the modelview applied afterwards (hand calc).
  Machine<double> m(8, 8);
  m.enable(gl::LIGHTING, true);
  m.enable(gl::LIGHT0, true);
  const float pos[4] = {0, 0, 0, 1};
  m.light(gl::LIGHT0, gl::POSITION, pos);
  m.translate(0, 0, -2);
  m.begin(gl::POINTS);
  EXPECT_NEAR(red(m.process_vertex(Vec4<double>(0, 0, 0, 1))), double(0.2f) * double(0.2f) + double(0.8f), 1e-12);
}

TEST(Machine, ColoursClampedToZeroOneBeforeInterpolation) {
  // Emission 2 and a light with negative ambient: §2.14.6 clamps each component to [0,1].
  // Red: 2 + 0.04 + (-1·0.2) -> clamp 1; green: 0 + 0.04 - 0.2 -> clamp 0 (hand calc).
  Machine<double> m(8, 8);
  m.enable(gl::LIGHTING, true);
  m.enable(gl::LIGHT0, true);
  const float em[4] = {2, 0, 0, 1}, amb[4] = {-1, -1, -1, 1}, zero[4] = {0, 0, 0, 1};
  m.material(gl::FRONT, gl::EMISSION, em);
  m.light(gl::LIGHT0, gl::AMBIENT, amb);
  m.light(gl::LIGHT0, gl::DIFFUSE, zero);
  m.begin(gl::POINTS);
  auto v = m.process_vertex(Vec4<double>(0, 0, 0, 1));
  EXPECT_EQ(v.front.x, 1.0);
  EXPECT_EQ(v.front.y, 0.0);
  Machine<double> mut(
      8, 8,
      MachineOptions{Variants{LineAlgo::DiamondExit, PointRule::GL, HalfVector::Spec, Mutant::NoClampBeforeInterp, 8},
                     true});
  mut.enable(gl::LIGHTING, true);
  mut.enable(gl::LIGHT0, true);
  mut.material(gl::FRONT, gl::EMISSION, em);
  mut.light(gl::LIGHT0, gl::AMBIENT, amb);
  mut.light(gl::LIGHT0, gl::DIFFUSE, zero);
  mut.begin(gl::POINTS);
  EXPECT_GT(mut.process_vertex(Vec4<double>(0, 0, 0, 1)).front.x, 1.0);
}

TEST(Machine, PointLandsOnFloorOfWindowCoordinates) {
  // Ortho [-1,1]², viewport 64×64: x_w = (0.1 + 1)·32 = 35.2 -> pixel (35, 35) (§2.11.1, §3.3.1).
  Machine<double> m(64, 64);
  m.matrix_mode(gl::PROJECTION);
  m.ortho(kOrtho);
  m.matrix_mode(gl::MODELVIEW);
  m.color(0.25f, 0.5f, 0.75f, 1);
  m.begin(gl::POINTS);
  m.vertex(0.1f, 0.1f, 0, 1);
  m.end();
  Outputs o = m.finish();
  ASSERT_EQ(o.primitives.size(), 1u);
  EXPECT_NEAR(o.primitives[0].v[0].x, 35.2, 1e-5);
  EXPECT_FLOAT_EQ(o.image.at(35, 35)[1], 0.5f);
  EXPECT_EQ(o.image.at(34, 35)[3], 0.0f);
  EXPECT_EQ(o.coverage[35 * 64 + 35], Coverage::Must);
}

TEST(Machine, StackOverflowAndUnderflowAreReportedAsGLDoes) {
  // §2.11.2/§6.2: the projection stack holds at least 2 entries; a third push is STACK_OVERFLOW and
  // a pop of the last entry STACK_UNDERFLOW (the reference models the minimum depths).
  Machine<double> m(8, 8);
  m.matrix_mode(gl::PROJECTION);
  m.push_matrix();
  m.push_matrix();
  m.pop_matrix();
  m.pop_matrix();
  Outputs o = m.finish();
  ASSERT_EQ(o.glErrors.size(), 2u);
  EXPECT_EQ(o.glErrors[0], gl::STACK_OVERFLOW);
  EXPECT_EQ(o.glErrors[1], gl::STACK_UNDERFLOW);
}

TEST(Machine, TwoSidedBackFacingTriangleTakesBackColour) {
  // A clockwise triangle (back-facing under CCW) with two-sided lighting, light from +z, n = +z:
  // the back colour uses −n: only ambient 0.04 (hand calc); the mutant FrontColorForBack gives 0.84.
  for (Mutant mu : {Mutant::None, Mutant::FrontColorForBack}) {
    Machine<double> m(16, 16,
                      MachineOptions{Variants{LineAlgo::DiamondExit, PointRule::GL, HalfVector::Spec, mu, 8}, true});
    m.matrix_mode(gl::PROJECTION);
    m.ortho(kOrtho);
    m.matrix_mode(gl::MODELVIEW);
    m.enable(gl::LIGHTING, true);
    m.enable(gl::LIGHT0, true);
    const float one[1] = {1};
    m.light_model(gl::LIGHT_MODEL_TWO_SIDE, one);
    m.begin(gl::TRIANGLES);
    m.vertex(-0.9f, -0.9f, 0, 1);
    m.vertex(-0.9f, 0.9f, 0, 1);
    m.vertex(0.9f, -0.9f, 0, 1);
    m.end();
    Outputs o = m.finish();
    ASSERT_EQ(o.primitives.size(), 1u);
    double want = mu == Mutant::None ? double(0.2f) * double(0.2f) : double(0.2f) * double(0.2f) + double(0.8f);
    EXPECT_NEAR(o.primitives[0].v[0].color[0], want, 1e-7);
  }
}

// Two points on one pixel: the first drawn with blending off, the second blended (§4.1.8, FUNC_ADD).
Outputs two_points_blended(gl::Enum sfactor, gl::Enum dfactor) {
  Machine<double> m(64, 64);
  m.matrix_mode(gl::PROJECTION);
  m.ortho(kOrtho);
  m.matrix_mode(gl::MODELVIEW);
  m.color(0.25f, 0.5f, 0.75f, 1);
  m.begin(gl::POINTS);
  m.vertex(0.1f, 0.1f, 0, 1);  // pixel (35, 35), see PointLandsOnFloorOfWindowCoordinates
  m.end();
  m.enable(gl::BLEND, true);
  m.blend_func(sfactor, dfactor);
  m.color(0.5f, 0.25f, 0.125f, 0.25f);
  m.begin(gl::POINTS);
  m.vertex(0.1f, 0.1f, 0, 1);
  m.end();
  return m.finish();
}

TEST(Machine, BlendSrcAlphaOneMinusSrcAlphaMixesByTheSourceAlpha) {
  // dst (0.25, 0.5, 0.75, 1), src (0.5, 0.25, 0.125, 0.25), As = 0.25 (hand calc, all exact in binary):
  // C = Cs·As + Cd·(1-As): r 0.125 + 0.1875 = 0.3125; g 0.0625 + 0.375 = 0.4375;
  // b 0.03125 + 0.5625 = 0.59375; a 0.0625 + 0.75 = 0.8125.
  Outputs o = two_points_blended(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
  const float* p = o.image.at(35, 35);
  EXPECT_EQ(p[0], 0.3125f);
  EXPECT_EQ(p[1], 0.4375f);
  EXPECT_EQ(p[2], 0.59375f);
  EXPECT_EQ(p[3], 0.8125f);
}

TEST(Machine, BlendOneOneAddsAndClampsToOne) {
  // C = Cs + Cd (hand calc): r 0.75, g 0.75, b 0.875, a 1.25 -> clamped to 1 (§4.1.8, fixed-point buffer).
  Outputs o = two_points_blended(gl::ONE, gl::ONE);
  const float* p = o.image.at(35, 35);
  EXPECT_EQ(p[0], 0.75f);
  EXPECT_EQ(p[1], 0.75f);
  EXPECT_EQ(p[2], 0.875f);
  EXPECT_EQ(p[3], 1.0f);
}

TEST(Machine, BlendZeroOneKeepsTheDestinationAndBadFactorIsInvalidEnum) {
  // S = ZERO, D = ONE: C = Cd, the first point's colour stays (hand calc). An unmodelled factor
  // (0x0300 SRC_COLOR) is INVALID_ENUM and leaves the function as it was (glBlendFunc refpage).
  Outputs o = two_points_blended(gl::ZERO, gl::ONE);
  EXPECT_EQ(o.image.at(35, 35)[0], 0.25f);
  EXPECT_EQ(o.image.at(35, 35)[3], 1.0f);
  Machine<double> m(8, 8);
  m.blend_func(0x0300, gl::ONE);
  Outputs e = m.finish();
  ASSERT_EQ(e.glErrors.size(), 1u);
  EXPECT_EQ(e.glErrors[0], gl::INVALID_ENUM);
}

TEST(Machine, StripSharedEndpointWrittenOnceUnlessLastPixelMutant) {
  // LINE_STRIP (2.3,4.6) -> (8.6,6.3) -> (14.3,4.6), Ortho 0..16, BlendFunc ONE ONE, colour 0.25.
  // The shared vertex (8.6,6.3) lies inside the diamond of pixel (8,6): |8.6-8.5| + |6.3-6.5| = 0.3 < 1/2.
  // §3.4.1: segment 1 ends in that diamond (not produced), segment 2 starts in it and exits (produced):
  // one fragment, 0.25 (hand calc). Mutant LastPixelDrawn produces it for both: 0.5.
  for (Mutant mu : {Mutant::None, Mutant::LastPixelDrawn}) {
    Machine<double> m(16, 16,
                      MachineOptions{Variants{LineAlgo::DiamondExit, PointRule::GL, HalfVector::Spec, mu, 8}, true});
    const float box[6] = {0, 16, 0, 16, -1, 1};
    m.matrix_mode(gl::PROJECTION);
    m.ortho(box);
    m.matrix_mode(gl::MODELVIEW);
    m.enable(gl::BLEND, true);
    m.blend_func(gl::ONE, gl::ONE);
    m.color(0.25f, 0.25f, 0.25f, 0.25f);
    m.begin(gl::LINE_STRIP);
    m.vertex(2.3f, 4.6f, 0, 1);
    m.vertex(8.6f, 6.3f, 0, 1);
    m.vertex(14.3f, 4.6f, 0, 1);
    m.end();
    Outputs o = m.finish();
    EXPECT_NEAR(o.image.at(8, 6)[0], mu == Mutant::None ? 0.25 : 0.5, 1e-6) << mutant_name(mu);
  }
}

// Outputs::writers by hand. The strip above turns at (8.6,6.3) but both segments run left to right
// and are x-major (|dx| 6.3 > |dy| 1.7, 5.7 > 1.7): §3.4.1 rule 4 binds, so pixel (8,6), which both
// may write (the end diamond of one, the first fragment of the other), holds at most one fragment.
// Turning back to the left instead (second segment (8.6,6.3) -> (2.6,8.3)) breaks the "same
// direction" condition: two. A quad is one polygon: the pixel on its split diagonal, (8,8), has one
// writer. A point drawn on a line's pixel: two.
TEST(Machine, WriterMapCountsARuleFourPairOnce) {
  auto run = [](auto draw) {
    Machine<double> m(16, 16);
    const float box[6] = {0, 16, 0, 16, -1, 1};
    m.matrix_mode(gl::PROJECTION);
    m.ortho(box);
    m.matrix_mode(gl::MODELVIEW);
    draw(m);
    return m.finish();
  };
  // The strip (2.3,4.6) -> (8.6,6.3) -> (x2,y2), optionally wide or turning red at its last vertex.
  auto strip = [&](float x2, float y2, float width = 1, bool redEnd = false) {
    return run([&](Machine<double>& m) {
      m.line_width(width);
      m.begin(gl::LINE_STRIP);
      m.vertex(2.3f, 4.6f, 0, 1);
      m.vertex(8.6f, 6.3f, 0, 1);
      if (redEnd) m.color(1.0f, 0.0f, 0.0f, 1.0f);  // the second segment runs from white to red
      m.vertex(x2, y2, 0, 1);
      m.end();
    });
  };
  const Outputs same = strip(14.3f, 4.6f), back = strip(2.6f, 8.3f);
  ASSERT_EQ(same.writers.size(), 256u);
  EXPECT_EQ(same.writers[6 * 16 + 8], 1);
  EXPECT_EQ(back.writers[6 * 16 + 8], 2);
  // No pair either when the second segment runs along the diagonal (dx = dy = 6: snapping may make
  // it y-major), when the lines are 2 wide, when the two segments are separate draws, or when the
  // colour varies along the strip (rule 4 does not say which segment writes the shared pixel, so its
  // colour would not be determined).
  EXPECT_EQ(strip(14.6f, 12.3f).writers[6 * 16 + 8], 2);
  EXPECT_EQ(strip(14.3f, 4.6f, 1, true).writers[6 * 16 + 8], 2);
  EXPECT_EQ(strip(14.3f, 4.6f, 2).writers[6 * 16 + 8], 2);
  const Outputs apart = run([](Machine<double>& m) {
    m.begin(gl::LINES);
    m.vertex(2.3f, 4.6f, 0, 1);
    m.vertex(8.6f, 6.3f, 0, 1);
    m.end();
    m.begin(gl::LINES);
    m.vertex(8.6f, 6.3f, 0, 1);
    m.vertex(14.3f, 4.6f, 0, 1);
    m.end();
  });
  EXPECT_EQ(apart.writers[6 * 16 + 8], 2);
  EXPECT_EQ(same.writers[15 * 16 + 15], 0);  // far from both segments: MUST-NOT, no writer
  const Outputs quad = run([](Machine<double>& m) {
    m.begin(gl::QUADS);
    m.vertex(2.3f, 2.2f, 0, 1);
    m.vertex(14.2f, 2.3f, 0, 1);
    m.vertex(14.3f, 14.2f, 0, 1);
    m.vertex(2.2f, 14.3f, 0, 1);
    m.end();
  });
  EXPECT_EQ(quad.coverage[8 * 16 + 8], Coverage::Must);
  EXPECT_EQ(quad.writers[8 * 16 + 8], 1);
  const Outputs crossed = run([](Machine<double>& m) {
    m.begin(gl::POINTS);
    m.vertex(8.5f, 8.5f, 0, 1);
    m.end();
    m.begin(gl::LINES);
    m.vertex(2.5f, 8.5f, 0, 1);
    m.vertex(14.5f, 8.5f, 0, 1);
    m.end();
  });
  EXPECT_EQ(crossed.writers[8 * 16 + 8], 2);
}

}  // namespace
}  // namespace ff::ref
