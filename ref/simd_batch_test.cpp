// The SIMD batch tier (ref/simd_batch.h) on every instruction set this CPU has: its pow against MPFR
// within the bound of docs/error-model.md §7, hand-calculated colours and window coordinates, clip
// codes, agreement with the double tier's kernel, thread-count independence and the NaN clamp.
#include "ref/simd_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "ref/lighting.h"
#include "ref/simd_machine.h"

namespace ff::ref::simd {
namespace {

std::vector<std::string> isas() {
  std::vector<std::string> v;
  for (const char* i : {"avx512", "avx2", "sse2"})
    if (force_isa(i)) v.push_back(i);
  force_isa("");
  return v;
}

class EachIsa : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { ASSERT_TRUE(force_isa(GetParam())); }
  void TearDown() override { force_isa(""); }
};

// docs/error-model.md §7, the batch's x^y for x in [0, 1]. A non-integer y: 2^(y·log2 x), within
// (1/e)·1.5·2^-23 + 2^-23 < 1.56·2^-23 absolute. An integer y in [1, 128]: binary powering, within
// (y−1)·2^-24 relative to first order (the 1.0001 covers the second), plus y·2^-149 where it underflows.
// Expected values: MPFR (ref/scalar.h's oracle type), correctly rounded.
TEST_P(EachIsa, PowWithinItsBoundAgainstMpfr) {
  std::vector<float> x;
  for (int i = 0; i <= 20000; ++i) x.push_back(float(i) / 20000.0f);
  for (float t : {0.999999f, 0.99999994f, 1e-20f, 1e-38f, 0.5f, 0.70710677f, 0.9f}) x.push_back(t);
  for (float y : {0.5f, 2.5f, 12.75f, 127.5f, 1.0f, 2.0f, 8.0f, 24.0f, 40.0f, 127.0f, 128.0f}) {
    const bool integer = float(int(y)) == y;
    const std::vector<float> got = pow(x, y);
    double worstOver = -1;  // the largest error less its bound: must stay ≤ 0
    for (size_t i = 0; i < x.size(); ++i) {
      const Mpfr want = x[i] == 0.0f ? Mpfr(0) : Traits<Mpfr>::pow(Mpfr(x[i]), Mpfr(y));
      const double w = want.convert_to<double>(), err = std::fabs(double(got[i]) - w);
      const double bound = integer ? (y - 1) * std::ldexp(1.0, -24) * 1.0001 * w + y * std::ldexp(1.0, -149)
                                   : 1.56 * std::ldexp(1.0, -23);
      worstOver = std::max(worstOver, err - bound);
    }
    EXPECT_LE(worstOver, 0.0) << GetParam() << " y=" << y;
  }
}

// Binary powering is exact where every product is: 0.5^y = 2^-y for integer y (hand calculation).
TEST_P(EachIsa, IntegerPowIsExactOnPowersOfTwo) {
  for (float y : {1.0f, 3.0f, 8.0f, 40.0f, 100.0f, 128.0f}) {
    const std::vector<float> got = pow(std::vector<float>{0.5f, 1.0f, 0.0f, 0.25f}, y);
    EXPECT_EQ(got[0], std::ldexp(1.0f, -int(y))) << y;
    EXPECT_EQ(got[1], 1.0f) << y;
    EXPECT_EQ(got[2], 0.0f) << y;
    EXPECT_EQ(got[3], y * 2 <= 149 ? std::ldexp(1.0f, -2 * int(y)) : 0.0f) << y;
  }
}

BatchState one_light_state(float nx = 0, float ny = 0, float nz = 1) {
  LightingState<float> ls;
  ls.enabled = true;
  ls.lights[0].enabled = true;
  ls.lights[0].position = Vec4<float>(nx, ny, nz, 0);  // directional, from +z
  return make_state(ls, derive_features(ls), Transform<float>{}, Mat4<float>(1.0f), ViewportBox{0, 0, 64, 64},
                    DepthRangeS<float>{});
}

void put(BatchIO& io, size_t i, float x, float y, float z, float nx = 0, float ny = 0, float nz = 1) {
  const float v[] = {x, y, z, 1, nx, ny, nz};
  for (int c = 0; c < 7; ++c) io.in_plane(c)[i] = v[c];
}

TEST_P(EachIsa, HandCalculatedColourWindowAndClipCode) {
  BatchIO io;
  io.resize(3);
  put(io, 0, 0.5f, -0.5f, 0);     // inside
  put(io, 1, 2.0f, 0, 0);         // x > w: outside the right plane
  put(io, 2, 0, 0, 0, 0, 0, -1);  // normal away from the light
  run(one_light_state(), io, 1);
  // Hand calculation (§2.14.1, LIGHT0 defaults: diffuse 1, ambient 0): a_cm·a_cs + n⊙VP̂·d_cm·d_cli
  // = 0.2f·0.2f + 1·0.8f; away from the light, only 0.2f·0.2f. Alpha = d_cm alpha = 1.
  const double lit = double(0.2f) * double(0.2f) + double(0.8f), dark = double(0.2f) * double(0.2f);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(io.out_plane(kFrontR + c)[0], lit, 1e-6);
    EXPECT_NEAR(io.out_plane(kFrontR + c)[2], dark, 1e-6);
  }
  EXPECT_EQ(io.out_plane(kFrontA)[0], 1.0f);
  // §2.11.1 with identity matrices and a 64×64 viewport: x_w = 32·x + 32, y_w = 32·y + 32 (exact).
  EXPECT_EQ(io.out_plane(kWinX)[0], 48.0f);
  EXPECT_EQ(io.out_plane(kWinY)[0], 16.0f);
  EXPECT_EQ(io.code[0], 0);
  EXPECT_EQ(io.code[1], 2);  // only x ≤ w fails
}

