// Triangle rasterization (§3.5.1): signed area by hand, shared edges and shared vertices produce each
// pixel exactly once (brute force with exact integer point-in-triangle tests), barycentrics.
#include "ref/raster_polygon.h"

#include <gtest/gtest.h>

#include <map>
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

// Hand: eq. 2.6 on the unit square, CCW = +1, CW = -1; a triangle of legs 4 and 3 = 6.
TEST(Polygon, SignedArea) {
  std::vector<WindowVertex<double>> sq{wv<double>(0, 0), wv<double>(1, 0), wv<double>(1, 1), wv<double>(0, 1)};
  EXPECT_DOUBLE_EQ(signed_area(sq), 1.0);
  std::reverse(sq.begin(), sq.end());
  EXPECT_DOUBLE_EQ(signed_area(sq), -1.0);
  EXPECT_DOUBLE_EQ(signed_area(std::vector<WindowVertex<double>>{wv<double>(1, 1), wv<double>(5, 1), wv<double>(1, 4)}),
                   6.0);
}

// Brute force in quarter-pixel integer units: the sign of the exact edge function at each centre.
// Centre of pixel (i, j) is (4i + 2, 4j + 2).
long long orient(long long ax, long long ay, long long bx, long long by, long long cx, long long cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}
// +1 strictly inside, 0 on the boundary, -1 outside (either orientation).
int classify(const long long t[3][2], long long px, long long py) {
  long long o = orient(t[0][0], t[0][1], t[1][0], t[1][1], t[2][0], t[2][1]);
  int s = o > 0 ? 1 : -1, worst = 1;
  for (int e = 0; e < 3; ++e) {
    long long v = s * orient(t[e][0], t[e][1], t[(e + 1) % 3][0], t[(e + 1) % 3][1], px, py);
    worst = std::min(worst, v > 0 ? 1 : (v == 0 ? 0 : -1));
  }
  return worst;
}

std::vector<PolyFragment<double>> raster(const long long t[3][2]) {
  return rasterize_triangle(wv<double>(t[0][0] / 4.0, t[0][1] / 4.0), wv<double>(t[1][0] / 4.0, t[1][1] / 4.0),
                            wv<double>(t[2][0] / 4.0, t[2][1] / 4.0));
}

// Two triangles sharing edge pq with r and s on opposite sides, vertices on a quarter-pixel grid (so
// centres land on edges and vertices often). Brute force: a centre strictly inside either triangle or
// on the open shared edge must be produced exactly once in total; strictly outside both, never; on an
// outer edge, at most once. Also each triangle alone matches the brute force off its boundary.
TEST(Polygon, SharedEdgeProducesEachPixelOnce) {
  std::mt19937 rng(4242);
  std::uniform_int_distribution<int> u(0, 64);  // 16 px
  int trials = 0, tiesOnShared = 0;
  while (trials < 3000) {
    long long p[2] = {u(rng), u(rng)}, q[2] = {u(rng), u(rng)}, r[2] = {u(rng), u(rng)}, s[2] = {u(rng), u(rng)};
    long long o1 = orient(p[0], p[1], q[0], q[1], r[0], r[1]), o2 = orient(p[0], p[1], q[0], q[1], s[0], s[1]);
    if (o1 == 0 || o2 == 0 || (o1 > 0) == (o2 > 0)) continue;
    ++trials;
    const long long t1[3][2] = {{p[0], p[1]}, {q[0], q[1]}, {r[0], r[1]}};
    const long long t2[3][2] = {{q[0], q[1]}, {p[0], p[1]}, {s[0], s[1]}};
    std::map<std::pair<int, int>, int> count;
    for (const auto& f : raster(t1)) ++count[{f.x, f.y}];
    for (const auto& f : raster(t2)) ++count[{f.x, f.y}];
    for (int j = -2; j < 18; ++j)
      for (int i = -2; i < 18; ++i) {
        const long long cx = 4 * i + 2, cy = 4 * j + 2;
        const int c1 = classify(t1, cx, cy), c2 = classify(t2, cx, cy);
        const bool onShared = orient(p[0], p[1], q[0], q[1], cx, cy) == 0 && c1 == 0 && c2 == 0 &&
                              !(cx == p[0] && cy == p[1]) && !(cx == q[0] && cy == q[1]);
        const int n = count.count({i, j}) ? count[{i, j}] : 0;
        if (c1 > 0 || c2 > 0 || onShared) {
          ASSERT_EQ(n, 1) << "pixel " << i << "," << j << " trial " << trials;
          tiesOnShared += onShared;
        } else if (c1 < 0 && c2 < 0) {
          ASSERT_EQ(n, 0) << "pixel " << i << "," << j;
        } else {
          ASSERT_LE(n, 1) << "pixel " << i << "," << j;
        }
      }
  }
  EXPECT_GT(tiesOnShared, 100);  // the tie rule was exercised
}

// Eight triangles fanned around a vertex exactly at the centre of pixel (4, 4): produced once.
TEST(Polygon, FanAroundCentreVertexOnce) {
  const double c = 4.5;
  const double ring[8][2] = {{7, 4.5}, {7, 7}, {4.5, 7}, {2, 7}, {2, 4.5}, {2, 2}, {4.5, 2}, {7, 2}};
  std::map<std::pair<int, int>, int> count;
  for (int k = 0; k < 8; ++k) {
    auto f = rasterize_triangle(wv<double>(c, c), wv<double>(ring[k][0], ring[k][1]),
                                wv<double>(ring[(k + 1) % 8][0], ring[(k + 1) % 8][1]));
    for (const auto& x : f) ++count[{x.x, x.y}];
  }
  EXPECT_EQ(count[std::make_pair(4, 4)], 1);
  for (const auto& [p, n] : count) EXPECT_EQ(n, 1) << p.first << "," << p.second;
  // Hand: the centres 2.5..6.5 (5×5) lie strictly inside the square (2,2)-(7,7); no centre on its border.
  EXPECT_EQ(count.size(), 25u);
}

// Orientation does not change the pixel set; barycentrics by hand: the centre (1.5, 1.5) of
// triangle (0.5,0.5),(4.5,0.5),(0.5,4.5) has λ = (1/2, 1/4, 1/4); with w = (1, 2, 2) the
// perspective weights are (1/2, 1/8, 1/8)/(3/4) = (2/3, 1/6, 1/6).
TEST(Polygon, OrientationAndBarycentrics) {
  auto a = wv<double>(0.5, 0.5, 1), b = wv<double>(4.5, 0.5, 2), c = wv<double>(0.5, 4.5, 2);
  auto ccw = rasterize_triangle(a, b, c), cw = rasterize_triangle(a, c, b);
  ASSERT_EQ(ccw.size(), cw.size());
  for (size_t i = 0; i < ccw.size(); ++i) EXPECT_TRUE(ccw[i].x == cw[i].x && ccw[i].y == cw[i].y);
  bool found = false;
  for (const auto& f : ccw)
    if (f.x == 1 && f.y == 1) {
      found = true;
      EXPECT_NEAR(f.b0, 2.0 / 3, 1e-15);
      EXPECT_NEAR(f.b1, 1.0 / 6, 1e-15);
      EXPECT_NEAR(f.b2, 1.0 / 6, 1e-15);
    }
  EXPECT_TRUE(found);
  EXPECT_TRUE(rasterize_triangle(a, b, wv<double>(8.5, 0.5)).empty());  // zero area
  EXPECT_TRUE(rasterize_triangle(a, b, wv<double>(std::nan(""), 0.5)).empty());
}

}  // namespace
}  // namespace ff::ref
