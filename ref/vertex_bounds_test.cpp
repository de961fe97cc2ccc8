// Tests of the per-vertex error bounds (ref/vertex_bounds.h). Expected values are hand calculations
// from the derivation in docs/error-model.md (each shown beside its assertion, ε = 1e-5), except the
// random-state soundness check, whose reference is the long-double tier of the same machine.
#include "ref/vertex_bounds.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "ref/machine.h"

namespace ff::ref {
namespace {

constexpr double kE = 1e-5;
const float kBlack[4] = {0, 0, 0, 1};
const float kWhite[4] = {1, 1, 1, 1};

// A machine with identity matrices, LIGHT0 diffuse white at `pos`, material diffuse white, every other
// colour black, so the only term is att·spot·(n⊙VP̂).
template <class S>
void diffuse_only(Machine<S>& m, const float pos[4]) {
  m.enable(gl::LIGHTING, true);
  m.enable(gl::LIGHT0, true);
  m.light_model(gl::LIGHT_MODEL_AMBIENT, kBlack);
  for (gl::Enum p : {gl::AMBIENT, gl::SPECULAR}) m.light(gl::LIGHT0, p, kBlack);
  m.light(gl::LIGHT0, gl::DIFFUSE, kWhite);
  m.light(gl::LIGHT0, gl::POSITION, pos);
  for (gl::Enum p : {gl::AMBIENT, gl::SPECULAR, gl::EMISSION}) m.material(gl::FRONT_AND_BACK, p, kBlack);
  m.material(gl::FRONT_AND_BACK, gl::DIFFUSE, kWhite);
}

TEST(VertexBounds, AttenuationWithZeroConstantTermIsBoundedByTheVertexsOwnDistance) {
  // Light at (0,0,4,1), vertex at the origin, n = +z, k = (0, 1, 0): d = 4, att = 1/4, colour 0.25.
  // Hand calculation: relD = 25ε·(|P| 4 + |V| 0)/4 + 5ε = 30ε; dl = 30ε + 4ε = 34ε;
  // relAtt = 8ε + (k1·d / P)·relD = 8ε + 30ε = 38ε; dx = 29ε + 34ε + 5ε = 68ε;
  // colour term = att·dif·(dx + 2ε) + dif·(att·relAtt + 2ε·att) = 0.25·70ε + 0.25·38ε + 0.5ε = 27.5ε.
  // Scene bound = 27.5ε + clip 6ε + ½/255 = 3.35e-4 + 0.00196078 = 0.00229578.
  const float pos[4] = {0, 0, 4, 1}, k0[1] = {0}, k1[1] = {1};
  Machine<double> m(8, 8);
  diffuse_only(m, pos);
  m.light(gl::LIGHT0, gl::CONSTANT_ATTENUATION, k0);
  m.light(gl::LIGHT0, gl::LINEAR_ATTENUATION, k1);
  m.normal(0, 0, 1);
  m.begin(gl::POINTS);
  m.vertex(0, 0, 0, 1);
  m.end();
  EXPECT_NEAR(m.bounds().color, 33.5 * kE + 0.5 / 255, 1e-12);
  EXPECT_TRUE(m.bounds().colorTieDraws.empty());
  // A colour off by 0.01 lies outside that bound.
  EXPECT_LT(m.bounds().color, 0.01);
  const Outputs out = m.finish();
  ASSERT_EQ(out.primitives.size(), 1u);
  EXPECT_NEAR(out.primitives[0].v[0].color[0], 0.25, 1e-15);  // 1/(0 + 1·4)
}

TEST(VertexBounds, AllAttenuationConstantsZeroIsATie) {
  // k = (0,0,0): att = 1/0 (§2.14.1): no bound is claimed, the draw is a tie.
  const float pos[4] = {0, 0, 4, 1}, zero[1] = {0};
  Machine<double> m(8, 8);
  diffuse_only(m, pos);
  m.light(gl::LIGHT0, gl::CONSTANT_ATTENUATION, zero);
  m.normal(0, 0, 1);
  m.begin(gl::POINTS);
  m.vertex(0, 0, 0, 1);
  m.end();
  ASSERT_EQ(m.bounds().colorTieDraws.size(), 1u);
  EXPECT_EQ(m.bounds().colorTieDraws[0], 0);
  EXPECT_NE(m.bounds().derivation.find("att_i = 1/0"), std::string::npos) << m.bounds().derivation;
}

TEST(VertexBounds, SpotConeEdgeIsExactOnItAndATieNearIt) {
  // Directional light along +z (P = (0,0,1,0)), spot direction (0,0,-1)... P̂V·ŝ = −VP̂·ŝ = 1 on axis.
  // Cutoff 90: cos = 0. Spot direction (1,0,0) puts the vertex exactly on the edge (P̂V·ŝ = 0): decided
  // exactly, no tie. Direction (1,0,1e-6)/|.| puts it 1e-6 outside, within dt of the edge: a tie
  // (exponent 0: the factor jumps 1 -> 0). Direction (1,0,-0.5): P̂V·ŝ = 0.447, well inside: lit, no tie.
  const float pos[4] = {0, 0, 1, 0}, cut[1] = {90};
  struct Row {
    float dir[3];
    bool tie;
  };
  for (const Row& r : {Row{{1, 0, 0}, false}, Row{{1, 0, 1e-6f}, true}, Row{{1, 0, -0.5f}, false}}) {
    Machine<double> m(8, 8);
    diffuse_only(m, pos);
    m.light(gl::LIGHT0, gl::SPOT_CUTOFF, cut);
    m.light(gl::LIGHT0, gl::SPOT_DIRECTION, r.dir);
    m.normal(0, 0, 1);
    m.begin(gl::POINTS);
    m.vertex(0, 0, 0, 1);
    m.end();
    EXPECT_EQ(!m.bounds().colorTieDraws.empty(), r.tie) << r.dir[2];
  }
}

TEST(VertexBounds, PowChangeFollowsTheDerivativeAndIsUnboundedBelowExponentOne) {
  // x^128 at x = 1 known to ±1e-4: 128·1^127·1e-4 = 0.0128. At x = 0.5: 128·0.5001^127·1e-4 ≈ 7.9e-37.
  EXPECT_NEAR(vbound::pow_change(1.0, 1e-4, 128), 0.0128, 1e-15);
  EXPECT_NEAR(vbound::pow_change(0.5, 1e-4, 128), 128 * std::pow(0.5001, 127) * 1e-4, 1e-45);
  // x^0.5 at x = 1e-5 ± 1e-4: the interval reaches 0, where 0.5·x^-0.5 is unbounded.
  EXPECT_TRUE(std::isinf(vbound::pow_change(1e-5, 1e-4, 0.5)));
  // x^0.5 at x = 0.25 ± 0.01: 0.5·0.24^-0.5·0.01 = 0.0102062.
  EXPECT_NEAR(vbound::pow_change(0.25, 0.01, 0.5), 0.5 / std::sqrt(0.24) * 0.01, 1e-15);
  EXPECT_EQ(vbound::pow_change(0.3, 0.01, 0), 0.0);  // x^0 = 1 (0^0 = 1, §2.1.1): constant
}

TEST(VertexBounds, WindowBoundOfAnOrthographicVertex) {
  // clip (0.5, 0.5, 0, 1) with products' magnitudes (0.5, 0.5, 0, 1), viewport 32x32 at 0, depth [0,1]:
  // ndc error x = (48ε·0.5 + 0.5·48ε)/1 + ε·0.5 = 48.5ε; window x: 16·48.5ε + 2ε·(16·0.5 + 16) = 824ε,
  // + 1/256 px snap = 0.0121463. z: ndc error 0, window 2ε·(0 + 0.5) + 2^-24 = 1.00596e-5.
  const double clip[4] = {0.5, 0.5, 0, 1}, mag[4] = {0.5, 0.5, 0, 1};
  const WindowBound b = vertex_window_bound(clip, mag, 0, 0, 32, 32, 0, 1, 8);
  EXPECT_NEAR(b.position, 824 * kE + 1.0 / 256, 1e-15);
  EXPECT_NEAR(b.depth, 1e-5 + std::ldexp(1.0, -24), 1e-18);
}

TEST(VertexBounds, SpecularGateNearZeroIsATie) {
  // Light direction almost in the surface: n·VP̂ = 1e-7 > 0 (within dx ≈ 62ε of 0), local viewer
  // off, specular white with shininess 1: f_i may be 0 or 1 in GL, and n⊙ĥ ≈ 0.707 makes the jump
  // 0.707: a tie. With n·VP̂ = 0.5 the same light is not a tie.
  for (double nz : {1e-7, 0.5}) {
    Machine<double> m(8, 8);
    const float pos[4] = {1, 0, float(nz), 0}, one[1] = {1};
    diffuse_only(m, pos);
    m.light(gl::LIGHT0, gl::SPECULAR, kWhite);
    m.material(gl::FRONT_AND_BACK, gl::SPECULAR, kWhite);
    m.material(gl::FRONT_AND_BACK, gl::SHININESS, one);
    m.normal(0, 0, 1);
    m.begin(gl::POINTS);
    m.vertex(0, 0, 0, 1);
    m.end();
    EXPECT_EQ(!m.bounds().colorTieDraws.empty(), nz < 1e-3) << nz;
  }
}

// One random in-range lighting state (§2.1.1 ranges; the catalogue's kind of values): up to 3 lights,
// positional or directional, attenuation in [0, 2] with k0 = 0 a quarter of the time, spot cutoffs
// in [5, 90] or 180, exponents and shininess in [0, 128], colours in [0, 1], an orthographic or
// perspective view, a vertex inside the view volume. Played on machine `m`; returns nothing.
template <class S>
void random_state(Machine<S>& m, std::mt19937_64& rng, int size) {
  std::uniform_real_distribution<float> u01(0, 1), u11(-1, 1), u128(0, 128), uk(0, 2), ucut(5, 90);
  auto colour = [&] {
    const float r = u01(rng), g = u01(rng), b = u01(rng);
    return std::array<float, 4>{r, g, b, 1};
  };
  m.viewport(0, 0, size, size);
  m.matrix_mode(gl::PROJECTION);
  const bool persp = rng() & 1;
  const float ortho[6] = {-1, 1, -1, 1, -10, 10}, frus[6] = {-0.5f, 0.5f, -0.5f, 0.5f, 1, 10};
  if (persp)
    m.frustum(frus);
  else
    m.ortho(ortho);
  m.matrix_mode(gl::MODELVIEW);
  if (persp) m.translate(0, 0, -3);
  m.rotate(360 * u01(rng), u11(rng), u11(rng), u11(rng) + 1.5f);
  m.enable(gl::LIGHTING, true);
  if (rng() & 1) m.enable(gl::NORMALIZE, true);
  const float lm[4] = {0.2f * u01(rng), 0.2f * u01(rng), 0.2f * u01(rng), 1};
  m.light_model(gl::LIGHT_MODEL_AMBIENT, lm);
  const float local[1] = {float(rng() & 1)};
  m.light_model(gl::LIGHT_MODEL_LOCAL_VIEWER, local);
  const int lights = 1 + int(rng() % 3);
  for (int i = 0; i < lights; ++i) {
    const gl::Enum L = gl::LIGHT0 + i;
    m.enable(L, true);
    for (gl::Enum p : {gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR}) {
      auto c = colour();
      if (p == gl::AMBIENT)
        for (int k = 0; k < 3; ++k) c[k] *= 0.3f;
      m.light(L, p, c.data());
    }
    const float pos[4] = {3 * u11(rng), 3 * u11(rng), 3 * u11(rng), float(rng() & 1)};
    m.light(L, gl::POSITION, pos);
    const float k[3] = {(rng() % 4) ? uk(rng) : 0.0f, uk(rng), (rng() & 1) ? uk(rng) : 0.0f};
    const float k0[1] = {k[0] == 0 && k[1] == 0 && k[2] == 0 ? 1.0f : k[0]}, k1[1] = {k[1]}, k2[1] = {k[2]};
    m.light(L, gl::CONSTANT_ATTENUATION, k0);
    m.light(L, gl::LINEAR_ATTENUATION, k1);
    m.light(L, gl::QUADRATIC_ATTENUATION, k2);
    if (rng() & 1) {
      const float cut[1] = {ucut(rng)}, ex[1] = {u128(rng)}, dir[3] = {u11(rng), u11(rng), u11(rng)};
      m.light(L, gl::SPOT_CUTOFF, cut);
      m.light(L, gl::SPOT_EXPONENT, ex);
      m.light(L, gl::SPOT_DIRECTION, dir);
    }
  }
  for (gl::Enum p : {gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION}) {
    auto c = colour();
    if (p == gl::EMISSION)
      for (int k = 0; k < 3; ++k) c[k] *= 0.2f;
    m.material(gl::FRONT_AND_BACK, p, c.data());
  }
  const float shin[1] = {u128(rng)};
  m.material(gl::FRONT_AND_BACK, gl::SHININESS, shin);
  const float n[3] = {u11(rng), u11(rng), u11(rng)};
  m.normal(n[0], n[1], n[2] + 0.01f);
  m.begin(gl::POINTS);
  m.vertex(0.6f * u11(rng), 0.6f * u11(rng), 0.6f * u11(rng), 1);
  m.end();
}

TEST(VertexBounds, TenThousandRandomStatesAreSoundAndSmall) {
  // Soundness: the float tier's vertex colour and window position lie within the float tier's bound
  // (tier_bounds with 4·2^-23 per operation) of the long-double tier on the same inputs, for every
  // vertex that is not a tie. The largest bounds are printed (docs/error-model.md §4 quotes them).
  constexpr int kStates = 10000;
  std::mt19937_64 seedA(2026), seedB(2026);
  double maxColor = 0, maxPos = 0, maxDepth = 0;
  int ties = 0, clipped = 0;
  for (int t = 0; t < kStates; ++t) {
    const int size = 32 << (t % 4);
    Machine<float> mf(size, size);
    Machine<long double> ml(size, size);
    random_state(mf, seedA, size);
    random_state(ml, seedB, size);
    const ErrorBounds gl = ml.bounds();
    if (!gl.colorTieDraws.empty()) {
      ++ties;
      continue;
    }
    maxColor = std::max(maxColor, gl.color);
    maxPos = std::max(maxPos, gl.position);
    maxDepth = std::max(maxDepth, gl.depth);
    const ErrorBounds fb = tier_bounds(gl, kTierEpsMultiple * 0x1p-23, 8);
    const Outputs of = mf.finish(), ol = ml.finish();
    if (ol.primitives.empty()) {
      ++clipped;
      continue;
    }
    ASSERT_EQ(of.primitives.size(), 1u) << "state " << t;
    const OutVertex &a = of.primitives[0].v[0], &b = ol.primitives[0].v[0];
    for (int c = 0; c < 3; ++c)
      ASSERT_LE(std::fabs(a.color[c] - b.color[c]), fb.color) << "state " << t << " channel " << c;
    ASSERT_LE(std::fabs(a.x - b.x), fb.position) << "state " << t;
    ASSERT_LE(std::fabs(a.y - b.y), fb.position) << "state " << t;
    ASSERT_LE(std::fabs(a.z - b.z), fb.depth) << "state " << t;
  }
  std::printf(
      "[ random states ] %d states (seed 2026): %d ties, %d clipped; largest colour bound %.6g (%.3g/255), "
      "largest position bound %.6g px, largest depth bound %.6g\n",
      kStates, ties, clipped, maxColor, maxColor * 255, maxPos, maxDepth);
  EXPECT_LT(ties, kStates / 10);  // ties are the exception: edges and gates within ~1e-4
}

}  // namespace
}  // namespace ff::ref
