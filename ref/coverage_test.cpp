// Coverage classes: a legal Bresenham line and a parallelogram rasterizer pass; a line fragment moved
// by one unit passes (§3.4.1 rule 1), by two fails, and so do gaps, thinned lines and a line drawn
// too thin (each NEAR pixel needs a fragment of its own); points and triangles near pixel edges get
// MAY.
#include "ref/coverage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace ff::ref {
namespace {

template <class S>
WindowVertex<S> wv(double x, double y) {
  WindowVertex<S> v;
  v.win = Vec3<S>(S(x), S(y), S(0));
  return v;
}

std::vector<Pixel> pixels_of(const std::vector<LineFragment<double>>& f) {
  std::vector<Pixel> p;
  for (const auto& x : f) p.push_back({x.x, x.y});
  return p;
}

bool line_passes(const WindowVertex<double>& a, const WindowVertex<double>& b, int width, int bits,
                 const std::vector<Pixel>& produced, std::string* why = nullptr) {
  CoverageMap m(64, 64);
  classify_line(a, b, width, bits, m);
  auto c = check_coverage(m, produced);
  auto r = check_line_rules(a, b, width, bits, produced);
  if (why) *why = r.why + " extra " + std::to_string(c.extra.size()) + " missing " + std::to_string(c.missing.size());
  return c.ok() && r.ok;
}

// A Bresenham line between pixel centres (the slide's algorithm on its own terms) is legal, and so is
// the reference's own diamond exit. Hand-picked line (0.5,0.5)-(20.5,7.5), slope 7/20: column i's
// centre has y = 0.5 + 0.35 i, so column 4 is row 1 (1.9), column 5 row 2 (2.25), column 6 row 2
// (2.6), column 7 row 2 (2.95), all robustly. §3.4.1 rule 1 lets a fragment move by one unit: moving
// column 5's to row 3 leaves (5,2) NEAR and empty but satisfied (moved), so the line still passes;
// moving it to row 4 lands two units away, on MUST-NOT.
TEST(LineCoverage, BresenhamPassesAndAFragmentMovedByOneUnitIsLegal) {
  auto a = wv<double>(0.5, 0.5), b = wv<double>(20.5, 7.5);
  auto bres = pixels_of(rasterize_line(a, b, 1, 8, LineAlgo::Bresenham));
  std::string why;
  EXPECT_TRUE(line_passes(a, b, 1, 8, bres, &why)) << why;
  EXPECT_TRUE(line_passes(a, b, 1, 8, pixels_of(rasterize_line(a, b, 1, 8, LineAlgo::DiamondExit)), &why)) << why;
  auto moved = bres;
  ASSERT_EQ(moved[5], (Pixel{5, 2}));
  moved[5].y = 3;
  CoverageMap m(64, 64);
  classify_line(a, b, 1, 8, m);
  EXPECT_EQ(m.at(5, 2), Coverage::Near);
  EXPECT_EQ(m.at(5, 3), Coverage::May);
  EXPECT_EQ(m.at(5, 4), Coverage::MustNot);  // two rows above row 2, and columns 4 and 6 reach row 3 at most
  auto c = check_coverage(m, moved);
  EXPECT_TRUE(c.ok());
  ASSERT_EQ(c.moved.size(), 1u);
  EXPECT_EQ(c.moved[0], (Pixel{5, 2}));
  EXPECT_TRUE(line_passes(a, b, 1, 8, moved, &why)) << why;
  moved[5].y = 4;
  EXPECT_EQ(check_coverage(m, moved).extra.size(), 1u);
}

// Rule 1 read as a correspondence: each NEAR pixel needs a fragment of its own. Columns 4, 5 and 6
// left empty: (5,2) has no fragment within one unit at all and is missing. (4,1) and (6,2) are
// served, because every NEAR pixel towards the ends can move one column outwards: (4,1) -> (3,1),
// (3,1) -> (2,1), (2,1) -> (1,0), the fragment of the NEAR pixel (1,0), which sits on the window's
// bottom row and is forgiven; (6,2) -> (7,2) -> ... -> (19,7), the last fragment, which is MAY.
TEST(LineCoverage, NearPixelsWithoutAFragmentOfTheirOwnAreMissing) {
  auto a = wv<double>(0.5, 0.5), b = wv<double>(20.5, 7.5);
  CoverageMap m(64, 64);
  classify_line(a, b, 1, 8, m);
  std::vector<Pixel> gap;
  for (const Pixel& p : pixels_of(rasterize_line(a, b, 1, 8, LineAlgo::DiamondExit)))
    if (p.x < 4 || p.x > 6) gap.push_back(p);
  auto c = check_coverage(m, gap);
  EXPECT_EQ(c.missing, (std::vector<Pixel>{{5, 2}}));
  EXPECT_EQ(c.moved, (std::vector<Pixel>{{4, 1}, {6, 2}}));
  EXPECT_TRUE(c.extra.empty());
}

// The same line with only every third column drawn (0, 3, ..., 18: 7 fragments). NEAR is columns
// 1..18 except 10, where the line passes at y = 0.5 + 0.35·10 = 4.0, exactly between two rows' centres
// (a diamond tie: MAY): 17 pixels. (1,0) is on the bottom row and forgiven: 16 to serve. Of the 7
// fragments, (0,0) lies within one unit of no NEAR pixel but (1,0), and the 6 others are their own
// columns' NEAR pixels: 16 - 6 = 10 missing. Drawn at width 1 where width 3 is asked for (the line
// moved 10 rows up, off the border): 3 NEAR pixels in each of those 17 columns, 51, against 20
// fragments: at least 31 missing.
TEST(LineCoverage, OneFragmentCannotServeSeveralNearPixels) {
  auto a = wv<double>(0.5, 0.5), b = wv<double>(20.5, 7.5);
  const auto de = pixels_of(rasterize_line(a, b, 1, 8, LineAlgo::DiamondExit));
  ASSERT_EQ(de.size(), 20u);
  std::vector<Pixel> thirds;
  for (const Pixel& p : de)
    if (p.x % 3 == 0) thirds.push_back(p);
  CoverageMap m(64, 64);
  classify_line(a, b, 1, 8, m);
  auto c = check_coverage(m, thirds);
  EXPECT_EQ(c.missing.size(), 10u);
  EXPECT_EQ(c.moved, (std::vector<Pixel>{{1, 0}}));
  auto a10 = wv<double>(0.5, 10.5), b10 = wv<double>(20.5, 17.5);
  CoverageMap wide(64, 64);
  classify_line(a10, b10, 3, 8, wide);
  EXPECT_GE(check_coverage(wide, pixels_of(rasterize_line(a10, b10, 1, 8, LineAlgo::DiamondExit))).missing.size(), 31u);
}

// Capacity by hand on a 5×3 map: NEAR at (1,1) and (3,1), only (2,1) written between them. One
// fragment may land there (writers 1): one NEAR pixel is served, the other is missing. Two may
// (writers 2, e.g. two primitives cross there): both are served.
TEST(LineCoverage, AWrittenPixelServesAsManyNearPixelsAsItsWriters) {
  std::vector<Coverage> cls(15, Coverage::May);
  cls[1 * 5 + 1] = cls[1 * 5 + 3] = Coverage::Near;
  auto written = [](int x, int y) { return x == 2 && y == 1; };
  std::vector<std::uint8_t> one(15, 1), two(15, 1);
  two[1 * 5 + 2] = 2;
  auto count = [](const std::vector<NearOutcome>& o, NearOutcome k) { return std::count(o.begin(), o.end(), k); };
  const auto r1 = match_near(5, 3, cls, one, written), r2 = match_near(5, 3, cls, two, written);
  EXPECT_EQ(count(r1, NearOutcome::Moved), 1);
  EXPECT_EQ(count(r1, NearOutcome::Missing), 1);
  EXPECT_EQ(count(r2, NearOutcome::Moved), 2);
  EXPECT_EQ(count(r2, NearOutcome::Missing), 0);
}

// On the window border a fragment may have moved out of the window, where nothing is written: a
// NEAR pixel in row 0 with nothing produced is forgiven (moved), one in row 1 is not. Hand line:
// (0.5,0.5)-(20.5,0.5) runs through row 0's centres: it exits the diamonds of columns 0..19 and ends
// in column 20's, so the diamond-exit fragments are columns 0..19 and NEAR, without the first and
// last, is columns 1..18.
TEST(LineCoverage, NearPixelOnTheWindowBorderIsForgiven) {
  auto a = wv<double>(0.5, 0.5), b = wv<double>(20.5, 0.5);
  CoverageMap m(64, 64);
  classify_line(a, b, 1, 8, m);
  ASSERT_EQ(m.at(10, 0), Coverage::Near);
  auto c = check_coverage(m, {});
  EXPECT_TRUE(c.missing.empty());
  EXPECT_EQ(c.moved.size(), 18u);
  auto up = wv<double>(0.5, 1.5), upEnd = wv<double>(20.5, 1.5);
  CoverageMap m1(64, 64);
  classify_line(up, upEnd, 1, 8, m1);
  EXPECT_EQ(check_coverage(m1, {}).missing.size(), 18u);
}

// A parallelogram rasterizer in the style of llvmpipe (x-major: columns whose centre lies in
// [xa, xb), the row whose centre is nearest the line at the column centre) on random lines with
// generic endpoints: legal everywhere. The reference's diamond exit passes its own classes too, at 4
// and 8 subpixel bits, in every direction.
std::vector<Pixel> parallelogram(double xa, double ya, double xb, double yb) {
  std::vector<Pixel> out;
  const bool xm = std::abs(xb - xa) >= std::abs(yb - ya);
  if (!xm) {
    for (auto p : parallelogram(ya, xa, yb, xb)) out.push_back({p.y, p.x});
    return out;
  }
  const double lo = std::min(xa, xb), hi = std::max(xa, xb), m = (yb - ya) / (xb - xa);
  for (int i = int(std::floor(lo - 0.5)); i <= int(std::ceil(hi)); ++i) {
    const double cx = i + 0.5;
    const bool in = xa < xb ? (cx >= xa && cx < xb) : (cx <= xa && cx > xb);
    if (in) out.push_back({i, int(std::floor(ya + (cx - xa) * m))});
  }
  return out;
}

TEST(LineCoverage, ParallelogramAndDiamondExitPassRandomLines) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(2, 60);
  int pass = 0;
  for (int k = 0; k < 2000; ++k) {
    auto a = wv<double>(u(rng), u(rng)), b = wv<double>(u(rng), u(rng));
    std::string why;
    for (int bits : {4, 8}) {
      EXPECT_TRUE(line_passes(a, b, 1, bits, pixels_of(rasterize_line(a, b, 1, bits, LineAlgo::DiamondExit)), &why))
          << why;
      for (int w : {2, 3})
        EXPECT_TRUE(line_passes(a, b, w, bits, pixels_of(rasterize_line(a, b, w, bits, LineAlgo::DiamondExit)), &why))
            << "width " << w << why;
    }
    const bool ok = line_passes(a, b, 1, 8, parallelogram(a.win.x, a.win.y, b.win.x, b.win.y), &why);
    EXPECT_TRUE(ok) << a.win.x << "," << a.win.y << " " << b.win.x << "," << b.win.y << why;
    pass += ok;
  }
  EXPECT_EQ(pass, 2000);
}

