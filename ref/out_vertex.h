// A window vertex as feedback reports it (§5.3): plain doubles for the Outputs.
#pragma once
#include "ref/outputs.h"
#include "ref/scalar.h"
#include "ref/vertex.h"

namespace ff::ref {

template <class S>
OutVertex to_out_vertex(const WindowVertex<S>& w) {
  OutVertex o;
  o.x = Traits<S>::to_double(w.win.x);
  o.y = Traits<S>::to_double(w.win.y);
  o.z = Traits<S>::to_double(w.win.z);
  o.w = Traits<S>::to_double(w.w);
  const S* c[2] = {&w.color.x, &w.secondary.x};
  for (int k = 0; k < 4; ++k) {
    o.color[k] = Traits<S>::to_double(c[0][k]);
    o.secondary[k] = Traits<S>::to_double(c[1][k]);
  }
  return o;
}

}  // namespace ff::ref
