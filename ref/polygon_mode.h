// Polygon rasterization modes (GL 2.1 §3.5.4) and edge flags (§2.6.2).
#pragma once
#include <cstdint>

#include "ref/glenum.h"

namespace ff::ref {

// POLYGON_MODE per face (Table 6.x: FILL for both). §3.5.4: the mode of a polygon is that of its
// facing, decided (with culling) before the mode applies.
struct PolygonModes {
  gl::Enum front = gl::FILL, back = gl::FILL;
  void set(gl::Enum face, gl::Enum mode) {
    if (face == gl::FRONT || face == gl::FRONT_AND_BACK) front = mode;
    if (face == gl::BACK || face == gl::FRONT_AND_BACK) back = mode;
  }
  gl::Enum of(bool frontFacing) const { return frontFacing ? front : back; }
};

// The flag of the edge that starts at a vertex (§2.6.2): boundary, non-boundary, or an edge that
// polygon clipping introduced along the clip boundary. GL 2.1 does not give the last one a flag (§2.12
// connects the clipped edges by new edges without saying whether they are boundary edges), so the
// reference treats it as undetermined: LINE mode may or may not draw it, POINT mode may or may not
// draw the vertex that starts it.
enum class Edge : std::uint8_t { NonBoundary = 0, Boundary = 1, Clip = 2 };

}  // namespace ff::ref
