#include "harness/explore/ties.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ff::explore {
namespace {

using F3 = std::array<float, 3>;

F3 to_float(const Vec3d& v) { return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])}; }

F3 normalize_f(const F3& v) {
  const float inv = 1.0f / std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] * inv, v[1] * inv, v[2] * inv};
}

// The dot product as GL may evaluate it in binary32: left to right, right to left, and as a chain
// of fused multiply-adds in both orders. The expected value 0 is the spec's (§2.14.1 n·ĥ of a normal
// perpendicular to ĥ), and every evaluation order must give it exactly.
void expect_exact_zero(const F3& a, const F3& b, const char* what) {
  const float lr = (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
  const float rl = a[0] * b[0] + (a[1] * b[1] + a[2] * b[2]);
  const float fmaLr = std::fma(a[2], b[2], std::fma(a[1], b[1], a[0] * b[0]));
  const float fmaRl = std::fma(a[0], b[0], std::fma(a[1], b[1], a[2] * b[2]));
  EXPECT_EQ(lr, 0.0f) << what;
  EXPECT_EQ(rl, 0.0f) << what;
  EXPECT_EQ(fmaLr, 0.0f) << what;
  EXPECT_EQ(fmaRl, 0.0f) << what;
}

float dot_f(const F3& a, const F3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

TEST(ExploreTies, HalfVectorTieIsExactInBinary32AndLightsTheChosenFace) {
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    Rng r(seed);
    const Vec3d l = half_tie_light(r);
    const bool toward = seed % 2 == 0;
    const Vec3d n = half_tie_normal(l, toward, r);
    const F3 vp = normalize_f(to_float(l));
    const F3 h = normalize_f({vp[0], vp[1], vp[2] + 1.0f});  // infinite viewer: VP̂_e = (0,0,1)
    expect_exact_zero(to_float(n), h, "n.h");
    // n·VP̂ away from 0, with the sign asked for (a back face lights with −n).
    const float nl = dot_f(to_float(n), vp);
    EXPECT_GE(std::fabs(nl), 0.25f) << "seed " << seed;
    EXPECT_EQ(nl > 0, toward) << "seed " << seed;
  }
}

TEST(ExploreTies, LightTieNormalIsExactForAxesAndDiagonals) {
  const Vec3d lights[] = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}, {-2, 0, 2}};
  for (const Vec3d& l : lights)
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      Rng r(seed);
      const Vec3d n = light_tie_normal(l, r);
      EXPECT_TRUE(n[0] != 0 || n[1] != 0 || n[2] != 0);
      expect_exact_zero(to_float(n), normalize_f(to_float(l)), "n.l");
    }
}

// The light has one nonzero component, on x or y: VP̂ is an axis exactly, and ĥ not one (else n·ĥ = 0
// would force n·VP̂ = 0).
TEST(ExploreTies, HalfTieLightIsAlongXOrY) {
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Rng r(seed);
    const Vec3d l = half_tie_light(r);
    EXPECT_EQ(l[2], 0);
    EXPECT_TRUE((l[0] != 0) != (l[1] != 0));
  }
}

TEST(ExploreTies, SameSeedSameTie) {
  Rng a(99), b(99);
  const Vec3d la = half_tie_light(a), lb = half_tie_light(b);
  EXPECT_EQ(la, lb);
  EXPECT_EQ(half_tie_normal(la, true, a), half_tie_normal(lb, true, b));
}

}  // namespace
}  // namespace ff::explore
