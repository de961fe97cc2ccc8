// What a draw uses, derived from the state at that draw: the reference instantiates its lighting
// kernel for this mask and the error model budgets only the terms it names.
#pragma once
#include <cstdint>
#include <string>

#include "ref/state.h"

namespace ff::ref {

enum FeatureBit : std::uint32_t {
  kAnyPositional = 1u << 0,  // some enabled light has w != 0
  kAnyAttenuated = 1u << 1,  // ... positional with (k0,k1,k2) != (1,0,0)
  kAnySpot = 1u << 2,        // ... cutoff != 180
  kAnySpecular = 1u << 3,    // ... s_cm * s_cli non-zero for a lit face
  kLocalViewer = 1u << 4,
  kTwoSide = 1u << 5,
  kSeparateSpecular = 1u << 6,
  kKernelBits = (1u << 7) - 1,  // the bits the lighting kernel is specialised on
  kLighting = 1u << 8,
  kNormalize = 1u << 9,
  kRescale = 1u << 10,
  kColorMaterial = 1u << 11,
};

struct LightFeatures {
  bool positional = false, attenuated = false, spot = false, specular = false;
};

struct Features {
  std::uint32_t bits = 0;
  std::uint8_t lightMask = 0;  // enabled lights
  LightFeatures light[gl::kMaxLights];
  std::uint32_t kernel_key() const { return bits & kKernelBits; }
  int light_count() const { return __builtin_popcount(lightMask); }
  std::string describe() const {
    static const char* names[] = {"positional", "attenuated",        "spot", "specular", "local-viewer",
                                  "two-side",   "separate-specular", "",     "lighting", "normalize",
                                  "rescale",    "color-material"};
    std::string s;
    for (int b = 0; b < 12; ++b)
      if ((bits >> b) & 1u) s += (s.empty() ? "" : " ") + std::string(names[b]);
    return s.empty() ? "unlit" : s;
  }
};

template <class S>
bool has_specular(const Vec4<S>& material, const Vec4<S>& light) {
  return material.x * light.x != S(0) || material.y * light.y != S(0) || material.z * light.z != S(0);
}

// Derives the mask from the lighting state current at a draw (colour material may make the
// specular material track the colour, so it counts as possibly specular).
template <class S>
Features derive_features(const LightingState<S>& st) {
  Features f;
  if (!st.enabled) return f;
  f.bits |= kLighting;
  if (st.normalize) f.bits |= kNormalize;
  if (st.rescaleNormal) f.bits |= kRescale;
  if (st.colorMaterial.enabled) f.bits |= kColorMaterial;
  if (st.model.localViewer) f.bits |= kLocalViewer;
  if (st.model.twoSide) f.bits |= kTwoSide;
  if (st.model.separateSpecular) f.bits |= kSeparateSpecular;
  bool cmSpecular = st.colorMaterial.enabled && st.colorMaterial.mode == gl::SPECULAR;
  for (int i = 0; i < gl::kMaxLights; ++i) {
    const LightState<S>& l = st.lights[i];
    if (!l.enabled) continue;
    f.lightMask |= std::uint8_t(1u << i);
    LightFeatures& lf = f.light[i];
    lf.positional = l.position.w != S(0);
    lf.attenuated = lf.positional && !(l.constantAtt == S(1) && l.linearAtt == S(0) && l.quadraticAtt == S(0));
    lf.spot = l.spotCutoff != S(180);
    lf.specular = cmSpecular || has_specular(st.material[0].specular, l.specular) ||
                  (st.model.twoSide && has_specular(st.material[1].specular, l.specular));
    if (lf.positional) f.bits |= kAnyPositional;
    if (lf.attenuated) f.bits |= kAnyAttenuated;
    if (lf.spot) f.bits |= kAnySpot;
    if (lf.specular) f.bits |= kAnySpecular;
  }
  return f;
}

}  // namespace ff::ref
