// The current raster position (GL 2.1 §2.13). RasterPos's coordinates are "processed as a vertex":
// transformed by the modelview and projection matrices and lit with the current normal, colour and
// material (the caller runs the vertex stage); there is no facing, so the front colours are used.
// The point is then clipped as a point (§2.12: the view volume and the enabled client planes) and
// mapped to window coordinates (§2.11.1). This file turns the processed vertex into the record.
#pragma once
#include <algorithm>
#include <cmath>

#include "ref/clip.h"
#include "ref/error_model.h"
#include "ref/outputs.h"
#include "ref/vertex_bounds.h"
#include "ref/window.h"

namespace ff::ref {

// Operations of the eye distance sqrt(x² + y² + z²) after the three quotients by w_e: three
// squares, two adds, the root.
inline constexpr int kOpsEyeDistance = 6;

// `pv`: the vertex stage's output for `obj`; absMv/absProj: |M| and |P| (for the bounds).
template <class S>
RasterPosRecord raster_record(const PipeVertex<S>& pv, const Vec4<S>& obj, const ClipPlanes<S>& planes,
                              const ViewportBox& vp, const DepthRangeS<S>& dr, const AbsMatrix& absMv,
                              const AbsMatrix& absProj) {
  using T = Traits<S>;
  RasterPosRecord r;
  // §2.13: a raster position the point clip discards resets the valid bit (NaN/Inf: discarded too).
  r.valid = clip_point(pv, planes);
  const WindowVertex<S> w = to_window(pv, vp, dr, false);
  const S* pos[4] = {&w.win.x, &w.win.y, &w.win.z, &w.w};
  for (int k = 0; k < 4; ++k) {
    r.pos[k] = T::to_double(*pos[k]);
    r.color[k] = T::to_double(pv.front[k]);
    r.secondary[k] = T::to_double(pv.frontSec[k]);
  }
  // §2.13: the distance from the eye-space origin to the point (x_e, y_e, z_e)/w_e; "may be
  // approximated" as §3.10 allows for fog, i.e. by |z_e|/|w_e|. w_e = 0 gives Inf or NaN, kept.
  const double we = T::to_double(pv.eye.w);
  const double ex = T::to_double(pv.eye.x) / we, ey = T::to_double(pv.eye.y) / we, ez = T::to_double(pv.eye.z) / we;
  r.distance = std::sqrt(ex * ex + ey * ey + ez * ez);
  r.zDistance = std::fabs(ez);
  // Bounds, first order in §2.1.1's ε (ref/error_model.h): each clip coordinate carries
  // kOpsTransform·ε times its magnitude |P|·|M|·|obj|; each eye coordinate kOpsMatrixProduct·ε·|M|·|obj|.
  const double o[4] = {std::fabs(T::to_double(obj.x)), std::fabs(T::to_double(obj.y)), std::fabs(T::to_double(obj.z)),
                       std::fabs(T::to_double(obj.w))};
  double me[4], mc[4];
  abs_times(absMv, o, me);
  abs_times(absProj, me, mc);
  r.wBound = errmodel::kOpsTransform * errmodel::kEps * mc[3];
  const double awe = std::fabs(we);
  const double coord = vbound::kOpsMatrixProduct * errmodel::kEps * std::max({me[0], me[1], me[2]}) / awe;
  const double weRel = vbound::kOpsMatrixProduct * errmodel::kEps * me[3] / awe;  // the quotient's share of w_e's error
  // The norm is 1-Lipschitz: each coordinate's error moves it by at most that error (√3 for all three).
  r.distanceBound = std::sqrt(3.0) * coord + (kOpsEyeDistance * errmodel::kEps + weRel) * r.distance;
  return r;
}

}  // namespace ff::ref
