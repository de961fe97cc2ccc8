// §3.4.1 rule 4 between consecutive line segments of one Begin/End: the tracker the reference's
// coverage classes use to count a shared endpoint's pixel as one writer.
#pragma once
#include "ref/raster_line.h"
#include "ref/vertex.h"

namespace ff::ref {

// §3.4.1 rule 4: this segment starts exactly where the previous segment of the same Begin/End
// ended (window coordinates after clipping) and both are x-major in the same x direction or
// y-major in the same y direction. Width 1 only, and not where the implementation's snapping could
// make either segment's major axis go the other way (then it need not apply the rule). Rule 4 does
// not say which of the two segments produces a shared pixel, so the pair counts as one writer only
// when both carry one and the same colour at both ends: then the pixel's colour is determined.
// The closing segment of a LINE_LOOP is not paired with the first one (only consecutive segments
// are): its vertex has two writers and is not compared, which is conservative.
template <class S>
class Rule4Tracker {
 public:
  bool pair(const WindowVertex<S>& a, const WindowVertex<S>& b, int draw, int width, int subpixelBits) {
    Segment now{true, draw, b.win.x, b.win.y, grid_is_x_major(a, b), 0, a.color, a.secondary};
    const S major = now.xMajor ? S(b.win.x - a.win.x) : S(b.win.y - a.win.y);
    now.sign = major > S(0) ? 1 : (major < S(0) ? -1 : 0);
    const bool uniform = same_colour(a.color, b.color) && same_colour(a.secondary, b.secondary);
    const bool clearAxis = !major_axis_ambiguous(a, b, subpixelBits) && now.sign != 0 && uniform;
    const bool paired = clearAxis && last_.valid && last_.draw == draw && width == 1 && a.win.x == last_.endX &&
                        a.win.y == last_.endY && now.xMajor == last_.xMajor && now.sign == last_.sign &&
                        same_colour(a.color, last_.color) && same_colour(a.secondary, last_.secondary);
    now.valid = clearAxis;
    last_ = now;
    return paired;
  }

  // The next segment pairs with nothing before it (a polygon outline's edges: ref/polygon_mode.h).
  void forget() { last_.valid = false; }

 private:
  static bool same_colour(const Vec4<S>& p, const Vec4<S>& q) {
    for (int i = 0; i < 4; ++i)
      if (!(p[i] == q[i])) return false;  // NaN never matches
    return true;
  }
  struct Segment {  // the last line segment drawn
    bool valid = false;
    int draw = -1;
    S endX{}, endY{};
    bool xMajor = false;
    int sign = 0;
    Vec4<S> color{}, secondary{};  // its one colour (valid only when uniform)
  } last_;
};

}  // namespace ff::ref
