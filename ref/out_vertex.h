// Small pieces of the machine's per-primitive work that need none of its state: a window vertex as
// the outputs record it (what feedback reports, §5.3), and the line algorithm a variant or mutant asks for
// (ref/variant.h).
#pragma once
#include "ref/outputs.h"
#include "ref/raster_line.h"
#include "ref/scalar.h"
#include "ref/variant.h"
#include "ref/vertex.h"

namespace ff::ref {

template <class S>
OutVertex out_vertex(const WindowVertex<S>& w) {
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

// The slides' Bresenham stands in for the rule under the control BresenhamTruncated and the mutant
// BresenhamXOnly; otherwise the variant's algorithm (DiamondExit for GL).
inline LineAlgo line_algo(const Variants& v, SlideLineChange& change) {
  const Mutant m = v.mutant;
  change = m == Mutant::BresenhamTruncated ? SlideLineChange::TruncatedEndpoints
           : m == Mutant::BresenhamXOnly   ? SlideLineChange::XStepsOnly
                                           : SlideLineChange::None;
  return change != SlideLineChange::None ? LineAlgo::Bresenham : v.line;
}

}  // namespace ff::ref