// Against the double tier's all-terms kernel on a spot-lit, attenuated, specular, two-sided state:
// within the float tier's budget (4·2^-23 per operation; 1e-5 is far above what the terms sum to).
TEST_P(EachIsa, AgreesWithTheDoubleTierKernel) {
  LightingState<float> ls;
  LightingState<double> ld;
  auto set = [](auto& s) {
    using S = std::decay_t<decltype(s.lights[0].constantAtt)>;
    s.enabled = true;
    s.normalize = true;
    s.model.twoSide = true;
    for (int i = 0; i < 3; ++i) {
      auto& l = s.lights[i];
      l.enabled = true;
      l.position = Vec4<S>(S(-0.5f + 0.4f * float(i)), S(0.3f), S(1.5f), S(1));
      l.spotDirection = Vec3<S>(S(0.1f), S(-0.1f), S(-1));
      l.spotCutoff = S(50);
      l.spotExponent = S(8);
      l.linearAtt = S(0.05f);
      l.quadraticAtt = S(0.02f);
      l.diffuse = l.specular = Vec4<S>(S(0.3f), S(0.3f), S(0.3f), S(1));
    }
    for (auto& m : s.material) {
      m.specular = Vec4<S>(S(0.9f), S(0.9f), S(0.9f), S(1));
      m.shininess = S(40);
    }
  };
  set(ls);
  set(ld);
  const BatchState st = make_state(ls, derive_features(ls), Transform<float>{}, Mat4<float>(1.0f),
                                   ViewportBox{0, 0, 64, 64}, DepthRangeS<float>{});
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  const size_t n = 1000;
  BatchIO io;
  io.resize(n);
  std::vector<LightingInput<double>> in(n);
  for (size_t i = 0; i < n; ++i) {
    const float p[3] = {u(rng), u(rng), -0.5f * (u(rng) + 1)}, q[3] = {0.5f * u(rng), 0.5f * u(rng), 1};
    put(io, i, p[0], p[1], p[2], q[0], q[1], q[2]);
    in[i].eyePos = Vec3<double>(p[0], p[1], p[2]);
    in[i].normal = normalize(Vec3<double>(q[0], q[1], q[2]));
    in[i].material[0] = &ld.material[0];
    in[i].material[1] = &ld.material[1];
  }
  run(st, io, 1);
  const auto k = generic_kernel<double>(derive_features(ld).kernel_key());
  double worst = 0;
  for (size_t i = 0; i < n; ++i) {
    const LitColors<double> c = k(ld, in[i], {});
    for (int f = 0; f < 2; ++f)
      for (int ch = 0; ch < 3; ++ch) {
        const double want = std::clamp(c.primary[f][ch], 0.0, 1.0);
        worst = std::max(worst, std::fabs(double(io.out_plane((f ? kBackR : kFrontR) + ch)[i]) - want));
      }
  }
  EXPECT_LE(worst, 1e-5) << GetParam();
  EXPECT_GT(worst, 0.0) << "not bit-identical to double: the comparison is live";
}

TEST_P(EachIsa, ThreadCountDoesNotChangeResults) {
  const size_t n = kThreadMinVertices + 1000;
  BatchIO a, b;
  a.resize(n);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-1, 1);
  for (size_t i = 0; i < n; ++i) put(a, i, u(rng), u(rng), u(rng), u(rng), u(rng), 1);
  b = a;
  run(one_light_state(0.3f, 0.2f, 1), a, 1);
  run(one_light_state(0.3f, 0.2f, 1), b, 2);
  // Bitwise (the padding lanes hold w = 0, so NaN, which == would call unequal).
  ASSERT_EQ(a.out.size(), b.out.size());
  EXPECT_EQ(std::memcmp(a.out.data(), b.out.data(), a.out.size() * sizeof(float)), 0);
  EXPECT_EQ(a.code, b.code);
}

// k0 = k1 = k2 = 0: att = 1/0 = ∞ and ∞·0 = NaN in a zero term; the spec leaves the colour undefined,
// and this tier (which plays an implementation) clamps NaN to 0 (ref/simd_kernel_impl.h clamp01).
TEST_P(EachIsa, UndefinedNaNColourClampsToZero) {
  LightingState<float> ls;
  ls.enabled = true;
  ls.lights[0].enabled = true;
  ls.lights[0].position = Vec4<float>(0, 0, 1, 1);
  ls.lights[0].constantAtt = 0;
  ls.lights[0].diffuse = Vec4<float>(0, 0, 0, 1);
  ls.model.ambient = Vec4<float>(0, 0, 0, 1);
  BatchIO io;
  io.resize(1);
  put(io, 0, 0, 0, 0);
  run(make_state(ls, derive_features(ls), Transform<float>{}, Mat4<float>(1.0f), ViewportBox{0, 0, 64, 64},
                 DepthRangeS<float>{}),
      io, 1);
  EXPECT_EQ(io.out_plane(kFrontR)[0], 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Isas, EachIsa, ::testing::ValuesIn(isas()), [](const auto& i) { return i.param; });

}  // namespace
}  // namespace ff::ref::simd
