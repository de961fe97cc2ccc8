// Explicit instantiations of the clipping, window and rasterization templates for every scalar tier:
// a compile check that each tier (float … MPFR) goes through Traits<S> and ref/exact.h only.
#include "ref/clip.h"
#include "ref/cohen_sutherland.h"
#include "ref/coverage.h"
#include "ref/raster_line.h"
#include "ref/raster_point.h"
#include "ref/raster_polygon.h"
#include "ref/window.h"

namespace ff::ref {

#define FF_RASTER_INSTANTIATE(S)                                                                                    \
  template bool clip_point<S>(const PipeVertex<S>&, const ClipPlanes<S>&);                                          \
  template bool clip_line<S>(PipeVertex<S>&, PipeVertex<S>&, const ClipPlanes<S>&, bool);                           \
  template std::vector<PipeVertex<S>> clip_polygon<S>(const std::vector<PipeVertex<S>>&, const ClipPlanes<S>&);     \
  template unsigned region_code<S>(S, S, S, S, S, S);                                                               \
  template bool cohen_sutherland<S>(Segment2<S>, S, S, S, S, Segment2<S>&);                                         \
  template bool point_in_rect<S>(S, S, S, S, S, S);                                                                 \
  template WindowVertex<S> to_window<S>(const PipeVertex<S>&, const ViewportBox&, const DepthRangeS<S>&, bool);     \
  template std::vector<Pixel> rasterize_point<S>(const Vec3<S>&, S, PointRule);                                     \
  template std::vector<LineFragment<S>> rasterize_line<S>(const WindowVertex<S>&, const WindowVertex<S>&, int, int, \
                                                          LineAlgo, bool, SlideLineChange);                         \
  template S signed_area<S>(const std::vector<WindowVertex<S>>&);                                                   \
  template std::vector<PolyFragment<S>> rasterize_triangle<S>(const WindowVertex<S>&, const WindowVertex<S>&,       \
                                                              const WindowVertex<S>&);                              \
  template void classify_line<S>(const WindowVertex<S>&, const WindowVertex<S>&, int, int, CoverageMap&);           \
  template void classify_point<S>(const Vec3<S>&, S, CoverageMap&);                                                 \
  template void classify_triangle<S>(const WindowVertex<S>&, const WindowVertex<S>&, const WindowVertex<S>&, int,   \
                                     CoverageMap&);                                                                 \
  template LineRuleReport check_line_rules<S>(const WindowVertex<S>&, const WindowVertex<S>&, int, int,             \
                                              const std::vector<Pixel>&);

FF_RASTER_INSTANTIATE(float)
FF_RASTER_INSTANTIATE(double)
FF_RASTER_INSTANTIATE(long double)
#ifndef FF_NO_EXTENDED_TIERS
FF_RASTER_INSTANTIATE(Quad)
FF_RASTER_INSTANTIATE(Mpfr)
#endif

#undef FF_RASTER_INSTANTIATE

}  // namespace ff::ref