// Mutant BresenhamTruncated: endpoints (int)(x - 1/2) move the whole line by up to one pixel in x
// and in y. §3.4.1 rule 1 allows exactly that ("no more than one unit in either x or y"), so on
// lines away from the window border the mutant is a legal rasterizer: all 200 random lines pass the
// per-pixel classes and the count and column rules, so the catalogue must not kill it (docs/mutants.md
// lists it as a legal control).
TEST(LineCoverage, TruncatedBresenhamIsLegalUnderRuleOne) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(2, 60);
  for (int k = 0; k < 200; ++k) {
    auto a = wv<double>(u(rng), u(rng)), b = wv<double>(u(rng), u(rng));
    std::string why;
    EXPECT_TRUE(line_passes(
        a, b, 1, 8,
        pixels_of(rasterize_line(a, b, 1, 8, LineAlgo::Bresenham, false, SlideLineChange::TruncatedEndpoints)), &why))
        << a.win.x << "," << a.win.y << " " << b.win.x << "," << b.win.y << why;
  }
}

// Count and column rules by hand: the 20-column line has 20 diamond-exit fragments; 22 fragments
// (+2) fail the count rule, two fragments in one column fail the column rule.
TEST(LineCoverage, NonPerPixelRules) {
  auto a = wv<double>(0.5, 0.5), b = wv<double>(20.5, 7.5);
  auto de = pixels_of(rasterize_line(a, b, 1, 8, LineAlgo::DiamondExit));
  ASSERT_EQ(de.size(), 20u);
  auto more = de;
  more.push_back({20, 7});
  EXPECT_TRUE(check_line_rules(a, b, 1, 8, more).ok);  // +1: allowed
  more.push_back({21, 7});
  EXPECT_FALSE(check_line_rules(a, b, 1, 8, more).ok);
  auto twice = de;
  twice[3] = {2, 0};  // column 2 (hand: y = 1.2 there, row 1) now also holds row 0
  auto r = check_line_rules(a, b, 1, 8, twice);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.maxPerColumn, 2);
}

