// Aliased line rasterization: GL's diamond-exit rule (GL 2.1 §3.4.1) with wide lines (§3.4.2), and
// the seed lecture's Bresenham, midpoint and DDA algorithms as named variants (ref/variant.h LineAlgo).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ref/diamond.h"
#include "ref/exact.h"
#include "ref/raster_point.h"
#include "ref/variant.h"
#include "ref/vertex.h"

namespace ff::ref {

template <class S>
struct LineFragment {
  int x, y;
  S t;        // attribute parameter at the pixel centre, perspective-corrected (§3.4.1): f = (1-t)·fa + t·fb
  S tLinear;  // the same before perspective correction: window z is interpolated with it (§3.4.1)
};

// Longest line rasterized, in pixels along the major axis (a clipped line is at most the viewport).
inline constexpr std::int64_t kMaxLinePixels = std::int64_t(1) << 24;
// Widest line rasterized (GL clamps to ALIASED_LINE_WIDTH_RANGE; like kMaxPointSize, this bounds
// the work: a line replicates each fragment `width` times).
inline constexpr int kMaxLineWidth = 2048;
inline constexpr int kMaxSubpixelBits = 16;

// §3.4.1: t = (pr - pa)·(pb - pa) / |pb - pa|^2 at the pixel centre pr, in the tier, from the
// unsnapped endpoints. Clamped to [0, 1] (a centre may project past an end; the spec is silent, and
// the perspective correction below needs t in [0, 1] to stay finite). Zero length: 0.
template <class S>
S line_parameter(const Vec3<S>& pa, const Vec3<S>& pb, const S& px, const S& py) {
  const S dx = pb.x - pa.x, dy = pb.y - pa.y;
  const S len2 = dx * dx + dy * dy;
  if (!(len2 > S(0))) return S(0);
  S t = ((px - pa.x) * dx + (py - pa.y) * dy) / len2;
  if (!(t >= S(0))) return S(0);
  return t > S(1) ? S(1) : t;
}

// §3.4.1 perspective correction: the weight of b in ((1-t)·fa/wa + t·fb/wb) / ((1-t)/wa + t/wb).
// Non-positive or non-finite w (never after clipping): the linear t is returned.
template <class S>
S perspective_t(const S& t, const S& wa, const S& wb) {
  using T = Traits<S>;
  if (!(wa > S(0)) || !(wb > S(0)) || !T::isfinite(wa) || !T::isfinite(wb)) return t;
  const S qb = t / wb, qa = (S(1) - t) / wa;
  return qb / (qa + qb);
}

template <class S>
LineFragment<S> make_line_fragment(const WindowVertex<S>& a, const WindowVertex<S>& b, std::int64_t x, std::int64_t y) {
  const S t = line_parameter(a.win, b.win, S(S(double(x)) + S(0.5)), S(S(double(y)) + S(0.5)));
  return {static_cast<int>(x), static_cast<int>(y), perspective_t(t, a.w, b.w), t};
}

template <class S>
bool snap_point(const Vec3<S>& win, int bits, GridPoint& g) {
  return snap_to_grid(win.x, bits, g.x) && snap_to_grid(win.y, bits, g.y);
}

inline bool x_major(GridPoint a, GridPoint b) {  // §3.4.1: x-major when |Δx| >= |Δy|
  const i128 dx = i128(b.x) - a.x, dy = i128(b.y) - a.y;
  return (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
}

inline GridPoint swap_xy(GridPoint p) { return {p.y, p.x}; }

// Calls f(i, j) for every pixel whose diamond (radius up to H + slack grid units) the grid segment
// a -> b (unit = 2^bits per pixel) could meet, in order from a to b: per major-axis column the line
// crosses (x-major: |Δx| >= |Δy|), the rows its minor coordinate spans there, ±1. The exact predicate
// the caller applies decides; this set only has to be generous. A y-major segment is walked with x and
// y swapped, and f always receives true (x, y).
template <class F>
void for_each_line_candidate(GridPoint a, GridPoint b, int bits, std::int64_t slack, F&& f) {
  const bool swapped = !x_major(a, b);
  if (swapped) {
    a = swap_xy(a);
    b = swap_xy(b);
  }
  const std::int64_t U = std::int64_t(1) << bits;
  const i128 dx = i128(b.x) - a.x, dy = i128(b.y) - a.y;
  if (dx == 0) return;  // zero length
  const i128 xlo = i128(std::min(a.x, b.x)) - 1 - slack, xhi = i128(std::max(a.x, b.x)) + 1 + slack;
  const i128 c0 = floor_div(xlo, U), c1 = floor_div(xhi, U);
  const int step = dx > 0 ? 1 : -1, rstep = dy >= 0 ? 1 : -1;
  auto yAt = [&](i128 X) { return floor_div(i128(a.y) * dx + (X - a.x) * dy, dx); };  // floor of y(X)
  for (i128 i = step > 0 ? c0 : c1; step > 0 ? i <= c1 : i >= c0; i += step) {
    const i128 X0 = std::max<i128>(i * U - slack, xlo), X1 = std::min<i128>((i + 1) * U + slack, xhi);
    const i128 ya = yAt(X0), yb = yAt(X1);
    const i128 r0 = floor_div(std::min(ya, yb) - slack, U) - 1, r1 = floor_div(std::max(ya, yb) + slack, U) + 1;
    for (i128 j = rstep > 0 ? r0 : r1; rstep > 0 ? j <= r1 : j >= r0; j += rstep) {
      if (swapped)
        f(static_cast<std::int64_t>(j), static_cast<std::int64_t>(i));
      else
        f(static_cast<std::int64_t>(i), static_cast<std::int64_t>(j));
    }
  }
}

inline GridPoint pixel_centre(std::int64_t i, std::int64_t j, int bits) {
  const std::int64_t U = std::int64_t(1) << bits;
  return {i * U + U / 2, j * U + U / 2};
}

// Diamond-exit fragments (§3.4.1) of the grid segment a -> b, width 1, in order from a to b.
// lastPixel (mutant LastPixelDrawn): the diamond the segment ends in is produced too.
inline std::vector<Pixel> diamond_exit_pixels(GridPoint a, GridPoint b, int bits, bool lastPixel) {
  std::vector<Pixel> out;
  const std::int64_t H = (std::int64_t(1) << bits) / 2;
  for_each_line_candidate(a, b, bits, 0, [&](std::int64_t i, std::int64_t j) {
    const GridPoint c = pixel_centre(i, j, bits);
    if (lastPixel ? segment_hits_diamond(a, b, c, H) : diamond_exit_produces(a, b, c, H))
      out.push_back({static_cast<int>(i), static_cast<int>(j)});
  });
  return out;
}

// ---- the slides' algorithms, on pixel indices ----

// Pixel index of a window coordinate c for Bresenham/midpoint: the pixel whose centre is nearest,
// floor(c) (GL pixel centres are at k + 1/2). truncated (mutant BresenhamTruncated): the slide's
// (int) applied as if centres were at integers, (int)(c - 1/2), truncating toward zero. Exact.
template <class S>
bool pixel_index(const S& c, bool truncated, std::int64_t& out) {
  std::int64_t f = 0;
  if (!floor_to_int(c, f)) return false;
  if (!truncated) {
    out = f;
    return true;
  }
  const S frac = c - tier_floor(c);  // exact
  if (c >= S(0.5))
    out = frac >= S(0.5) ? f : f - 1;  // floor(c - 1/2)
  else
    out = frac > S(0.5) ? f + 1 : f;  // ceil(c - 1/2)
  return true;
}

// The slides' first-octant form, mirrored: step signs, which axis is major, and the two extents.
struct Octant {
  int sx, sy;
  bool xMajor;
  std::int64_t major, minor;
};
inline Octant octant_of(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1) {
  const std::int64_t dx = x1 - x0, dy = y1 - y0;
  const std::int64_t ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
  const bool xm = ax >= ay;
  return {dx >= 0 ? 1 : -1, dy >= 0 ? 1 : -1, xm, xm ? ax : ay, xm ? ay : ax};
}

// Bresenham (slide "Bresenham's Algorithm", |m| <= 1, d = 2dy - dx, d <= 0 keeps y) generalised to
// all octants by mirroring: steps along the major axis, sx/sy the signs. Half-open like GL: the
// last pixel is drawn only when lastPixel; equal endpoints draw nothing (the slide's do-while would
// draw one). xOnly (mutant BresenhamXOnly): the slide's loop steps x even on a steep line, so y moves
// at most one row per column and the line stops after |dx| steps. Returns pixel indices.
inline std::vector<Pixel> bresenham_pixels(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1,
                                           bool lastPixel, bool xOnly = false) {
  std::vector<Pixel> out;
  Octant o = octant_of(x0, y0, x1, y1);
  if (xOnly && !o.xMajor) o = {o.sx, o.sy, true, o.minor, o.major};
  const auto [sx, sy, xm, major, minor] = o;
  std::int64_t d = 2 * minor - major, x = x0, y = y0;
  const std::int64_t n = major + (lastPixel ? 1 : 0);
  if (major == 0) return out;
  for (std::int64_t k = 0; k < n; ++k) {
    out.push_back({int(x), int(y)});
    if (d <= 0)
      d += 2 * minor;  // choose p_r: minor coordinate kept
    else {             // choose p_w: minor coordinate steps
      if (xm)
        y += sy;
      else
        x += sx;
      d += 2 * (minor - major);
    }
    if (xm)
      x += sx;
    else
      y += sy;
  }
  return out;
}

// Midpoint (slide "Midpoint Algorithm"): at each step evaluate the implicit line
// f(x, y) = dy·(x - x0) - dx·(y - y0) (mirrored to the first octant) at the midpoint
// (x_i + 1, y_i + 1/2), directly, not incrementally; f <= 0 keeps the minor coordinate.
inline std::vector<Pixel> midpoint_pixels(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1,
                                          bool lastPixel) {
  std::vector<Pixel> out;
  const auto [sx, sy, xm, major, minor] = octant_of(x0, y0, x1, y1);
  if (major == 0) return out;
  std::int64_t u = 0, v = 0;  // mirrored first-octant coordinates relative to the start
  for (std::int64_t k = 0; k < major + (lastPixel ? 1 : 0); ++k) {
    out.push_back(xm ? Pixel{int(x0 + sx * u), int(y0 + sy * v)} : Pixel{int(x0 + sx * v), int(y0 + sy * u)});
    const i128 f2 = 2 * (i128(minor) * (u + 1) - i128(major) * v) - major;  // 2·f(u + 1, v + 1/2)
    if (f2 > 0) ++v;
    ++u;
  }
  return out;
}

// One DDA sample: the pixel, and the accumulated minor coordinate and parameter that chose it.
template <class S>
struct DdaSample {
  int x, y;
  S minor;
  S t;
};

// DDA (slide "Digital Differential Analyzer" and "Adding Color"): m = Δminor/Δmajor; the minor
// coordinate and t are accumulated in S (minor += m, t += 1/Δmajor), so the tier's rounding drifts.
// Generalised: iterate the pixel columns (rows, y-major) from floor(a) towards floor(b), half-open
// unless lastPixel; start at the column centre; pixel = floor(minor) (the slide's ROUND with GL's
// half-integer centres). Zero or NaN length: nothing.
template <class S>
std::vector<DdaSample<S>> dda_trace(const WindowVertex<S>& a, const WindowVertex<S>& b, bool lastPixel) {
  using T = Traits<S>;
  std::vector<DdaSample<S>> out;
  const S dx = b.win.x - a.win.x, dy = b.win.y - a.win.y;
  if (!T::isfinite(dx) || !T::isfinite(dy)) return out;
  const bool xm = T::abs(dx) >= T::abs(dy);
  const S dMaj = xm ? dx : dy, dMin = xm ? dy : dx;
  const S aMaj = xm ? a.win.x : a.win.y, aMin = xm ? a.win.y : a.win.x;
  const S bMaj = xm ? b.win.x : b.win.y;
  std::int64_t i0 = 0, i1 = 0;
  if (!floor_to_int(aMaj, i0) || !floor_to_int(bMaj, i1) || dMaj == S(0)) return out;
  const int step = dMaj > S(0) ? 1 : -1;
  std::int64_t n = (i1 - i0) * step + (lastPixel ? 1 : 0);
  if (n > kMaxLinePixels) return out;
  const S m = dMin / T::abs(dMaj);  // minor change per unit step along the major axis
  const S dt = S(1) / T::abs(dMaj);
  const S first = S(S(double(i0)) + S(0.5));  // centre of the first column
  const S off = (first - aMaj) * S(step);
  S minor = aMin + off * m, t = off * dt;
  for (std::int64_t k = 0; k < n; ++k) {
    std::int64_t mi = 0;
    if (!floor_to_int(minor, mi)) break;
    const int maj = static_cast<int>(i0 + step * k);
    out.push_back(xm ? DdaSample<S>{maj, int(mi), minor, t} : DdaSample<S>{int(mi), maj, minor, t});
    minor += m;
    t += dt;
  }
  return out;
}

// §3.4.2: wide lines replicate each fragment `width` times in the minor direction, starting at the
// width-1 fragment (whose segment was already shifted by -(width-1)/2 in the minor direction).
template <class S>
void replicate_minor(const std::vector<Pixel>& base, bool xm, int width, const WindowVertex<S>& a,
                     const WindowVertex<S>& b, std::vector<LineFragment<S>>& out) {
  out.reserve(base.size() * static_cast<size_t>(width));
  for (const Pixel& p : base)
    for (int k = 0; k < width; ++k) out.push_back(make_line_fragment(a, b, xm ? p.x : p.x + k, xm ? p.y + k : p.y));
}

template <class S>
bool grid_is_x_major(const WindowVertex<S>& a, const WindowVertex<S>& b) {
  return Traits<S>::abs(b.win.x - a.win.x) >= Traits<S>::abs(b.win.y - a.win.y);
}

// Whether an implementation snapping to 2^subpixelBits per pixel could see the other major axis:
// ||Δx| - |Δy|| within 2^(1-bits), the most the snap moves it (half a unit per coordinate and end).
template <class S>
bool major_axis_ambiguous(const WindowVertex<S>& a, const WindowVertex<S>& b, int subpixelBits) {
  using T = Traits<S>;
  const S gap = T::abs(S(T::abs(b.win.x - a.win.x) - T::abs(b.win.y - a.win.y)));
  return gap <= S(std::ldexp(1.0, 1 - std::clamp(subpixelBits, 1, kMaxSubpixelBits)));
}

// Changes to the slides' Bresenham that the mutants make (ref/variant.h).
enum class SlideLineChange : std::uint8_t { None, TruncatedEndpoints, XStepsOnly };

// The line a -> b. algo = DiamondExit: GL's rule on the grid of 2^subpixelBits per pixel (clamped to
// [1, 16]), endpoints snapped round-half-even, exact, half-open (lastPixel = mutant LastPixelDrawn
// keeps the diamond the line ends in). width (§3.4.2) < 1 is taken as 1. change: the control
// BresenhamTruncated or the mutant BresenhamXOnly (Bresenham/Midpoint only). NaN/Inf endpoints, or a
// major extent beyond kMaxLinePixels: no fragments. Fragments come in order from a to b.
template <class S>
std::vector<LineFragment<S>> rasterize_line(const WindowVertex<S>& a, const WindowVertex<S>& b, int width,
                                            int subpixelBits, LineAlgo algo, bool lastPixel = false,
                                            SlideLineChange change = SlideLineChange::None) {
  const bool truncatedBresenham = change == SlideLineChange::TruncatedEndpoints;
  std::vector<LineFragment<S>> out;
  if (width < 1) width = 1;
  const int bits = std::clamp(subpixelBits, 1, kMaxSubpixelBits);
  if (algo == LineAlgo::DDA) {
    for (const auto& s : dda_trace(a, b, lastPixel))
      for (int k = 0; k < width; ++k) {
        const bool xm = grid_is_x_major(a, b);
        const int lo = (width - 1) / 2;
        LineFragment<S> f{xm ? s.x : s.x - lo + k, xm ? s.y - lo + k : s.y, perspective_t(s.t, a.w, b.w), s.t};
        out.push_back(f);
      }
    return out;
  }
  if (algo == LineAlgo::DiamondExit) {
    GridPoint ga{}, gb{};
    if (!snap_point(a.win, bits, ga) || !snap_point(b.win, bits, gb)) return out;
    const std::int64_t U = std::int64_t(1) << bits;
    const i128 ext =
        std::max(i128(ga.x > gb.x ? ga.x - gb.x : gb.x - ga.x), i128(ga.y > gb.y ? ga.y - gb.y : gb.y - ga.y));
    if (ext > i128(kMaxLinePixels) * U) return out;
    const bool xm = x_major(ga, gb);
    const std::int64_t shift = std::int64_t(width - 1) * (U / 2);  // (width-1)/2 pixels, exact
    if (xm) {
      ga.y -= shift;
      gb.y -= shift;
    } else {
      ga.x -= shift;
      gb.x -= shift;
    }
    replicate_minor(diamond_exit_pixels(ga, gb, bits, lastPixel), xm, width, a, b, out);
    return out;
  }
  std::int64_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (!pixel_index(a.win.x, truncatedBresenham, x0) || !pixel_index(a.win.y, truncatedBresenham, y0) ||
      !pixel_index(b.win.x, truncatedBresenham, x1) || !pixel_index(b.win.y, truncatedBresenham, y1))
    return out;
  if (std::max(x1 > x0 ? x1 - x0 : x0 - x1, y1 > y0 ? y1 - y0 : y0 - y1) > kMaxLinePixels) return out;
  const bool xOnly = change == SlideLineChange::XStepsOnly;
  const bool xm = xOnly || (x1 > x0 ? x1 - x0 : x0 - x1) >= (y1 > y0 ? y1 - y0 : y0 - y1);
  const int lo = (width - 1) / 2;
  std::vector<Pixel> base = algo == LineAlgo::Bresenham ? bresenham_pixels(x0, y0, x1, y1, lastPixel, xOnly)
                                                        : midpoint_pixels(x0, y0, x1, y1, lastPixel);
  for (Pixel& p : base) (xm ? p.y : p.x) -= lo;
  replicate_minor(base, xm, width, a, b, out);
  return out;
}

}  // namespace ff::ref
