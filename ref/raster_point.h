// Aliased point rasterization (GL 2.1 §3.3.1), and the slide's ROUND(x) placement as a variant.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "ref/exact.h"
#include "ref/variant.h"
#include "ref/vertex.h"

namespace ff::ref {

struct Pixel {
  int x, y;
  friend bool operator==(const Pixel&, const Pixel&) = default;
  friend auto operator<=>(const Pixel&, const Pixel&) = default;
};

// Largest point size rasterized (GL clamps to ALIASED_POINT_SIZE_RANGE; this bounds the output).
inline constexpr int kMaxPointSize = 2048;

// §3.3.1: the size is rounded to the nearest integer (a .5 rounds up), and 0 becomes 1; NaN or
// negative sizes (a GL error earlier) also give 1.

// floor(c + 1/2), exactly: c + 0.5 would round in the tier (0.49999997f + 0.5f is 1.0f).
template <class S>
bool floor_plus_half(const S& c, std::int64_t& out) {
  std::int64_t f = 0;
  if (!floor_to_int(c, f)) return false;
  out = (c - tier_floor(c)) >= S(0.5) ? f + 1 : f;  // c - floor(c) is exact; a tie (.5) rounds up
  return true;
}

// §3.3.1: the size is rounded to the nearest integer (a .5 rounds up), and 0 becomes 1; NaN or
// negative sizes (a GL error earlier) also give 1.
template <class S>
int rounded_point_size(const S& size) {
  std::int64_t r = 0;
  if (!floor_plus_half(size, r) || r < 1) return 1;
  return r > kMaxPointSize ? kMaxPointSize : static_cast<int>(r);
}

// Lowest pixel index covered along one axis. §3.3.1: an odd size s is centred on floor(c) + 1/2, so
// covers floor(c) - (s-1)/2 …; an even size is centred on the pixel corner floor(c + 1/2), so covers
// floor(c + 1/2) - s/2 …. A coordinate exactly on a pixel edge belongs to the pixel above/right
// (floor). Round (slide: ROUND(x) = (int)(x + 0.5), pixel centres taken at integers): the centre
// pixel is (int)(c + 0.5), truncation toward zero as in C, and the square is placed as for odd sizes.
template <class S>
bool point_low_index(const S& c, int s, PointRule rule, std::int64_t& lo) {
  std::int64_t f = 0;
  if (rule == PointRule::Round) {
    if (!floor_plus_half(c, f)) return false;
    S fl = tier_floor(c);
    bool integral = (c - fl) == S(0.5);    // c + 0.5 is an integer: truncation and floor agree
    if (c < S(-0.5) && !integral) f += 1;  // (int) truncates toward zero for negative c + 0.5
    lo = f - (s - 1) / 2;
    return true;
  }
  if (s % 2 == 1) {
    if (!floor_to_int(c, f)) return false;
    lo = f - (s - 1) / 2;
  } else {
    if (!floor_plus_half(c, f)) return false;
    lo = f - s / 2;
  }
  return true;
}

// A half-open pixel rectangle [x0, x1) × [y0, y1): the framebuffer a rasterizer's loops are clamped
// to. The default holds every pixel index an int can name.
struct PixelBox {
  std::int64_t x0 = INT32_MIN, y0 = INT32_MIN, x1 = INT32_MAX, y1 = INT32_MAX;
};

// The point's s×s square [lx, lx+s) × [ly, ly+s) intersected with `box`; false when NaN/Inf or
// |coordinate| > 2^40 (no fragments) or the intersection is empty.
template <class S>
bool point_square(const Vec3<S>& win, int s, PointRule rule, const PixelBox& box, PixelBox& sq) {
  std::int64_t lx = 0, ly = 0;
  if (!point_low_index(win.x, s, rule, lx) || !point_low_index(win.y, s, rule, ly)) return false;
  sq = {std::max(lx, box.x0), std::max(ly, box.y0), std::min(lx + s, box.x1), std::min(ly + s, box.y1)};
  return sq.x0 < sq.x1 && sq.y0 < sq.y1;
}

// The s×s square of fragments of a point at window position `win` (z is carried by the caller),
// only those inside `box` (so a 2048-pixel point costs at most the framebuffer's area).
// NaN/Inf or |coordinate| > 2^40: no fragments. Order: rows bottom to top, left to right.
template <class S>
std::vector<Pixel> rasterize_point(const Vec3<S>& win, S size, PointRule rule, const PixelBox& box) {
  PixelBox sq;
  if (!point_square(win, rounded_point_size(size), rule, box, sq)) return {};
  std::vector<Pixel> out;
  out.reserve(static_cast<size_t>((sq.x1 - sq.x0) * (sq.y1 - sq.y0)));
  for (std::int64_t j = sq.y0; j < sq.y1; ++j)
    for (std::int64_t i = sq.x0; i < sq.x1; ++i) out.push_back({static_cast<int>(i), static_cast<int>(j)});
  return out;
}

template <class S>
std::vector<Pixel> rasterize_point(const Vec3<S>& win, S size, PointRule rule) {
  return rasterize_point(win, size, rule, PixelBox{});
}

}  // namespace ff::ref
