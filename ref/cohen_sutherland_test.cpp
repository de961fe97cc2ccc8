// Cohen–Sutherland (the seed lecture's algorithm): region codes, trivial accept/reject, agreement with
// the homogeneous clip_line on random segments, termination on NaN/Inf and torture cases.
#include "ref/cohen_sutherland.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "ref/clip.h"

namespace ff::ref {
namespace {

// Hand: the box [0,10]×[0,5]; codes per the slide's bit layout.
TEST(CohenSutherland, RegionCodes) {
  EXPECT_EQ(region_code(5.0, 2.0, 0.0, 0.0, 10.0, 5.0), 0u);
  EXPECT_EQ(region_code(-1.0, 2.0, 0.0, 0.0, 10.0, 5.0), unsigned(CS_LEFT));
  EXPECT_EQ(region_code(11.0, 6.0, 0.0, 0.0, 10.0, 5.0), unsigned(CS_RIGHT | CS_TOP));
  EXPECT_EQ(region_code(-1.0, -1.0, 0.0, 0.0, 10.0, 5.0), unsigned(CS_LEFT | CS_BOTTOM));
  EXPECT_EQ(region_code(10.0, 5.0, 0.0, 0.0, 10.0, 5.0), 0u);  // boundary is inside
  EXPECT_TRUE(point_in_rect(10.0, 0.0, 0.0, 0.0, 10.0, 5.0));
  EXPECT_FALSE(point_in_rect(10.5, 0.0, 0.0, 0.0, 10.0, 5.0));
  EXPECT_FALSE(point_in_rect(std::nan(""), 1.0, 0.0, 0.0, 10.0, 5.0));
}

TEST(CohenSutherland, TrivialAcceptRejectAndHandClip) {
  Segment2<double> out{};
  ASSERT_TRUE(cohen_sutherland<double>({1, 1, 9, 4}, 0, 0, 10, 5, out));  // both inside: unchanged
  EXPECT_EQ(out.x0, 1);
  EXPECT_EQ(out.y1, 4);
  EXPECT_FALSE(cohen_sutherland<double>({-5, 1, -1, 4}, 0, 0, 10, 5, out));  // both LEFT
  // Hand: (-5, 0) -> (15, 10) is y = (x + 5)/2: enters at x = 0 (y = 2.5), leaves at y = 5 (x = 5).
  ASSERT_TRUE(cohen_sutherland<double>({-5, 0, 15, 10}, 0, 0, 10, 5, out));
  EXPECT_DOUBLE_EQ(out.x0, 0);
  EXPECT_DOUBLE_EQ(out.y0, 2.5);
  EXPECT_DOUBLE_EQ(out.x1, 5);
  EXPECT_DOUBLE_EQ(out.y1, 5);
  // Hand: (-2, 4) -> (2, 8) is y = x + 6, above the corner (0, 5) at x = 0 (y = 6): rejected though the
  // codes (LEFT, TOP) share no bit.
  EXPECT_FALSE(cohen_sutherland<double>({-2, 4, 2, 8}, 0, 0, 10, 5, out));
}

// Agreement with clip_line at w = 1 against the NDC box, on random segments in [-3, 3]².
TEST(CohenSutherland, AgreesWithHomogeneousClip) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-3, 3);
  ClipPlanes<double> planes;
  int accepted = 0;
  for (int k = 0; k < 100000; ++k) {
    const double x0 = u(rng), y0 = u(rng), x1 = u(rng), y1 = u(rng);
    PipeVertex<double> a, b;
    a.clip = Vec4<double>(x0, y0, 0, 1);
    b.clip = Vec4<double>(x1, y1, 0, 1);
    const bool h = clip_line(a, b, planes);
    Segment2<double> out{};
    const bool c = cohen_sutherland<double>({x0, y0, x1, y1}, -1, -1, 1, 1, out);
    ASSERT_EQ(h, c) << x0 << "," << y0 << " " << x1 << "," << y1;
    if (!h) continue;
    ++accepted;
    EXPECT_NEAR(out.x0, a.clip.x, 1e-13);
    EXPECT_NEAR(out.y0, a.clip.y, 1e-13);
    EXPECT_NEAR(out.x1, b.clip.x, 1e-13);
    EXPECT_NEAR(out.y1, b.clip.y, 1e-13);
  }
  EXPECT_GT(accepted, 10000);
}

// NaN/Inf anywhere: rejected, no loop.
TEST(CohenSutherland, NonFiniteRejected) {
  Segment2<double> out{};
  for (double v : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
    EXPECT_FALSE(cohen_sutherland<double>({v, 0, 1, 1}, 0, 0, 2, 2, out));
    EXPECT_FALSE(cohen_sutherland<double>({0, 0, 1, v}, 0, 0, 2, 2, out));
    EXPECT_FALSE(cohen_sutherland<double>({0, 0, 1, 1}, 0, 0, v, 2, out));
  }
  EXPECT_FALSE(cohen_sutherland<double>({0, 0, 1, 1}, 2, 0, 0, 2, out));  // empty rectangle
}

// Torture (the cases that broke other clippers: plotink #40, SDL #10866): bounds of 1e-9 in float and
// double, far endpoints, corner grazing. Must terminate with a result inside the box, and swapping the
// endpoints must give the same segment reversed, bit for bit.
template <class S>
void torture(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), e(-12, 12);
  int accepted = 0;
  for (int k = 0; k < 20000; ++k) {
    const S lo = S(1e-9 * u(rng)), hi = S(lo + S(1e-9));
    auto coord = [&] { return S(u(rng) * std::pow(10.0, e(rng))); };
    Segment2<S> s{coord(), coord(), coord(), coord()};
    if (k % 4 == 0) s = {lo, S(hi + S(1e-3)), S(lo - S(1e-3)), hi};  // through the corner (lo, hi)
    Segment2<S> o{}, r{};
    const bool ok = cohen_sutherland<S>(s, lo, lo, hi, hi, o);
    const bool okr = cohen_sutherland<S>({s.x1, s.y1, s.x0, s.y0}, lo, lo, hi, hi, r);
    ASSERT_EQ(ok, okr);
    if (!ok) continue;
    ++accepted;
    for (S v : {o.x0, o.x1, o.y0, o.y1}) {
      EXPECT_GE(v, lo);
      EXPECT_LE(v, hi);
    }
    EXPECT_EQ(std::memcmp(&o.x0, &r.x1, sizeof(S)), 0);
    EXPECT_EQ(std::memcmp(&o.y1, &r.y0, sizeof(S)), 0);
  }
  EXPECT_GT(accepted, 0);
}
TEST(CohenSutherland, TortureTerminatesInsideAndSymmetric) {
  torture<double>(1);
  torture<float>(2);
}

}  // namespace
}  // namespace ff::ref
