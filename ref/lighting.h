// The GL 2.1 §2.14.1 lighting equation, scalar-generic:
//   c = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + (n⊙VP̂_pli)·d_cm·d_cli + f_i·(n⊙ĥ_i)^s_rm·s_cm·s_cli]
// with u⊙v = max(u·v, 0). Two kernels share every term function below: `light_generic` computes every
// term for every enabled light; `light_specialised<Key>` is instantiated per Features kernel key and
// prunes, with `if constexpr`, the terms the draw does not use. Pruned terms are exactly neutral
// (×1, +0), so both give bit-identical results for finite inputs (a test checks it per tier).
#pragma once
#include <array>

#include "ref/features.h"
#include "ref/variant.h"
#include "ref/vecmath.h"

namespace ff::ref {

template <class S>
struct LitColors {
  Vec4<S> primary[2];    // [0] front, [1] back (back only computed with two-sided lighting)
  Vec4<S> secondary[2];  // the specular sum under SEPARATE_SPECULAR_COLOR, else 0; alpha 0
};

// Everything the kernel needs about one vertex, already in eye space (§2.11.3).
template <class S>
struct LightingInput {
  Vec3<S> eyePos;                       // V: eye coordinates divided by w_e
  Vec3<S> normal;                       // n after inverse-transpose, RESCALE_NORMAL and NORMALIZE
  const MaterialState<S>* material[2];  // front, back (colour material already applied)
};

namespace term {

// VP_pli: from the vertex to the light; for a directional light (w = 0) the light's direction itself.
template <class S>
Vec3<S> to_light(const LightState<S>& l, const Vec3<S>& v) {
  if (l.position.w == S(0)) return xyz(l.position);
  return xyz(l.position) / l.position.w - v;
}

// att_i = 1/(k0 + k1·‖VP‖ + k2·‖VP‖²) for positional lights, 1 for directional ones (§2.14.1).
template <class S>
S attenuation(const LightState<S>& l, const Vec3<S>& vp, bool forceDirectional) {
  if (l.position.w == S(0) && !forceDirectional) return S(1);
  S d = length(vp);
  return S(1) / (l.constantAtt + l.linearAtt * d + l.quadraticAtt * d * d);
}

// spot_i (§2.14.1): 1 when c_rli = 180; else (P̂V·ŝ)^s_rli when P̂V·ŝ >= cos(c_rli) — the bound is
// inclusive, so a vertex exactly on the cone edge is lit (0^0 = 1 at a 90° cone with exponent 0) —
// and 0 below it. Applies to directional lights too. NaN compares false: unlit.
template <class S>
S spot(const LightState<S>& l, const Vec3<S>& vpUnit, bool strictEdge) {
  if (l.spotCutoff == S(180)) return S(1);
  S pvDotS = dot(-vpUnit, normalize(l.spotDirection));
  S cosCutoff = Traits<S>::cos_deg(l.spotCutoff);
  bool inside = strictEdge ? pvDotS > cosCutoff : pvDotS >= cosCutoff;
  if (!inside) return S(0);
  return spec_pow(pvDotS > S(0) ? pvDotS : S(0), l.spotExponent);
}

// VP̂_e: the unit vector to the eye at the origin for a local viewer, else (0,0,1) (§2.14.1).
template <class S>
Vec3<S> to_eye(const Vec3<S>& v, bool localViewer) {
  return localViewer ? normalize(-v) : Vec3<S>(S(0), S(0), S(1));
}

// ĥ_i = normalize(VP̂_pli + VP̂_e). The slide's (l+v)/2 is a named variant (length cos(θ/2)).
template <class S>
Vec3<S> half_vector(const Vec3<S>& vpUnit, const Vec3<S>& eyeUnit, HalfVector rule) {
  Vec3<S> h = vpUnit + eyeUnit;
  return rule == HalfVector::SlideAverage ? h / S(2) : normalize(h);
}

template <class S>
S clamp_dot(const Vec3<S>& a, const Vec3<S>& b) {  // u⊙v = max(u·v, 0)
  S d = dot(a, b);
  return d > S(0) ? d : S(0);
}

template <class S>
Vec3<S> rgb(const Vec4<S>& c) {
  return Vec3<S>(c.x, c.y, c.z);
}
template <class S>
Vec3<S> mul(const Vec4<S>& a, const Vec4<S>& b) {
  return rgb(a) * rgb(b);
}

// f_i·(n⊙ĥ)^s_rm with f_i = 1 iff n⊙VP̂ ≠ 0 (§2.14.1): no specular where n·VP̂ <= 0.
template <class S>
S specular_factor(S nDotVp, S nDotH, S shininess, bool withoutFi) {
  if (!withoutFi && !(nDotVp > S(0))) return S(0);
  return spec_pow(nDotH, shininess);
}

}  // namespace term

struct LightingOptions {
  HalfVector half = HalfVector::Spec;
  Mutant mutant = Mutant::None;
};

// One face's colour: e_cm + a_cm·a_cs + the light sum. `KeyBits` prunes terms; the all-bits key with
// `Generic = true` computes every term for every light.
template <class S, std::uint32_t Key, bool Generic>
void light_face(const LightingState<S>& st, const LightingInput<S>& in, int face, const LightingOptions& opt,
                Vec4<S>& primary, Vec4<S>& secondary) {
  using namespace term;
  const MaterialState<S>& m = *in.material[face];
  const Vec3<S> n = face == 0 ? in.normal : -in.normal;  // back faces light with −n (§2.14.1)
  Vec3<S> pri = rgb(m.emission) + mul(m.ambient, st.model.ambient);
  Vec3<S> sec(S(0), S(0), S(0));
  constexpr bool kPos = Generic || (Key & kAnyPositional);
  constexpr bool kAtt = Generic || (Key & kAnyAttenuated);
  constexpr bool kSpot = Generic || (Key & kAnySpot);
  constexpr bool kSpec = Generic || (Key & kAnySpecular);
  constexpr bool kLocal = Key & kLocalViewer;
  constexpr bool kSeparate = Key & kSeparateSpecular;
  const bool forceAtt = opt.mutant == Mutant::AttenuateDirectional;
  for (int i = 0; i < gl::kMaxLights; ++i) {
    const LightState<S>& l = st.lights[i];
    if (!l.enabled) continue;
    Vec3<S> vp = kPos ? to_light(l, in.eyePos) : xyz(l.position);
    Vec3<S> vpUnit = normalize(vp);
    S scale = S(1);
    if constexpr (kAtt) {
      if (Generic || forceAtt || !(l.constantAtt == S(1) && l.linearAtt == S(0) && l.quadraticAtt == S(0)))
        scale = attenuation(l, vp, forceAtt);
    }
    if constexpr (kSpot) {
      if (Generic || l.spotCutoff != S(180)) scale = scale * spot(l, vpUnit, opt.mutant == Mutant::SpotStrictEdge);
    }
    S nDotVp = dot(n, vpUnit);
    Vec3<S> ambient = mul(m.ambient, l.ambient);
    Vec3<S> diffuse = mul(m.diffuse, l.diffuse) * (nDotVp > S(0) ? nDotVp : S(0));
    Vec3<S> specular(S(0), S(0), S(0));
    bool specularUsed = false;
    if constexpr (kSpec) {
      if (Generic || has_specular(m.specular, l.specular)) {
        Vec3<S> h = half_vector(vpUnit, to_eye(in.eyePos, kLocal),
                                opt.mutant == Mutant::SlideHalfVector ? HalfVector::SlideAverage : opt.half);
        S f = specular_factor(nDotVp, clamp_dot(n, h), m.shininess, opt.mutant == Mutant::SpecularWithoutFi);
        specular = mul(m.specular, l.specular) * f;
        specularUsed = true;
      }
    }
    if (kSeparate) {
      pri = pri + (ambient + diffuse) * scale;
      if (specularUsed) sec = sec + specular * scale;
    } else {
      pri = pri + (specularUsed ? ambient + diffuse + specular : ambient + diffuse) * scale;
    }
  }
  primary = Vec4<S>(pri.x, pri.y, pri.z, m.diffuse.w);  // alpha = alpha of d_cm (§2.14.1)
  secondary = Vec4<S>(sec.x, sec.y, sec.z, S(0));
}

template <class S, std::uint32_t Key, bool Generic>
LitColors<S> light_vertex_kernel(const LightingState<S>& st, const LightingInput<S>& in, const LightingOptions& opt) {
  LitColors<S> out;
  light_face<S, Key, Generic>(st, in, 0, opt, out.primary[0], out.secondary[0]);
  if (Key & kTwoSide) {
    light_face<S, Key, Generic>(st, in, 1, opt, out.primary[1], out.secondary[1]);
  } else {
    out.primary[1] = out.primary[0];
    out.secondary[1] = out.secondary[0];
  }
  return out;
}

template <class S>
using LightKernel = LitColors<S> (*)(const LightingState<S>&, const LightingInput<S>&, const LightingOptions&);

// The generic all-terms path: only the semantic switches (local viewer, two-side, separate specular)
// are taken from the key; every term is computed for every enabled light.
template <class S>
LightKernel<S> generic_kernel(std::uint32_t key) {
  constexpr std::uint32_t base = kAnyPositional | kAnyAttenuated | kAnySpot | kAnySpecular;
  static constexpr LightKernel<S> table[8] = {
      &light_vertex_kernel<S, base, true>,
      &light_vertex_kernel<S, base | kLocalViewer, true>,
      &light_vertex_kernel<S, base | kTwoSide, true>,
      &light_vertex_kernel<S, base | kLocalViewer | kTwoSide, true>,
      &light_vertex_kernel<S, base | kSeparateSpecular, true>,
      &light_vertex_kernel<S, base | kSeparateSpecular | kLocalViewer, true>,
      &light_vertex_kernel<S, base | kSeparateSpecular | kTwoSide, true>,
      &light_vertex_kernel<S, base | kSeparateSpecular | kLocalViewer | kTwoSide, true>};
  unsigned i = ((key & kLocalViewer) ? 1u : 0u) | ((key & kTwoSide) ? 2u : 0u) | ((key & kSeparateSpecular) ? 4u : 0u);
  return table[i];
}

namespace detail {
template <class S, std::size_t... K>
constexpr std::array<LightKernel<S>, sizeof...(K)> make_kernel_table(std::index_sequence<K...>) {
  return {&light_vertex_kernel<S, static_cast<std::uint32_t>(K), false>...};
}
}  // namespace detail

// The specialised kernel for a Features kernel key (128 instantiations per tier). A key with all four
// term bits prunes nothing at compile time, and its per-light run-time checks (attenuation constants,
// cutoff, s_cm·s_cli) only cost where every light uses every term, as on the spot rigs, where they
// made it slower than the generic kernel. Such a key takes the generic kernel (the same terms,
// bit-identical), so the specialised choice is never the slower one.
template <class S>
LightKernel<S> specialised_kernel(std::uint32_t key) {
  static constexpr auto table = detail::make_kernel_table<S>(std::make_index_sequence<kKernelBits + 1>{});
  constexpr std::uint32_t allTerms = kAnyPositional | kAnyAttenuated | kAnySpot | kAnySpecular;
  if ((key & allTerms) == allTerms) return generic_kernel<S>(key);
  return table[key & kKernelBits];
}

}  // namespace ff::ref
