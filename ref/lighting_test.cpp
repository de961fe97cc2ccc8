// Unit tests of the §2.14.1 lighting equation, term by term. Expected values are hand calculations
// (shown beside each) on the float inputs GL stores; the float tier is checked to 1e-6 and the
// double tier to 1e-12 against them.
#include "ref/lighting.h"

#include <bit>
#include <random>

#include <gtest/gtest.h>

#include "ref/vertex_stage.h"

namespace ff::ref {
namespace {

template <class S>
struct Scene1 {
  LightingState<S> st;
  LightingInput<S> in;
  Scene1() {
    st.enabled = true;
    st.lights[0].enabled = true;
    in.eyePos = Vec3<S>(S(0), S(0), S(0));
    in.normal = Vec3<S>(S(0), S(0), S(1));
    in.material[0] = &st.material[0];
    in.material[1] = &st.material[1];
  }
  LitColors<S> run(LightingOptions opt = {}) {
    return generic_kernel<S>(derive_features(st).kernel_key())(st, in, opt);
  }
  LitColors<S> run_specialised(LightingOptions opt = {}) {
    return specialised_kernel<S>(derive_features(st).kernel_key())(st, in, opt);
  }
};

constexpr double kA = double(0.2f) * double(0.2f);  // a_cm·a_cs with GL's initial 0.2 (as float): 0.04 + O(1e-8)

double d(float v) { return v; }
template <class S>
double x(const Vec4<S>& c) {
  return Traits<S>::to_double(c.x);
}
template <class S>
double z(const Vec4<S>& c) {
  return Traits<S>::to_double(c.z);
}

TEST(Lighting, InitialStateGivesAmbientPlusDiffuse) {
  // LIGHT0 defaults: directional (0,0,1,0), diffuse/specular white; material ambient 0.2, diffuse 0.8.
  // c = a_cm·a_cs + n⊙VP·d_cm·d_cli = 0.04 + 1·0.8 = 0.84; alpha = d_cm alpha = 1 (hand calc).
  Scene1<double> s;
  auto c = s.run().primary[0];
  EXPECT_NEAR(x(c), kA + d(0.8f), 1e-12);
  EXPECT_EQ(Traits<double>::to_double(c.w), 1.0);
  Scene1<float> f;
  EXPECT_NEAR(x(f.run().primary[0]), 0.84, 1e-6);
}

TEST(Lighting, NDotLExactlyZeroGivesNoSpecularEvenAtShininessZero) {
  // Light along +x, normal +z: n·VP = 0, so diffuse = 0 and f_i = 0, hence no specular although
  // (n⊙h)^0 = 1 (spec §2.14.1). Expected: only the global ambient 0.04 (hand calc).
  Scene1<double> s;
  s.st.lights[0].position = Vec4<double>(1, 0, 0, 0);
  s.st.material[0].specular = Vec4<double>(1, 1, 1, 1);
  EXPECT_NEAR(x(s.run().primary[0]), kA, 1e-12);
  // The mutant without f_i adds the full specular 1: the test above would catch it.
  EXPECT_NEAR(x(s.run({HalfVector::Spec, Mutant::SpecularWithoutFi}).primary[0]), kA + 1.0, 1e-12);
}

template <class S>
void spot_edge_case(Scene1<S>& s) {
  // Positional light at the eye, spot along +x with a 90° cutoff, exponent 0; vertex at (0,1,0) lies
  // exactly on the cone edge: P̂V·ŝ = 0 >= cos 90° = 0, so spot = 0^0 = 1 (§2.14.1, §2.1.1).
  LightState<S>& l = s.st.lights[0];
  l.position = Vec4<S>(S(0), S(0), S(0), S(1));
  l.spotDirection = Vec3<S>(S(1), S(0), S(0));
  l.spotCutoff = S(90);
  l.ambient = Vec4<S>(S(1), S(1), S(1), S(1));
  l.diffuse = l.specular = Vec4<S>(S(0), S(0), S(0), S(1));
  s.st.model.ambient = Vec4<S>(S(0), S(0), S(0), S(1));
  s.st.material[0].ambient = Vec4<S>(S(1), S(1), S(1), S(1));
  s.in.eyePos = Vec3<S>(S(0), S(1), S(0));
}

TEST(Lighting, VertexExactlyOnSpotConeEdgeIsLit) {
  Scene1<float> f;
  spot_edge_case(f);
  EXPECT_EQ(x(f.run().primary[0]), 1.0);  // exact in float: cos_deg(90) = 0 and the dot is exactly 0
  Scene1<double> s;
  spot_edge_case(s);
  EXPECT_EQ(x(s.run().primary[0]), 1.0);
  EXPECT_EQ(x(s.run({HalfVector::Spec, Mutant::SpotStrictEdge}).primary[0]), 0.0);  // '>' would leave it dark
}

TEST(Lighting, SpotExponentAndCutoff) {
  // Vertex at (1,1,0), light at the origin, ŝ = +x: P̂V·ŝ = 1/√2. Cutoff 60 (cos = 0.5): inside.
  // exponent 0 -> spot 1; exponent 2 -> (1/√2)^2 = 0.5. Cutoff 30 (cos 0.866): outside -> 0 (hand calc).
  Scene1<double> s;
  spot_edge_case(s);
  s.in.eyePos = Vec3<double>(1, 1, 0);
  s.st.lights[0].spotCutoff = 60;
  EXPECT_NEAR(x(s.run().primary[0]), 1.0, 1e-12);
  s.st.lights[0].spotExponent = 2;
  EXPECT_NEAR(x(s.run().primary[0]), 0.5, 1e-12);
  s.st.lights[0].spotCutoff = 30;
  EXPECT_EQ(x(s.run().primary[0]), 0.0);
}

TEST(Lighting, SpotAppliesToDirectionalLights) {
  // Directional light (0,0,1,0): P̂V = (0,0,-1). ŝ = (0,-1,-1)/√2 gives P̂V·ŝ = 1/√2; cutoff 60,
  // exponent 2 -> spot 0.5; colour = 0.04 + 0.5·0.8 = 0.44 (hand calc; piglit infinite-spot-light).
  Scene1<double> s;
  s.st.lights[0].spotDirection = Vec3<double>(0, -1, -1);
  s.st.lights[0].spotCutoff = 60;
  s.st.lights[0].spotExponent = 2;
  EXPECT_NEAR(x(s.run().primary[0]), kA + 0.5 * d(0.8f), 1e-12);
  s.st.lights[0].spotCutoff = 30;  // outside the cone: only the global ambient remains
  EXPECT_NEAR(x(s.run().primary[0]), kA, 1e-12);
}

TEST(Lighting, AttenuationOnlyForPositionalLights) {
  // Light at (0,0,2,1), vertex at the origin, n = +z: d = 2, k = (1, 0.5, 0.25) -> att = 1/(1+1+1) = 1/3.
  // colour = 0.04 + 0.8/3 (hand calc). A directional light with the same k is not attenuated: 0.84.
  Scene1<double> s;
  LightState<double>& l = s.st.lights[0];
  l.position = Vec4<double>(0, 0, 2, 1);
  l.linearAtt = 0.5;
  l.quadraticAtt = 0.25;
  EXPECT_NEAR(x(s.run().primary[0]), kA + d(0.8f) / 3, 1e-12);
  l.position = Vec4<double>(0, 0, 2, 0);
  EXPECT_NEAR(x(s.run().primary[0]), kA + d(0.8f), 1e-12);
  EXPECT_NEAR(x(s.run({HalfVector::Spec, Mutant::AttenuateDirectional}).primary[0]), kA + d(0.8f) / 3, 1e-12);
}

TEST(Lighting, ShininessZeroAndHalfVector) {
  // Light direction (1,0,1,0): VP̂ = (1,0,1)/√2; infinite viewer VP̂_e = (0,0,1); ĥ is the half angle,
  // n·ĥ = cos 22.5° = 0.9238795. Material specular 0.5.
  //   shininess 0: f·(n·ĥ)^0 = 1 -> spec 0.5; shininess 4: 0.5·cos^4(22.5°) = 0.5·0.7285534 = 0.3642767.
  //   slide (l+v)/2: n·h = cos²(22.5°) = 0.8535534, ^4 = ((1+√½)/2)^4 = 0.5307900 -> 0.2653950 (hand calc).
  Scene1<double> s;
  s.st.lights[0].position = Vec4<double>(1, 0, 1, 0);
  s.st.material[0].specular = Vec4<double>(0.5, 0.5, 0.5, 1);
  const double base = kA + d(0.8f) / std::sqrt(2.0);
  EXPECT_NEAR(x(s.run().primary[0]), base + 0.5, 1e-12);
  s.st.material[0].shininess = 4;
  EXPECT_NEAR(x(s.run().primary[0]), base + 0.5 * 0.72855339059327373, 1e-12);
  EXPECT_NEAR(x(s.run({HalfVector::SlideAverage, Mutant::None}).primary[0]), base + 0.5 * 0.53079004294495520, 1e-12);
}

TEST(Lighting, LocalVersusInfiniteViewer) {
  // Vertex V = (1,0,-1), n = +z, light at (1,0,0,1) so VP̂ = +z, diffuse 0.8. Specular 1, shininess 4.
  // Infinite viewer: ĥ = +z, n·ĥ = 1 -> spec 1: total 1.84.
  // Local viewer: VP̂_e = (-1,0,1)/√2, n·ĥ = cos 22.5°, ^4 = 0.7285534: total 1.5685534 (hand calc).
  Scene1<double> s;
  s.st.lights[0].position = Vec4<double>(1, 0, 0, 1);
  s.st.material[0].specular = Vec4<double>(1, 1, 1, 1);
  s.st.material[0].shininess = 4;
  s.in.eyePos = Vec3<double>(1, 0, -1);
  EXPECT_NEAR(x(s.run().primary[0]), kA + d(0.8f) + 1.0, 1e-12);
  s.st.model.localViewer = true;
  EXPECT_NEAR(x(s.run().primary[0]), kA + d(0.8f) + 0.72855339059327373, 1e-12);
}

TEST(Lighting, TwoSidedBackFaceUsesMinusNAndBackMaterial) {
  // Light from behind (0,0,-1,0), n = +z. Front: n·VP = -1 -> 0.04. Back: -n·VP = 1 with back diffuse
  // (0,0,1): (0.04, 0.04, 1.04) (hand calc). Without two-side the back colour is the front one.
  Scene1<double> s;
  s.st.lights[0].position = Vec4<double>(0, 0, -1, 0);
  s.st.material[1].diffuse = Vec4<double>(0, 0, 1, 1);
  auto one = s.run();
  EXPECT_NEAR(z(one.primary[1]), kA, 1e-12);
  s.st.model.twoSide = true;
  auto two = s.run();
  EXPECT_NEAR(x(two.primary[0]), kA, 1e-12);
  EXPECT_NEAR(x(two.primary[1]), kA, 1e-12);
  EXPECT_NEAR(z(two.primary[1]), kA + 1.0, 1e-12);
}

TEST(Lighting, SeparateSpecularGoesToSecondary) {
  // Same geometry as the initial state with specular 0.5: single colour = 0.84 + 0.5; separate:
  // primary 0.84, secondary 0.5 with alpha 0 (§2.14.1, hand calc).
  Scene1<double> s;
  s.st.material[0].specular = Vec4<double>(0.5, 0.5, 0.5, 1);
  EXPECT_NEAR(x(s.run().primary[0]), kA + d(0.8f) + 0.5, 1e-12);
  s.st.model.separateSpecular = true;
  auto c = s.run();
  EXPECT_NEAR(x(c.primary[0]), kA + d(0.8f), 1e-12);
  EXPECT_NEAR(x(c.secondary[0]), 0.5, 1e-12);
  EXPECT_EQ(Traits<double>::to_double(c.secondary[0].w), 0.0);
}

TEST(Lighting, EmissionAndEachChannel) {
  // Emission adds unconditionally; channels stay separate: light diffuse (1,0,0), material diffuse
  // (0.25, 0.5, 1): red 0.25 + 0.04 + emission 0.125, green 0.04 + 0.125, blue 0.04 + 0.125 (hand calc).
  Scene1<double> s;
  s.st.lights[0].diffuse = Vec4<double>(1, 0, 0, 1);
  s.st.material[0].diffuse = Vec4<double>(0.25, 0.5, 1, 0.75);
  s.st.material[0].emission = Vec4<double>(0.125, 0.125, 0.125, 1);
  auto c = s.run().primary[0];
  EXPECT_NEAR(x(c), 0.25 + kA + 0.125, 1e-12);
  EXPECT_NEAR(Traits<double>::to_double(c.y), kA + 0.125, 1e-12);
  EXPECT_NEAR(z(c), kA + 0.125, 1e-12);
  EXPECT_EQ(Traits<double>::to_double(c.w), 0.75);  // alpha from d_cm
}

TEST(Lighting, EightLightsAllContribute) {
  // Eight identical directional lights along n: 8 × 0.8 diffuse + 0.04 (hand calc).
  Scene1<double> s;
  for (int i = 0; i < 8; ++i) {
    s.st.lights[i] = make_light<double>(0);
    s.st.lights[i].enabled = true;
  }
  EXPECT_NEAR(x(s.run().primary[0]), kA + 8 * d(0.8f), 1e-12);
}

TEST(VertexStage, RescaleVersusNormalizeUnderUniformAndNonUniformScale) {
  // Uniform scale 2: M⁻¹ = I/2, n' = n/2; RESCALE f = 1/√(0.25) = 2 restores the unit normal.
  // Non-uniform scale (1,1,2), n = (0,1,1)/√2: n' = (0, 0.7071068, 0.3535534); RESCALE (f = 2)
  // gives (0, 1.4142136, 0.7071068), not unit; NORMALIZE gives (0, 0.8944272, 0.4472136) (hand calc).
  Mat3<double> uni(0.5);
  Vec3<double> n(0, 0, 1);
  auto r = eye_normal(n, uni, true, false);
  EXPECT_NEAR(r.z, 1.0, 1e-15);
  auto raw = eye_normal(n, uni, false, false);
  EXPECT_NEAR(raw.z, 0.5, 1e-15);
  Mat3<double> non(1.0);
  non[2][2] = 0.5;
  Vec3<double> m(0, 1 / std::sqrt(2.0), 1 / std::sqrt(2.0));
  auto rs = eye_normal(m, non, true, false);
  EXPECT_NEAR(rs.y, 1.4142135623730951, 1e-12);
  EXPECT_NEAR(rs.z, 0.70710678118654752, 1e-12);
  auto nz = eye_normal(m, non, false, true);
  EXPECT_NEAR(nz.y, 0.89442719099991588, 1e-12);
  EXPECT_NEAR(nz.z, 0.44721359549995794, 1e-12);
  auto mut = eye_normal(m, non, false, true, Mutant::NoNormalize);  // the mutant keeps n'
  EXPECT_NEAR(mut.z, 0.35355339059327376, 1e-12);
}

// Random states: the specialised kernel for each draw's key and the generic all-terms path agree
// bit for bit (the pruned terms are exactly ×1 and +0). Checked per tier.
template <class S>
S rnd(std::mt19937& g, double lo, double hi) {
  return S(static_cast<float>(std::uniform_real_distribution<double>(lo, hi)(g)));
}
template <class S>
bool same_bits(const Vec4<S>& a, const Vec4<S>& b) {
  const S* pa = &a.x;
  const S* pb = &b.x;
  for (int i = 0; i < 4; ++i)
    if (!(pa[i] == pb[i]) && !(pa[i] != pa[i] && pb[i] != pb[i])) return false;
  return true;
}
template <class S>
void specialised_matches_generic(int trials) {
  std::mt19937 g(1234);
  std::uniform_int_distribution<int> coin(0, 1), die(0, 3);
  int distinctKeys = 0;
  bool seen[kKernelBits + 1] = {};
  for (int t = 0; t < trials; ++t) {
    Scene1<S> s;
    s.st.model.localViewer = coin(g);
    s.st.model.twoSide = coin(g);
    s.st.model.separateSpecular = coin(g);
    for (int i = 0; i < gl::kMaxLights; ++i) {
      LightState<S>& l = s.st.lights[i];
      l.enabled = die(g) == 0 || i == 0;
      l.position = Vec4<S>(rnd<S>(g, -3, 3), rnd<S>(g, -3, 3), rnd<S>(g, -3, 3), coin(g) ? S(1) : S(0));
      l.ambient = Vec4<S>(rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), S(1));
      l.diffuse = Vec4<S>(rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), S(1));
      l.specular =
          coin(g) ? Vec4<S>(S(0), S(0), S(0), S(1)) : Vec4<S>(rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), S(1));
      if (coin(g)) {
        l.linearAtt = rnd<S>(g, 0, 1);
        l.quadraticAtt = rnd<S>(g, 0, 1);
      }
      if (coin(g)) {
        l.spotCutoff = rnd<S>(g, 1, 90);
        l.spotExponent = rnd<S>(g, 0, 128);
        l.spotDirection = Vec3<S>(rnd<S>(g, -1, 1), rnd<S>(g, -1, 1), rnd<S>(g, -1, 1));
      }
    }
    for (int f = 0; f < 2; ++f) {
      s.st.material[f].shininess = rnd<S>(g, 0, 128);
      if (coin(g)) s.st.material[f].specular = Vec4<S>(rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), rnd<S>(g, 0, 1), S(1));
    }
    s.in.eyePos = Vec3<S>(rnd<S>(g, -2, 2), rnd<S>(g, -2, 2), rnd<S>(g, -5, -1));
    s.in.normal = normalize(Vec3<S>(rnd<S>(g, -1, 1), rnd<S>(g, -1, 1), rnd<S>(g, -1, 1)));
    std::uint32_t key = derive_features(s.st).kernel_key();
    if (!seen[key]) {
      seen[key] = true;
      ++distinctKeys;
    }
    LitColors<S> a = s.run(), b = s.run_specialised();
    for (int face = 0; face < 2; ++face) {
      ASSERT_TRUE(same_bits(a.primary[face], b.primary[face])) << "trial " << t << " key " << key;
      ASSERT_TRUE(same_bits(a.secondary[face], b.secondary[face])) << "trial " << t << " key " << key;
    }
  }
  EXPECT_GT(distinctKeys, 40);  // the random states really exercise many specialisations
}
TEST(LightingKernels, SpecialisedBitIdenticalToGenericFloat) { specialised_matches_generic<float>(20000); }
TEST(LightingKernels, SpecialisedBitIdenticalToGenericDouble) { specialised_matches_generic<double>(20000); }
TEST(LightingKernels, SpecialisedBitIdenticalToGenericLongDouble) { specialised_matches_generic<long double>(5000); }

}  // namespace
}  // namespace ff::ref
