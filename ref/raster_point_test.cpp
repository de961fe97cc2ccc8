// Aliased points (§3.3.1): placement on both sides of pixel edges, odd and even sizes, the slide's
// ROUND(x) variant. Every expected square below is computed by hand from the rules in §3.3.1.
#include "ref/raster_point.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ff::ref {
namespace {

// Square [x0, x0+s) × [y0, y0+s) in the order rasterize_point emits (rows bottom to top).
std::vector<Pixel> square(int x0, int y0, int s) {
  std::vector<Pixel> p;
  for (int j = 0; j < s; ++j)
    for (int i = 0; i < s; ++i) p.push_back({x0 + i, y0 + j});
  return p;
}

template <class S>
std::vector<Pixel> pt(double x, double y, double size, PointRule r = PointRule::GL) {
  return rasterize_point(Vec3<S>(S(x), S(y), S(0)), S(size), r);
}

// Size 1: (floor xw, floor yw). On the edge x = 3 the pixel is 3; just below it, 2.
TEST(Points, SizeOneBothSidesOfAnEdge) {
  EXPECT_EQ(pt<double>(2.3, 4.7, 1), square(2, 4, 1));
  EXPECT_EQ(pt<double>(3.0, 4.0, 1), square(3, 4, 1));
  EXPECT_EQ(pt<float>(2.9999998f, 3.9999998f, 1), square(2, 3, 1));
  EXPECT_EQ(pt<double>(-0.25, -1.0, 1), square(-1, -1, 1));  // floor(-0.25) = -1
}

// Odd 3: centred on (floor x + 1/2, floor y + 1/2): pixels floor(x) - 1 .. floor(x) + 1.
TEST(Points, OddSizeCentredOnPixel) {
  EXPECT_EQ(pt<double>(2.3, 4.7, 3), square(1, 3, 3));
  EXPECT_EQ(pt<double>(3.0, 4.0, 3), square(2, 3, 3));
  EXPECT_EQ(pt<double>(2.999, 3.999, 3), square(1, 2, 3));
  EXPECT_EQ(pt<double>(10.5, 10.5, 5), square(8, 8, 5));
}

// Even 2: centred on the corner (floor(x + 1/2), floor(y + 1/2)): pixels corner - 1 .. corner.
// x = 2.5 is the edge: floor(3.0) = 3 -> 2..3; x = 2.4999 -> floor(2.9999) = 2 -> 1..2.
TEST(Points, EvenSizeCentredOnCorner) {
  EXPECT_EQ(pt<double>(2.3, 4.7, 2), square(1, 4, 2));  // corners (2, 5)
  EXPECT_EQ(pt<double>(2.5, 2.5, 2), square(2, 2, 2));
  EXPECT_EQ(pt<double>(2.4999, 2.4999, 2), square(1, 1, 2));
  EXPECT_EQ(pt<double>(10.6, 10.4, 4), square(9, 8, 4));  // corners (11, 10): 9..12, 8..11
  // 0.49999997f + 0.5f rounds to 1.0f in float; the exact floor(x + 1/2) is 0: pixels -1..0.
  EXPECT_EQ(pt<float>(0.49999997f, 0.49999997f, 2), square(-1, -1, 2));
}

// Size rounding: nearest integer, .5 up, 0 -> 1.
TEST(Points, SizeRounding) {
  EXPECT_EQ(rounded_point_size(2.5), 3);
  EXPECT_EQ(rounded_point_size(1.49), 1);
  EXPECT_EQ(rounded_point_size(0.0), 1);
  EXPECT_EQ(rounded_point_size(0.4f), 1);
  EXPECT_EQ(rounded_point_size(3.6), 4);
  EXPECT_EQ(rounded_point_size(std::nan("")), 1);
  EXPECT_EQ(pt<double>(2.3, 4.7, 2.6).size(), 9u);
}

// The slide's ROUND(x) = (int)(x + 0.5): (2.6, 2.4) -> (3, 2) where GL says (2, 2); (int) truncates
// toward zero, so x = -0.7 -> (int)(-0.2) = 0 where GL's floor gives -1.
TEST(Points, SlideRoundVariant) {
  EXPECT_EQ(pt<double>(2.6, 2.4, 1, PointRule::Round), square(3, 2, 1));
  EXPECT_EQ(pt<double>(2.6, 2.4, 1), square(2, 2, 1));
  EXPECT_EQ(pt<double>(-0.7, -1.7, 1, PointRule::Round), square(0, -1, 1));  // (int)(-0.2)=0, (int)(-1.2)=-1
  EXPECT_EQ(pt<double>(-0.7, -1.7, 1), square(-1, -2, 1));
  EXPECT_EQ(pt<double>(2.6, 2.4, 3, PointRule::Round), square(2, 1, 3));
}

TEST(Points, TiersAgree) {
  for (double x : {0.1, 0.5, 0.99999, 7.25, 100.5})
    for (double s : {1.0, 2.0, 3.0, 4.5}) {
      auto d = pt<double>(x, x * 0.7, s);
      EXPECT_EQ(pt<float>(x, x * 0.7, s), pt<double>(float(x), float(x * 0.7), s));
      EXPECT_EQ(pt<long double>(x, x * 0.7, s), d);
      EXPECT_EQ(pt<Quad>(x, x * 0.7, s), d);
      EXPECT_EQ(pt<Mpfr>(x, x * 0.7, s), d);
    }
}

TEST(Points, NonFiniteGivesNothing) {
  EXPECT_TRUE(pt<double>(std::nan(""), 1, 1).empty());
  EXPECT_TRUE(pt<double>(1, INFINITY, 3).empty());
  EXPECT_TRUE(pt<float>(1e30, 1, 2).empty());
}

}  // namespace
}  // namespace ff::ref
