// The depth test (§4.1.6) and the determined / undetermined outcomes the reference's classes rest on.
// Expected values are hand calculations from §4.1.6's comparison table and the interval rule in
// ref/depth.h.
#include "ref/depth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ref/machine.h"

namespace ff::ref {
namespace {

TEST(DepthTest, EachFunctionAsTheSpecTabulatesIt) {
  // (fragment 0.25 vs stored 0.5), (0.5 vs 0.5), (0.75 vs 0.5): §4.1.6 "LESS passes if the incoming z
  // value is less than the stored z value", and so on.
  struct Row {
    gl::Enum f;
    bool below, equal, above;
  } rows[] = {{gl::NEVER, false, false, false},  {gl::LESS, true, false, false},   {gl::EQUAL, false, true, false},
              {gl::LEQUAL, true, true, false},   {gl::GREATER, false, false, true}, {gl::NOTEQUAL, true, false, true},
              {gl::GEQUAL, false, true, true},   {gl::ALWAYS, true, true, true}};
  for (const Row& r : rows) {
    EXPECT_EQ(depth_passes(r.f, 0.25, 0.5), r.below) << r.f;
    EXPECT_EQ(depth_passes(r.f, 0.5, 0.5), r.equal) << r.f;
    EXPECT_EQ(depth_passes(r.f, 0.75, 0.5), r.above) << r.f;
  }
}

TEST(DepthTest, NaNPassesOnlyAlwaysAndNotEqual) {
  const double nan = std::nan("");
  EXPECT_FALSE(depth_passes(gl::LESS, nan, 0.5));
  EXPECT_FALSE(depth_passes(gl::GEQUAL, nan, 0.5));
  EXPECT_TRUE(depth_passes(gl::NOTEQUAL, nan, 0.5));
  EXPECT_TRUE(depth_passes(gl::ALWAYS, nan, 0.5));
}

TEST(DepthTest, OverlappingIntervalsAreUndetermined) {
  // Fragment [0.24, 0.26] against stored [0.5, 0.5]: every pair is below, so LESS surely passes.
  EXPECT_EQ(depth_outcome(gl::LESS, 0.24, 0.26, 0.5, 0.5, false), DepthOutcome::Pass);
  EXPECT_EQ(depth_outcome(gl::GREATER, 0.24, 0.26, 0.5, 0.5, false), DepthOutcome::Fail);
  // [0.49, 0.51] against 0.5: some pairs below, some above.
  EXPECT_EQ(depth_outcome(gl::LESS, 0.49, 0.51, 0.5, 0.5, false), DepthOutcome::Either);
  EXPECT_EQ(depth_outcome(gl::EQUAL, 0.49, 0.51, 0.5, 0.5, false), DepthOutcome::Either);
  EXPECT_EQ(depth_outcome(gl::EQUAL, 0.24, 0.26, 0.5, 0.5, false), DepthOutcome::Fail);
  EXPECT_EQ(depth_outcome(gl::NOTEQUAL, 0.24, 0.26, 0.5, 0.5, false), DepthOutcome::Pass);
  // A boundary pair (0.5 against 0.5) under LESS is not surely below.
  EXPECT_EQ(depth_outcome(gl::LESS, 0.4, 0.5, 0.5, 0.6, false), DepthOutcome::Either);
  EXPECT_EQ(depth_outcome(gl::NEVER, 0.1, 0.2, 0.5, 0.5, false), DepthOutcome::Fail);
  EXPECT_EQ(depth_outcome(gl::ALWAYS, 0.7, 0.8, 0.5, 0.5, false), DepthOutcome::Pass);
}

TEST(DepthTest, AnExactTieIsDeterminedByTheFunction) {
  // Equal by construction: z == z, so LEQUAL, EQUAL, GEQUAL pass and LESS, GREATER, NOTEQUAL fail.
  EXPECT_EQ(depth_outcome(gl::LEQUAL, 0.4, 0.6, 0.4, 0.6, true), DepthOutcome::Pass);
  EXPECT_EQ(depth_outcome(gl::EQUAL, 0.4, 0.6, 0.4, 0.6, true), DepthOutcome::Pass);
  EXPECT_EQ(depth_outcome(gl::GEQUAL, 0.4, 0.6, 0.4, 0.6, true), DepthOutcome::Pass);
  EXPECT_EQ(depth_outcome(gl::LESS, 0.4, 0.6, 0.4, 0.6, true), DepthOutcome::Fail);
  EXPECT_EQ(depth_outcome(gl::GREATER, 0.4, 0.6, 0.4, 0.6, true), DepthOutcome::Fail);
  EXPECT_EQ(depth_outcome(gl::NOTEQUAL, 0.4, 0.6, 0.4, 0.6, true), DepthOutcome::Fail);
}

TEST(DepthTest, PlaneThroughThreeWindowVertices) {
  // (0,0,0.1), (4,0,0.5), (0,8,0.9): z = 0.1 + 0.1 x + 0.1 y (hand: dz/dx = 0.4/4, dz/dy = 0.8/8).
  const double a[3] = {0, 0, 0.1}, b[3] = {4, 0, 0.5}, c[3] = {0, 8, 0.9};
  const DepthPrimitive p = depth_plane(a, b, c);
  EXPECT_DOUBLE_EQ(p.dzdx, 0.1);
  EXPECT_DOUBLE_EQ(p.dzdy, 0.1);
  EXPECT_DOUBLE_EQ(p.z_at(2, 2), 0.5);
}

TEST(DepthTest, LineZIsTheProjectionsParameter) {
  // §3.4.1 eq. 3.5: t = (p - pa).(pb - pa) / |pb - pa|^2; (0,0,0.2) to (10,0,0.7) at (4, 3): t = 0.4, z = 0.4.
  DepthPrimitive p;
  p.kind = DepthPrimitive::Line;
  p.x0 = 0, p.y0 = 0, p.z0 = 0.2, p.x1 = 10, p.y1 = 0, p.z1 = 0.7;
  EXPECT_DOUBLE_EQ(p.z_at(4, 3), 0.4);
  EXPECT_DOUBLE_EQ(p.z_at(-5, 0), 0.2);  // clamped to the segment
}

TEST(DepthTest, BufferKeepsTheSetOfValuesGLMayHold) {
  DepthBuffer buf(2, 1);
  buf.clear(0, 0, 1.0);
  DepthPrimitive p;  // a point at z 0.3, slack 0.01, key 7
  p.z0 = 0.3, p.slack = 0.01, p.key = 7;
  EXPECT_EQ(buf.outcome(0, 0, p, gl::LESS), DepthOutcome::Pass);
  buf.update(0, 0, p, true);
  EXPECT_EQ(buf.outcome(0, 0, p, gl::LESS), DepthOutcome::Fail);   // the same point again: a tie
  EXPECT_EQ(buf.outcome(0, 0, p, gl::LEQUAL), DepthOutcome::Pass);
  DepthPrimitive q = p;  // other geometry at z 0.305: within the two slacks of 0.3
  q.z0 = 0.305, q.key = 8;
  EXPECT_EQ(buf.outcome(0, 0, q, gl::LESS), DepthOutcome::Either);
  buf.update(0, 0, q, false);  // may or may not have been written: [0.29, 0.315]
  DepthPrimitive r = p;
  r.z0 = 0.2, r.key = 9;
  EXPECT_EQ(buf.outcome(0, 0, r, gl::LESS), DepthOutcome::Pass);    // 0.21 < 0.29
  EXPECT_EQ(buf.outcome(0, 0, p, gl::LEQUAL), DepthOutcome::Either);  // no longer surely p's value
}

TEST(DepthTest, ClearToAValueOtherThanZeroOrOneKeepsTheQuantum) {
  DepthBuffer buf(1, 1);
  buf.clear(0, 0, 0.5);
  DepthPrimitive p;
  p.z0 = 0.5 - kDepthQuantum / 2, p.slack = 0;
  EXPECT_EQ(buf.outcome(0, 0, p, gl::LESS), DepthOutcome::Either);  // 0.5 rounds to the buffer's grid
  p.z0 = 0.25;
  EXPECT_EQ(buf.outcome(0, 0, p, gl::LESS), DepthOutcome::Pass);
}

TEST(DepthTest, MachineHidesTheFartherQuadAndKeepsTheTieRule) {
  // Two overlapping squares under LESS (hand): the near one (window z 0.25, ortho z 0.5) drawn first
  // covers x 0..5, the far one (0.75) x 3..8; pixel (4, 2) keeps the near colour, (6, 2) the far one.
  Machine<double> m(8, 4);
  m.matrix_mode(gl::PROJECTION);
  const float o[6] = {0, 8, 0, 4, -1, 1};
  m.ortho(o);
  m.matrix_mode(gl::MODELVIEW);
  m.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
  m.enable(gl::DEPTH_TEST, true);
  auto quad = [&](float x0, float x1, float z, float g) {
    m.color(1 - g, g, 0, 1);
    m.begin(gl::QUADS);
    m.vertex(x0, 0, z, 1), m.vertex(x1, 0, z, 1), m.vertex(x1, 4, z, 1), m.vertex(x0, 4, z, 1);
    m.end();
  };
  quad(0, 5, 0.5f, 1);
  quad(3, 8, -0.5f, 0);
  m.depth_func(gl::LEQUAL);
  quad(0, 5, 0.5f, 0.5f);  // the near square again: an exact tie, LEQUAL passes
  Outputs out = m.finish();
  EXPECT_FLOAT_EQ(out.image.at(4, 2)[1], 0.5f);
  EXPECT_FLOAT_EQ(out.image.at(6, 2)[0], 1.0f);
  EXPECT_EQ(out.coverage[2 * 8 + 4], Coverage::Must);
  EXPECT_EQ(out.writers[2 * 8 + 4], 1);  // the tie's draw surely replaced the others
  EXPECT_EQ(out.writers[2 * 8 + 6], 1);  // the far square alone
}

}  // namespace
}  // namespace ff::ref
