// Line stipple (GL 2.1 §3.4.2) by hand: the bit of counter s is floor(s / factor) mod 16, factor
// clamped to [1, 256], and the counter's reset at each LINES segment and its run along a strip.
#include "ref/stipple.h"

#include <gtest/gtest.h>

#include "ref/machine.h"

namespace ff::ref {
namespace {

TEST(Stipple, BitIsCounterOverFactorModSixteen) {
  StippleState st = set_stipple(StippleState{}, 3, 0x0001);
  st.enabled = true;
  // factor 3, pattern bit 0 only: s = 0, 1, 2 -> bit 0 (on); 3..47 -> bits 1..15 (off); 48 -> bit 0 again.
  EXPECT_TRUE(stipple_keeps(st, 0));
  EXPECT_TRUE(stipple_keeps(st, 2));
  EXPECT_FALSE(stipple_keeps(st, 3));
  EXPECT_FALSE(stipple_keeps(st, 47));
  EXPECT_TRUE(stipple_keeps(st, 48));
  st.enabled = false;  // disabled: as if the pattern were all 1s
  EXPECT_TRUE(stipple_keeps(st, 3));
}

TEST(Stipple, FactorClampedToOneAndTwoFiftySix) {
  EXPECT_EQ(set_stipple({}, 0, 0xFFFF).factor, 1);
  EXPECT_EQ(set_stipple({}, -5, 0xFFFF).factor, 1);
  EXPECT_EQ(set_stipple({}, 256, 0xFFFF).factor, 256);
  EXPECT_EQ(set_stipple({}, 1000, 0xFFFF).factor, 256);
  EXPECT_EQ(set_stipple({}, 7, 0x1ABCD).pattern, 0xABCD);  // the low 16 bits
}

TEST(Stipple, BandSaysWhetherAnyOrEveryCounterKeeps) {
  StippleState st = set_stipple({}, 2, 0x00FF);
  st.enabled = true;
  // factor 2, 0x00FF: s 0..15 on, 16..31 off.
  EXPECT_TRUE(stipple_band(st, 0, 15).all);
  EXPECT_TRUE(stipple_band(st, 14, 17).any);
  EXPECT_FALSE(stipple_band(st, 14, 17).all);
  EXPECT_FALSE(stipple_band(st, 16, 31).any);
  EXPECT_TRUE(stipple_band(st, -3, 2).all);  // clamped at 0
}

// A horizontal line from x = 2 to x = 22 at y = 8.5 (pixel centres at k + 1/2): diamond exit produces
// x = 2..21, 20 fragments (hand calc: each centre (k+1/2, 8.5) lies on the line, exits for k in [2, 21]).
Outputs two_lines(Mutant mu, gl::Enum mode) {
  Machine<double> m(32, 32, MachineOptions{Variants{LineAlgo::DiamondExit, PointRule::GL, HalfVector::Spec, mu, 8}});
  const float box[6] = {0, 32, 0, 32, -1, 1};
  m.matrix_mode(gl::PROJECTION);
  m.ortho(box);
  m.matrix_mode(gl::MODELVIEW);
  m.enable(gl::LINE_STIPPLE, true);
  m.line_stipple(2, 0x00FF);  // s 0..15 on, 16..31 off
  m.begin(mode);
  m.vertex(2, 8.5f, 0, 1);
  m.vertex(22, 8.5f, 0, 1);
  m.vertex(2, 8.5f, 0, 1);  // LINE_STRIP: back along the same row (LINES: a third vertex alone is dropped)
  m.vertex(22, 8.5f, 0, 1);
  m.end();
  return m.finish();
}

TEST(Stipple, LinesResetTheCounterAtEachSegment) {
  // LINES: both segments start at s = 0, so x = 2..17 (s 0..15) are drawn and 18..21 (s 16..19) are
  // not, twice over; a counter that ran on (mutant StippleNoResetLines) would start the second at 20:
  // x 2..13 (s 20..31) off, x 14..21 (s 32..39) on. Both segments on one row: x 19 is off either way in
  // the correct machine, and x 20 lit only by the mutant's second segment (s 38).
  Outputs ok = two_lines(Mutant::None, gl::LINES);
  EXPECT_GT(ok.image.at(10, 8)[0], 0.5f);
  EXPECT_EQ(ok.image.at(19, 8)[0], 0.0f);
  EXPECT_EQ(ok.image.at(20, 8)[0], 0.0f);
  EXPECT_EQ(ok.coverage[8 * 32 + 10], Coverage::Near);
  EXPECT_EQ(ok.coverage[8 * 32 + 20], Coverage::MustNot);  // s 18: band 16..20 all off (factor 2)
  Outputs bad = two_lines(Mutant::StippleNoResetLines, gl::LINES);
  EXPECT_GT(bad.image.at(20, 8)[0], 0.5f);
}

TEST(Stipple, StripContinuesTheCounter) {
  // LINE_STRIP of three segments along the row: the second (22 -> 2) starts at s = 20: x 21..16 are
  // s 20..25 (off), so x 18 is s 23, off in every segment but the first (s 16, off too): never drawn.
  // x 4: segment 1 s 2 (on). With the counter reset per segment (mutant StippleResetStrip) x 18 is
  // s 3 of segment 2: drawn.
  Outputs ok = two_lines(Mutant::None, gl::LINE_STRIP);
  EXPECT_EQ(ok.image.at(18, 8)[0], 0.0f);
  EXPECT_GT(ok.image.at(4, 8)[0], 0.5f);
  Outputs bad = two_lines(Mutant::StippleResetStrip, gl::LINE_STRIP);
  EXPECT_GT(bad.image.at(18, 8)[0], 0.5f);
}

}  // namespace
}  // namespace ff::ref
