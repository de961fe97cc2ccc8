// The numeric policy ff_strict_fp (CMakeLists.txt) must survive the optimiser. GCC 12.2 at -O2 drops
// the double -> float -> double rounding of two neighbouring struct members when its SLP vectorizer
// packs them (found through harness/case/mesh.cpp: positions that should be binary32 were not, so the
// Debug and RelWithDebInfo builds generated different normals). ff_strict_fp turns the vectorizer
// off for GCC; this test is the canary that fails if a flag change lets the miscompile back.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

struct P3 {
  double x, y, z;
  P3(double a, double b, double c) : x(a), y(b), z(c) {}
};

// The pattern that GCC 12.2 miscompiled: a vector of doubles, each rounded to binary32.
__attribute__((noinline)) void push_rounded(std::vector<P3>& out, const P3& p) {
  out.push_back(P3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)));
}

// A rounding the optimiser cannot remove: the value goes through a float object in memory.
double through_memory(double d) {
  volatile float f = static_cast<float>(d);
  return f;
}

TEST(StrictFp, DoubleToFloatRoundingSurvivesVectorization) {
  volatile double angle = 0.5235987755982988;  // pi/6 in binary64, opaque to constant folding
  std::vector<P3> out;
  push_rounded(out, P3(std::sin(angle), std::cos(angle), 0.3));
  ASSERT_EQ(out.size(), 1u);
  // Expected: the binary32 rounding of each input (IEEE 754 round to nearest, via memory).
  EXPECT_EQ(out[0].x, through_memory(std::sin(angle)));
  EXPECT_EQ(out[0].y, through_memory(std::cos(angle)));
  EXPECT_EQ(out[0].z, through_memory(0.3));
  // Hand check: sin(pi/6) in binary64 is 0.5 - 2^-54, which rounds to 0.5 in binary32.
  EXPECT_EQ(out[0].x, 0.5);
}

}  // namespace
