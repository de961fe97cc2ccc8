// Vertices as they flow through the reference pipeline after lighting (§2.11–§2.14).
#pragma once
#include <glm/glm.hpp>

namespace ff::ref {

template <class S>
using Vec3 = glm::vec<3, S, glm::defaultp>;
template <class S>
using Vec4 = glm::vec<4, S, glm::defaultp>;
template <class S>
using Mat4 = glm::mat<4, 4, S, glm::defaultp>;
template <class S>
using Mat3 = glm::mat<3, 3, S, glm::defaultp>;

// A lit vertex in clip space with every attribute clipping must interpolate (§2.14.8).
// Colours are already clamped to [0,1] (§2.14.6) before they get here.
template <class S>
struct PipeVertex {
  Vec4<S> eye{0, 0, 0, 1};                            // eye coordinates, for user clip planes (§2.12)
  Vec4<S> clip{0, 0, 0, 1};                           // clip coordinates
  Vec4<S> front{0, 0, 0, 1}, back{0, 0, 0, 1};        // primary colour per face
  Vec4<S> frontSec{0, 0, 0, 0}, backSec{0, 0, 0, 0};  // secondary colour per face (alpha unused)
  // What the Phong variant (ref/phong.h) lights each fragment from: the eye-space normal the vertex was
  // lit with, and the current colour (COLOR_MATERIAL's source, §2.14.3). GL's path never reads them.
  Vec3<S> normal{0, 0, 1};
  Vec4<S> color{1, 1, 1, 1};
  // The flag of the edge starting here (§2.6.2; ref/polygon_mode.h Edge): 1 boundary, 0 not, 2 clipping's.
  unsigned char edge = 1;
};

// After perspective division and the viewport / depth-range transform (§2.11.1).
template <class S>
struct WindowVertex {
  Vec3<S> win{0, 0, 0};       // window x, y, z (z in the depth range)
  S w = S(1);                 // clip w, kept for feedback and perspective-correct interpolation
  Vec4<S> color{0, 0, 0, 1};  // selected primary colour (front for points/lines; by facing for polygons)
  Vec4<S> secondary{0, 0, 0, 0};
};

// §2.14.7 FLAT shading: every vertex of a primitive takes the provoking vertex's colours.
template <class S>
void apply_flat(PipeVertex<S>& v, const PipeVertex<S>& provoking) {
  v.front = provoking.front;
  v.back = provoking.back;
  v.frontSec = provoking.frontSec;
  v.backSec = provoking.backSec;
}

}  // namespace ff::ref
