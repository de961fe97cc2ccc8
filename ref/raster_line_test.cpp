// Line rasterization: diamond exit against a brute force on a lattice, hand-computed cases, the
// slides' Bresenham/midpoint/DDA, wide lines, mutants, NaN/Inf.
#include "ref/raster_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace ff::ref {
namespace {

template <class S>
WindowVertex<S> wv(double x, double y, double w = 1) {
  WindowVertex<S> v;
  v.win = Vec3<S>(S(x), S(y), S(0));
  v.w = S(w);
  return v;
}

template <class S>
std::vector<Pixel> pixels(const std::vector<LineFragment<S>>& f) {
  std::vector<Pixel> p;
  for (const auto& x : f) p.push_back({x.x, x.y});
  return p;
}

std::vector<Pixel> sorted(std::vector<Pixel> p) {
  std::sort(p.begin(), p.end());
  return p;
}

// ---- brute force: an independent diamond-exit oracle ----
// Units of 2^-36 px, so a 1/16-px lattice point is an integer (2^32 units) and the spec's perturbation
// -(ε, ε²) is taken literally with a finite ε = 2^-18 px (ε² = 1 unit), far below every gap of the
// 1/16 lattice (a configuration's nearest non-tie is ≥ 2^-14 px away), so the finite ε decides as the
// infinitesimal one. g(t) = |x(t) - cx| + |y(t) - cy| - 1/2 is convex and piecewise linear along the
// segment, so its minimum over [0, 1] is at t = 0, t = 1 or where x(t) = cx or y(t) = cy: the segment
// meets the open diamond iff g < 0 at one of those ≤ 4 points. Exact in 128-bit integers.
struct Brute {
  static constexpr i128 kPx = i128(1) << 36, kEps = i128(1) << 18, kEps2 = 1;
  static i128 ab(i128 v) { return v < 0 ? -v : v; }
  // q·g(p/q) for the segment a + t·d relative to the centre.
  static i128 g(i128 ax, i128 ay, i128 dx, i128 dy, i128 p, i128 q) {
    return ab(q * ax + p * dx) + ab(q * ay + p * dy) - q * (kPx / 2);
  }
  // Lattice coordinates in 1/16 px.
  static bool produces(int x0, int y0, int x1, int y1, int i, int j) {
    const i128 s = kPx / 16;
    const i128 cx = i128(2 * i + 1) * (kPx / 2), cy = i128(2 * j + 1) * (kPx / 2);
    const i128 ax = x0 * s - kEps - cx, ay = y0 * s - kEps2 - cy;
    const i128 dx = i128(x1 - x0) * s, dy = i128(y1 - y0) * s;
    if (g(ax, ay, dx, dy, 1, 1) < 0) return false;  // ends in the diamond
    if (g(ax, ay, dx, dy, 0, 1) < 0) return true;
    // x(t) = 0 at t = -ax/dx; y(t) = 0 at t = -ay/dy (only inside [0, 1]).
    auto at = [&](i128 num, i128 den) {
      if (den == 0) return false;
      if (den < 0) {
        num = -num;
        den = -den;
      }
      if (num < 0 || num > den) return false;
      return g(ax, ay, dx, dy, num, den) < 0;
    };
    return at(-ax, dx) || at(-ay, dy);
  }
};

std::vector<Pixel> brute_line(int x0, int y0, int x1, int y1) {
  std::vector<Pixel> out;
  for (int j = -1; j <= 8; ++j)
    for (int i = -1; i <= 8; ++i)
      if (Brute::produces(x0, y0, x1, y1, i, j)) out.push_back({i, j});
  return out;
}

// Every line with endpoints on the 1/16-px lattice of an 8×8 window is too many (2.8e8): all lines
// from 4 special starts (pixel centre, pixel corner, diamond vertex, generic) to all 129² lattice
// points, plus 2e5 random pairs with a fixed seed. Diamond exit at 4 subpixel bits (the lattice
// itself, so snapping is the identity) must equal the brute force exactly.
TEST(DiamondExit, LatticeAgainstBruteForce) {
  std::vector<std::array<int, 4>> lines;
  const int starts[4][2] = {{56, 56}, {64, 64}, {64, 56}, {37, 83}};
  for (auto& s : starts)
    for (int y = 0; y <= 128; ++y)
      for (int x = 0; x <= 128; ++x) lines.push_back({s[0], s[1], x, y});
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> u(0, 128);
  for (int k = 0; k < 200000; ++k) lines.push_back({u(rng), u(rng), u(rng), u(rng)});
  size_t mismatches = 0, fragments = 0;
  for (const auto& l : lines) {
    auto ref = sorted(pixels(rasterize_line(wv<double>(l[0] / 16.0, l[1] / 16.0), wv<double>(l[2] / 16.0, l[3] / 16.0),
                                            1, 4, LineAlgo::DiamondExit)));
    auto brute = sorted(brute_line(l[0], l[1], l[2], l[3]));
    fragments += brute.size();
    if (ref != brute && ++mismatches <= 5)
      ADD_FAILURE() << "line (" << l[0] << "," << l[1] << ")-(" << l[2] << "," << l[3] << ")/16: " << ref.size()
                    << " fragments vs brute force " << brute.size();
  }
  EXPECT_EQ(mismatches, 0u) << "of " << lines.size() << " lines";
  EXPECT_GT(lines.size(), 250000u);
  EXPECT_GT(fragments, lines.size());  // the set is not trivially empty
}

// Hand-computed: a horizontal line exactly between rows (y = 1) goes down: the perturbation -ε²
// puts it just below the top vertices of row 0's diamonds. Half-open: x = 4 is not reached.
TEST(DiamondExit, HorizontalBetweenRowsGoesDown) {
  auto f = pixels(rasterize_line(wv<double>(0, 1), wv<double>(4, 1), 1, 8, LineAlgo::DiamondExit));
  EXPECT_EQ(f, (std::vector<Pixel>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  // Vertical at x = 1: -ε moves it into column 0.
  auto v = pixels(rasterize_line(wv<double>(1, 0), wv<double>(1, 3), 1, 8, LineAlgo::DiamondExit));
  EXPECT_EQ(v, (std::vector<Pixel>{{0, 0}, {0, 1}, {0, 2}}));
}

// Hand-computed: centre to centre. The first diamond contains the start (produced); the last
// contains the end (not produced) unless the LastPixelDrawn mutant is on.
TEST(DiamondExit, CentreToCentreIsHalfOpen) {
  auto f = pixels(rasterize_line(wv<double>(0.5, 0.5), wv<double>(4.5, 0.5), 1, 8, LineAlgo::DiamondExit));
  EXPECT_EQ(f, (std::vector<Pixel>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  auto m = pixels(rasterize_line(wv<double>(0.5, 0.5), wv<double>(4.5, 0.5), 1, 8, LineAlgo::DiamondExit, true));
  EXPECT_EQ(m.size(), 5u);
  EXPECT_EQ(m.back(), (Pixel{4, 0}));
  // Reversed direction: order follows a -> b.
  auto r = pixels(rasterize_line(wv<double>(4.5, 0.5), wv<double>(0.5, 0.5), 1, 8, LineAlgo::DiamondExit));
  EXPECT_EQ(r, (std::vector<Pixel>{{4, 0}, {3, 0}, {2, 0}, {1, 0}}));
}

// Hand-computed: slope 2/5 between centres; at column centres y = 0.5, 0.9, 1.3, 1.7, 2.1, so rows
// 0, 0, 1, 1, 2 (no ties), the same as the slide's Bresenham trace from (0,0) to (5,2).
TEST(DiamondExit, SlopeTwoFifths) {
  auto f = pixels(rasterize_line(wv<double>(0.5, 0.5), wv<double>(5.5, 2.5), 1, 8, LineAlgo::DiamondExit));
  const std::vector<Pixel> hand{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}};
  EXPECT_EQ(f, hand);
  EXPECT_EQ(pixels(rasterize_line(wv<double>(0.5, 0.5), wv<double>(5.5, 2.5), 1, 8, LineAlgo::Bresenham)), hand);
}

// Snapping is round-half-even at k/2^(bits+1): 0.5 + 1/512 snaps to 0.5 + 0 at 8 bits (tie to even,
// 128 + 0.5 -> 128) and 0.5 + 3/512 to 0.5 + 2/256 (130.5 -> 130)... checked through the grid directly.
TEST(DiamondExit, SnapRoundHalfEven) {
  std::int64_t g = 0;
  ASSERT_TRUE(snap_to_grid(0.5 + 1.0 / 512, 8, g));
  EXPECT_EQ(g, 128);  // 128.5 -> 128 (even)
  ASSERT_TRUE(snap_to_grid(0.5 + 3.0 / 512, 8, g));
  EXPECT_EQ(g, 130);  // 129.5 -> 130 (even)
  ASSERT_TRUE(snap_to_grid(-0.5 - 1.0 / 512, 8, g));
  EXPECT_EQ(g, -128);
  ASSERT_TRUE(snap_to_grid(0.49999997f, 8, g));  // 127.99999 -> 128
  EXPECT_EQ(g, 128);
  EXPECT_FALSE(snap_to_grid(std::nan(""), 8, g));
  EXPECT_FALSE(snap_to_grid(1e30, 8, g));
}

// The same line at every tier gives the same fragments (decisions are exact; inputs are floats).
TEST(DiamondExit, TiersAgree) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 64.f);
  for (int k = 0; k < 200; ++k) {
    float x0 = u(rng), y0 = u(rng), x1 = u(rng), y1 = u(rng);
    auto d = pixels(rasterize_line(wv<double>(x0, y0), wv<double>(x1, y1), 1, 8, LineAlgo::DiamondExit));
    EXPECT_EQ(pixels(rasterize_line(wv<float>(x0, y0), wv<float>(x1, y1), 1, 8, LineAlgo::DiamondExit)), d);
    EXPECT_EQ(pixels(rasterize_line(wv<long double>(x0, y0), wv<long double>(x1, y1), 1, 8, LineAlgo::DiamondExit)), d);
    EXPECT_EQ(pixels(rasterize_line(wv<Quad>(x0, y0), wv<Quad>(x1, y1), 1, 8, LineAlgo::DiamondExit)), d);
    if (k < 20) {
      EXPECT_EQ(pixels(rasterize_line(wv<Mpfr>(x0, y0), wv<Mpfr>(x1, y1), 1, 8, LineAlgo::DiamondExit)), d);
    }
  }
}

// §3.4.2 hand-computed: width 3 centre line y = 2.5 is shifted to y = 1.5, whose width-1 fragments
// (rows 1) are replicated upward: rows 1, 2, 3 in columns 0..3.
TEST(DiamondExit, WideLineReplicatesInMinorDirection) {
  auto f = sorted(pixels(rasterize_line(wv<double>(0.5, 2.5), wv<double>(4.5, 2.5), 3, 8, LineAlgo::DiamondExit)));
  std::vector<Pixel> hand;
  for (int x = 0; x < 4; ++x)
    for (int y = 1; y <= 3; ++y) hand.push_back({x, y});
  EXPECT_EQ(f, sorted(hand));
  // y-major width 2: x shifted by -1/2: the line x = 2.0 -> column 1 (x = 2 - ε), replicated to column 2.
  auto v = sorted(pixels(rasterize_line(wv<double>(2.5, 0.5), wv<double>(2.5, 3.5), 2, 8, LineAlgo::DiamondExit)));
  EXPECT_EQ(v, sorted({{1, 0}, {2, 0}, {1, 1}, {2, 1}, {1, 2}, {2, 2}}));
}

// Hand-computed t: pixel (2,0) centre (2.5, 0.5) on (0.5,0.5)-(4.5,0.5) projects to t = 1/2; with
// wa = 1, wb = 3 the perspective-correct weight is (1/2/3) / (1/2/1 + 1/2/3) = 1/4.
TEST(DiamondExit, AttributeParameter) {
  auto f = rasterize_line(wv<double>(0.5, 0.5, 1), wv<double>(4.5, 0.5, 3), 1, 8, LineAlgo::DiamondExit);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_DOUBLE_EQ(f[2].tLinear, 0.5);
  EXPECT_DOUBLE_EQ(f[2].t, 0.25);
  EXPECT_DOUBLE_EQ(f[0].tLinear, 0.0);
}

// Bresenham (incremental decision variable) and midpoint (direct evaluation of f at the midpoint)
// are the same algorithm for integer endpoints: identical in all 8 octants and on the axes/diagonals.
TEST(SlideLines, BresenhamEqualsMidpointAllOctants) {
  int octants[8] = {0};
  for (int dy = -13; dy <= 13; ++dy)
    for (int dx = -13; dx <= 13; ++dx) {
      auto b = bresenham_pixels(20, 20, 20 + dx, 20 + dy, false);
      auto m = midpoint_pixels(20, 20, 20 + dx, 20 + dy, false);
      EXPECT_EQ(b, m) << dx << "," << dy;
      // Hand-derivable: max(|dx|, |dy|) fragments, the first at the start.
      ASSERT_EQ(b.size(), size_t(std::max(std::abs(dx), std::abs(dy))));
      if (!b.empty()) {
        EXPECT_EQ(b.front(), (Pixel{20, 20}));
      }
      if (dx != 0 || dy != 0) {
        int o = (dx < 0) * 4 + (dy < 0) * 2 + (std::abs(dx) < std::abs(dy));
        ++octants[o];
      }
      EXPECT_EQ(bresenham_pixels(20, 20, 20 + dx, 20 + dy, true), midpoint_pixels(20, 20, 20 + dx, 20 + dy, true));
    }
  for (int o : octants) EXPECT_GT(o, 0);
  // Through rasterize_line from pixel centres.
  EXPECT_EQ(pixels(rasterize_line(wv<double>(3.5, 9.5), wv<double>(-4.5, 2.5), 1, 8, LineAlgo::Bresenham)),
            pixels(rasterize_line(wv<double>(3.5, 9.5), wv<double>(-4.5, 2.5), 1, 8, LineAlgo::Midpoint)));
}

// The slide's trace, by hand: (0,0) -> (5,2), d = 2·2 - 5 = -1: (0,0) d=3; (1,0) d=-3 y=1; (2,1) d=1;
// (3,1) d=-5 y=2; (4,2).
TEST(SlideLines, BresenhamSlideTrace) {
  EXPECT_EQ(bresenham_pixels(0, 0, 5, 2, false), (std::vector<Pixel>{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}}));
}

// Mutant BresenhamTruncated: (int)(x - 1/2) instead of the nearest centre. x = 1.2 is in pixel 1 but
// truncates to 0 (hand): the whole line moves.
TEST(SlideLines, TruncatedBresenhamMutantMoves) {
  auto good = pixels(rasterize_line(wv<double>(1.2, 1.2), wv<double>(6.2, 1.2), 1, 8, LineAlgo::Bresenham));
  auto bad = pixels(rasterize_line(wv<double>(1.2, 1.2), wv<double>(6.2, 1.2), 1, 8, LineAlgo::Bresenham, false,
                                   SlideLineChange::TruncatedEndpoints));
  EXPECT_EQ(good, (std::vector<Pixel>{{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}}));
  EXPECT_EQ(bad, (std::vector<Pixel>{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}));
}

// DDA drift: the accumulated minor coordinate against its exact value ya + (xc - xa)·m evaluated in
// MPFR from the same inputs. Bound for double (analysis: n steps × half an ulp of |y| ≤ 2^12, i.e.
// 8192 × 2^-41 ≈ 4e-9 px); float must be visibly worse and grow with length.
template <class S>
double dda_drift(double len, double slope) {
  auto a = wv<S>(0.5, 0.5), b = wv<S>(0.5 + len, 0.5 + len * slope);
  auto tr = dda_trace(a, b, false);
  const Mpfr ax(a.win.x), ay(a.win.y), bx(b.win.x), by(b.win.y);
  const Mpfr m = (by - ay) / (bx - ax);
  double worst = 0;
  for (const auto& s : tr) {
    Mpfr exact = ay + (Mpfr(s.x) + Mpfr(0.5) - ax) * m;
    worst = std::max(worst, std::abs(Traits<Mpfr>::to_double(Mpfr(Mpfr(s.minor) - exact))));
  }
  return worst;
}

TEST(SlideLines, DdaDriftBoundedInDoubleGrowsInFloat) {
  const double d8k = dda_drift<double>(8192, 1.0 / 3);
  const double f1k = dda_drift<float>(1024, 1.0 / 3), f8k = dda_drift<float>(8192, 1.0 / 3);
  RecordProperty("double_8192", std::to_string(d8k));
  RecordProperty("float_1024", std::to_string(f1k));
  RecordProperty("float_8192", std::to_string(f8k));
  std::printf("DDA drift (px): double@8192 %.3g, float@1024 %.3g, float@8192 %.3g\n", d8k, f1k, f8k);
  EXPECT_LT(d8k, 1e-8);
  EXPECT_GT(f8k, 1e4 * d8k);
  EXPECT_GT(f8k, 2 * f1k);
  // The pixels: float's drift moves some of them against the double trace. Slope 1/3 keeps every
  // centre >= 1/6 px from a row edge, so use an irrational-looking slope (1/pi) for this count.
  const double m = 0.3183098861837907;
  auto tf = dda_trace(wv<float>(0.5, 0.5), wv<float>(8192.5, 0.5 + 8192.0 * m), false);
  auto td = dda_trace(wv<double>(0.5, 0.5), wv<double>(8192.5, 0.5 + 8192.0 * m), false);
  ASSERT_EQ(tf.size(), td.size());
  int moved = 0;
  for (size_t i = 0; i < tf.size(); ++i) moved += tf[i].y != td[i].y;
  std::printf("DDA float@8192: %d of %zu pixels differ from double\n", moved, tf.size());
  EXPECT_GT(moved, 0);
}

// NaN/Inf/huge endpoints: every algorithm returns (nothing), none loops.
TEST(Lines, NonFiniteInputsGiveNoFragments) {
  const double bad[] = {std::nan(""), INFINITY, -INFINITY, 1e30};
  for (double v : bad)
    for (LineAlgo algo : {LineAlgo::DiamondExit, LineAlgo::Bresenham, LineAlgo::Midpoint, LineAlgo::DDA}) {
      EXPECT_TRUE(rasterize_line(wv<double>(v, 1), wv<double>(5, 5), 1, 8, algo).empty());
      EXPECT_TRUE(rasterize_line(wv<float>(1, 1), wv<float>(5, float(v)), 3, 8, algo).empty());
    }
}

}  // namespace
}  // namespace ff::ref
