// §2.14.3 COLOR_MATERIAL: which faces a FRONT/BACK/FRONT_AND_BACK argument selects, and the material
// parameters that track the current colour while it is enabled.
#pragma once
#include <array>

#include "ref/glenum.h"
#include "ref/state.h"

namespace ff::ref {

// Face f (0 front, 1 back) is selected by `face`.
inline bool face_selected(gl::Enum face, int f) {
  return face == gl::FRONT_AND_BACK || (face == gl::FRONT && f == 0) || (face == gl::BACK && f == 1);
}

// §2.14.3: while COLOR_MATERIAL is enabled the selected material parameters track the current colour.
template <class S>
void apply_color_material(const ColorMaterialState& cm, const Vec4<S>& color, std::array<MaterialState<S>, 2>& mat) {
  for (int f = 0; f < 2; ++f) {
    if (!face_selected(cm.face, f)) continue;
    MaterialState<S>& m = mat[f];
    switch (cm.mode) {
      case gl::EMISSION: m.emission = color; break;
      case gl::AMBIENT: m.ambient = color; break;
      case gl::DIFFUSE: m.diffuse = color; break;
      case gl::SPECULAR: m.specular = color; break;
      case gl::AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = color; break;
      default: break;
    }
  }
}

}  // namespace ff::ref