// Points: centre (2.5, 2.5) is robust (MUST (2,2), neighbours MUST-NOT); 1e-4 below the edge x = 3 at
// 4 subpixel bits (snap error 1/32) pixels 2 and 3 are both MAY.
TEST(PointCoverage, NearEdgeIsMay) {
  CoverageMap m(8, 8);
  classify_point(Vec3<double>(2.5, 2.5, 0), 1.0, m);
  EXPECT_EQ(m.at(2, 2), Coverage::Must);
  EXPECT_EQ(m.at(3, 2), Coverage::MustNot);
  CoverageMap n(8, 8);
  classify_point(Vec3<double>(3 - 1e-4, 2.5, 0), 1.0, n);
  EXPECT_EQ(n.at(2, 2), Coverage::May);
  EXPECT_EQ(n.at(3, 2), Coverage::May);
  EXPECT_EQ(n.at(4, 2), Coverage::MustNot);
  // Size 2.5 may round to 2 or 3: size-3 square at floor = 2 (1..3) vs size-2 at corner 3 (2..3).
  CoverageMap s(8, 8);
  classify_point(Vec3<double>(2.7, 2.7, 0), 2.5, s);
  EXPECT_EQ(s.at(2, 2), Coverage::Must);
  EXPECT_EQ(s.at(1, 1), Coverage::May);
}

