// GL state the reference models, as plain aggregates whose defaults are GL's initial values
// (GL 2.1 §2.14.1 Table 2.11, §6.2 state tables). Light positions and spot directions are stored in
// eye coordinates: GL transforms them by the modelview current when they are set (§2.14.1).
#pragma once
#include <array>

#include "ref/glenum.h"
#include "ref/vertex.h"

namespace ff::ref {

template <class S>
struct MaterialState {                               // one face (Table 2.11)
  Vec4<S> ambient{S(0.2f), S(0.2f), S(0.2f), S(1)};  // a_cm: the float 0.2f GL stores, exactly
  Vec4<S> diffuse{S(0.8f), S(0.8f), S(0.8f), S(1)};  // d_cm
  Vec4<S> specular{S(0), S(0), S(0), S(1)};          // s_cm
  Vec4<S> emission{S(0), S(0), S(0), S(1)};          // e_cm
  S shininess = S(0);                                // s_rm in [0,128]
};

template <class S>
struct LightState {  // LIGHTi (Table 2.11); LIGHT0 differs, see make_light
  bool enabled = false;
  Vec4<S> ambient{S(0), S(0), S(0), S(1)};                      // a_cli
  Vec4<S> diffuse{S(0), S(0), S(0), S(1)};                      // d_cli: (1,1,1,1) for LIGHT0
  Vec4<S> specular{S(0), S(0), S(0), S(1)};                     // s_cli: (1,1,1,1) for LIGHT0
  Vec4<S> position{S(0), S(0), S(1), S(0)};                     // P_pli, eye coordinates
  Vec3<S> spotDirection{S(0), S(0), S(-1)};                     // s_dli, eye coordinates (not normalised yet)
  S spotExponent = S(0);                                        // s_rli in [0,128]
  S spotCutoff = S(180);                                        // c_rli in [0,90] or 180
  S constantAtt = S(1), linearAtt = S(0), quadraticAtt = S(0);  // k_0i, k_1i, k_2i
};

template <class S>
LightState<S> make_light(int i) {
  LightState<S> l;
  if (i == 0) l.diffuse = l.specular = Vec4<S>(S(1), S(1), S(1), S(1));
  return l;
}

template <class S>
struct LightModelState {
  Vec4<S> ambient{S(0.2f), S(0.2f), S(0.2f), S(1)};  // a_cs
  bool localViewer = false;                          // v_bs
  bool twoSide = false;                              // t_bs
  bool separateSpecular = false;                     // c_es = SEPARATE_SPECULAR_COLOR
};

struct ColorMaterialState {  // §2.14.3
  bool enabled = false;
  gl::Enum face = gl::FRONT_AND_BACK;
  gl::Enum mode = gl::AMBIENT_AND_DIFFUSE;
};

template <class S>
struct LightingState {
  bool enabled = false;  // LIGHTING
  std::array<LightState<S>, gl::kMaxLights> lights = [] {
    std::array<LightState<S>, gl::kMaxLights> a{};
    for (int i = 0; i < gl::kMaxLights; ++i) a[i] = make_light<S>(i);
    return a;
  }();
  LightModelState<S> model;
  std::array<MaterialState<S>, 2> material{};  // [0] front, [1] back
  ColorMaterialState colorMaterial;
  bool normalize = false;      // NORMALIZE (§2.11.3)
  bool rescaleNormal = false;  // RESCALE_NORMAL (§2.11.3)
};

// Current vertex attributes (§2.7): initial normal (0,0,1), colour (1,1,1,1), secondary (0,0,0,1).
template <class S>
struct CurrentValues {
  Vec3<S> normal{S(0), S(0), S(1)};
  Vec4<S> color{S(1), S(1), S(1), S(1)};
  Vec4<S> secondary{S(0), S(0), S(0), S(1)};
};

}  // namespace ff::ref
