// Perspective division and the viewport / depth-range transform (GL 2.1 §2.11.1).
#pragma once
#include "ref/scalar.h"
#include "ref/vertex.h"

namespace ff::ref {

struct ViewportBox {
  int x = 0, y = 0, w = 0, h = 0;
};
template <class S>
struct DepthRangeS {
  S n = S(0), f = S(1);
};

// §2.11.1: (xd, yd, zd) = (xc, yc, zc) / wc; xw = (px/2)·xd + ox with ox = x + px/2 (y alike);
// zw = ((f - n)/2)·zd + (n + f)/2. Colour: back when useBack (polygons, §2.14.1), else front.
// wc = 0 or NaN propagates Inf/NaN: callers pass clipped vertices, which have wc > 0.
template <class S>
WindowVertex<S> to_window(const PipeVertex<S>& v, const ViewportBox& vp, const DepthRangeS<S>& dr, bool useBack) {
  const S xd = v.clip.x / v.clip.w, yd = v.clip.y / v.clip.w, zd = v.clip.z / v.clip.w;
  const S px = S(vp.w), py = S(vp.h);
  const S ox = S(vp.x) + px / S(2), oy = S(vp.y) + py / S(2);
  WindowVertex<S> r;
  r.win.x = (px / S(2)) * xd + ox;
  r.win.y = (py / S(2)) * yd + oy;
  r.win.z = ((dr.f - dr.n) / S(2)) * zd + (dr.n + dr.f) / S(2);
  r.w = v.clip.w;
  r.color = useBack ? v.back : v.front;
  r.secondary = useBack ? v.backSec : v.frontSec;
  return r;
}

}  // namespace ff::ref