// §4.1.2: a size-3 point centred on (2.5, 2.5) covers pixels 1..3 in x and y; with the scissor box
// x in [0, 2), y in [0, 8) the fragments at x = 2, 3 are discarded, so those pixels are MUST-NOT
// (the reference would otherwise demand pixels a correct driver never writes).
TEST(PointCoverage, ScissoredPixelsAreMustNot) {
  CoverageMap m(8, 8);
  m.set_scissor(true, 0, 0, 2, 8);
  classify_point(Vec3<double>(2.5, 2.5, 0), 3.0, m);
  EXPECT_EQ(m.at(1, 2), Coverage::Must);
  EXPECT_EQ(m.at(2, 2), Coverage::MustNot);
  EXPECT_EQ(m.at(3, 2), Coverage::MustNot);
  m.set_scissor(false, 0, 0, 0, 0);
  m.begin_primitive();
  classify_point(Vec3<double>(2.5, 2.5, 0), 3.0, m);
  EXPECT_EQ(m.at(3, 2), Coverage::Must);
}

// Triangles: rasterize_triangle (exact spans, top-left ties) always passes classify_triangle (edge
// bands); a centre exactly on an edge is MAY, deep inside MUST.
TEST(TriangleCoverage, RasterizerPassesAndEdgesAreMay) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0, 32);
  for (int k = 0; k < 500; ++k) {
    auto a = wv<double>(u(rng), u(rng)), b = wv<double>(u(rng), u(rng)), c = wv<double>(u(rng), u(rng));
    CoverageMap m(32, 32);
    classify_triangle(a, b, c, 8, m);
    std::vector<Pixel> got;
    for (const auto& f : rasterize_triangle(a, b, c, 8)) got.push_back({f.x, f.y});
    EXPECT_TRUE(check_coverage(m, got).ok()) << k;
  }
  CoverageMap m(16, 16);
  classify_triangle(wv<double>(0.5, 0.5), wv<double>(10.5, 0.5), wv<double>(0.5, 10.5), 8, m);
  EXPECT_EQ(m.at(0, 0), Coverage::May);  // the centre is the vertex
  EXPECT_EQ(m.at(3, 0), Coverage::May);  // on the bottom edge
  EXPECT_EQ(m.at(3, 3), Coverage::Must);
  EXPECT_EQ(m.at(9, 9), Coverage::MustNot);
}

// The writer count by construction (Outputs::writers): a primitive counts once however often it
// raises a pixel; a rule-4 pair counts once; in a chain A, B, C only (A, B) merges, since rule 4 says
// nothing about A and C; a primitive not paired with the previous one adds one.
TEST(CoverageMap, WritersCountPrimitivesAndMergeRuleFourPairsOnce) {
  CoverageMap m(4, 4);
  m.begin_primitive();
  m.raise(1, 1, Coverage::May);
  m.raise(1, 1, Coverage::Near);
  EXPECT_EQ(m.writers[1 * 4 + 1], 1);
  EXPECT_EQ(m.at(1, 1), Coverage::Near);
  m.begin_primitive(true);
  m.raise(1, 1, Coverage::May);
  EXPECT_EQ(m.writers[1 * 4 + 1], 1);
  m.begin_primitive(true);
  m.raise(1, 1, Coverage::May);
  EXPECT_EQ(m.writers[1 * 4 + 1], 2);
  m.begin_primitive(false);
  m.raise(1, 1, Coverage::MustNot);  // MUST-NOT: this primitive cannot write there, no writer
  m.raise(2, 2, Coverage::May);
  EXPECT_EQ(m.writers[1 * 4 + 1], 2);
  EXPECT_EQ(m.writers[2 * 4 + 2], 1);
  EXPECT_EQ(m.writers[0], 0);
}

}  // namespace
}  // namespace ff::ref
