// Phong shading, the seed lecture's third place to supply normals ("per pixel: Phong shading", which
// OpenGL does not support natively): a named reference variant (Variants::shading), never GL's rule
// and never a verdict's reference. GL lights each vertex (§2.14.1) and interpolates the clamped colours
// across the polygon (§3.5.1); Phong interpolates the lighting inputs instead, renormalises the normal
// at every fragment and evaluates the same §2.14.1 kernel there (ref/lighting.h), with the same tier,
// kernel key and clamping. This file holds only the interpolation; the machine calls the kernel, and
// skips the lighting at the vertices of the polygons it shades so (their feedback colours stay unlit:
// the variant only draws a picture, and its cost is then per-fragment lighting alone).
#pragma once
#include "ref/vecmath.h"
#include "ref/vertex.h"
#include "ref/vertex_stage.h"

namespace ff::ref {

// One fragment's lighting inputs, before the material is attached.
template <class S>
struct PhongInputs {
  Vec3<S> eyePos;  // V at the fragment
  Vec3<S> normal;  // unit, or zero where the interpolated normal vanishes
  Vec4<S> color;   // the interpolated current colour (COLOR_MATERIAL's source, §2.14.3)
};

// b0, b1, b2 are the fragment's perspective-correct barycentric weights of a, b, c (§3.5.1 eq. 3.9,
// ref/raster_polygon.h), so each attribute is interpolated as GL interpolates a varying: linearly in
// eye space, not in window space. The eye position is interpolated homogeneously and then divided by
// its w (eye_point, §2.14.1's V). The normal is renormalised: linear interpolation of unit vectors
// shortens them (to cos(θ/2) midway between two normals θ apart), which would dim diffuse and narrow
// the highlight. A zero sum (opposite normals) stays zero, as normalize() keeps it (no NaN); NaN
// weights propagate into NaN inputs, which the kernel's comparisons treat as unlit.
template <class S>
PhongInputs<S> phong_inputs(const PipeVertex<S>& a, const PipeVertex<S>& b, const PipeVertex<S>& c, const S& b0,
                            const S& b1, const S& b2) {
  PhongInputs<S> p;
  p.eyePos = eye_point(Vec4<S>(a.eye * b0 + b.eye * b1 + c.eye * b2));
  p.normal = normalize(Vec3<S>(a.normal * b0 + b.normal * b1 + c.normal * b2));
  p.color = a.color * b0 + b.color * b1 + c.color * b2;
  return p;
}

}  // namespace ff::ref
