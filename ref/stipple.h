// Line stipple (GL 2.1 §3.4.2): which fragments of a line the pattern keeps, and how far an
// implementation's stipple counter may legally be from the reference's at a given pixel.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ref/coverage.h"
#include "ref/scalar.h"
#include "ref/vertex.h"

namespace ff::ref {

// LINE_STIPPLE and LineStipple's state (Table 6.x: pattern 0xFFFF, repeat 1, disabled).
struct StippleState {
  bool enabled = false;
  int factor = 1;                  // clamped to [1, 256] when set (§3.4.2)
  std::uint16_t pattern = 0xFFFF;  // bit 0 is used first
};

// §3.4.2: LineStipple's factor is clamped to [1, 256] (both bounds inclusive); the pattern is the low
// 16 bits of the argument.
inline StippleState set_stipple(StippleState st, int factor, unsigned pattern) {
  st.factor = std::clamp(factor, 1, 256);
  st.pattern = static_cast<std::uint16_t>(pattern & 0xFFFFu);
  return st;
}

// §3.4.2: the fragments counted by s are kept when bit b = floor(s / r) mod 16 of the pattern is 1
// (r = the repeat factor). Disabled stippling keeps every fragment ("as if the pattern were all 1s").
inline bool stipple_keeps(const StippleState& st, std::int64_t s) {
  if (!st.enabled) return true;
  const std::int64_t b = (s / st.factor) % 16;
  return ((st.pattern >> b) & 1u) != 0;
}

// Bits over the counter values [lo, hi] (lo clamped at 0, the counter never being negative):
// any: some value keeps its fragments; all: every value does. A band of 16·factor values or more
// covers the whole pattern.
struct StippleBand {
  bool any = false, all = true;
};
inline StippleBand stipple_band(const StippleState& st, std::int64_t lo, std::int64_t hi) {
  StippleBand r;
  lo = std::max<std::int64_t>(lo, 0);
  hi = std::max(hi, lo);
  hi = std::min(hi, lo + 16 * std::int64_t(st.factor));
  for (std::int64_t s = lo; s <= hi; ++s) {
    const bool keep = stipple_keeps(st, s);
    r.any = r.any || keep;
    r.all = r.all && keep;
  }
  return r;
}

// The coverage classes of one stippled segment, from its unstippled classes. The spec fixes s for the
// k-th fragment group the implementation generates (s = start + k, one group per major-axis column,
// width fragments in it, §3.4.2), but §3.4.1 lets the implementation's fragments differ from the
// diamond-exit ones: each may move by one unit (rule 1) and the count may differ by one (rule 2,
// the first or the last). So the implementation's group at the reference's column k may carry any
// counter in [start + k - 2 - slack, start + k + 2 + slack], where slack is the number of earlier
// segments since the last reset (each of which may have generated one group more or fewer). A pixel
// stays what it was where every counter in that band keeps its fragments; it falls from NEAR to MAY
// where only some do; and it becomes MUST-NOT where none does (so a pattern that is ignored, or a
// counter reset at the wrong time, is seen). major0: the reference's first group's major-axis
// coordinate; dir: +1 or -1 along the major axis; bothAxes: the snapping could flip the major axis,
// so the band is the union of both readings.
struct StippleFrame {
  bool xMajor = true;
  int x0 = 0, y0 = 0;  // the reference's first fragment group's pixel
  int dirX = 1, dirY = 1;
  bool bothAxes = false;
  int widen = 0;  // extra counter values either side (both readings of a wide line)
};
inline void stipple_coverage(const StippleState& st, std::int64_t start, std::int64_t slack, const StippleFrame& f,
                             SparseCoverage& cov) {
  if (!st.enabled) return;
  for (auto it = cov.begin(); it != cov.end();) {
    const std::int64_t kx = std::int64_t(it->first.x - f.x0) * f.dirX, ky = std::int64_t(it->first.y - f.y0) * f.dirY;
    std::int64_t lo = f.xMajor ? kx : ky, hi = lo;
    if (f.bothAxes) lo = std::min(kx, ky), hi = std::max(kx, ky);
    const std::int64_t u = 2 + slack + f.widen;
    const StippleBand b = stipple_band(st, start + lo - u, start + hi + u);
    if (!b.any) {
      it = cov.erase(it);
      continue;
    }
    if (!b.all && it->second == Coverage::Near) it->second = Coverage::May;
    ++it;
  }
}

// The frame of a segment a -> b whose first generated fragment is `first`: its major axis by the
// window coordinates (both readings when |Δx| and |Δy| are within 1/32 pixel, where a snapped grid may
// read the other way), and the direction along each axis. width: the line's fragments per group.
template <class S, class Fragment>
StippleFrame stipple_frame(const WindowVertex<S>& a, const WindowVertex<S>& b, const Fragment& first, int width) {
  using T = Traits<S>;
  const double dx = T::to_double(S(b.win.x - a.win.x)), dy = T::to_double(S(b.win.y - a.win.y));
  StippleFrame f;
  f.xMajor = std::fabs(dx) >= std::fabs(dy);
  f.bothAxes = std::fabs(std::fabs(dx) - std::fabs(dy)) <= 1.0 / 32;
  f.x0 = first.x;
  f.y0 = first.y;
  f.dirX = dx < 0 ? -1 : 1;
  f.dirY = dy < 0 ? -1 : 1;
  f.widen = f.bothAxes ? width : 0;  // the replicas' minor offsets count on the other axis
  return f;
}

}  // namespace ff::ref
