// The depth buffer test (GL 2.1 §4.1.6), its mask (§4.2.2) and clear (§4.2.3), twice over: the
// reference's own buffer, which decides the reference image exactly, and the set of values a
// conforming implementation's buffer may hold, which decides where the outcome is determined.
// The second exists because GL fixes neither the depth buffer's precision (§2.11.1: "at least as
// many bits as the depth buffer", whatever that is) nor the last bits of window z (§2.1.1): a
// fragment and a stored value closer than that freedom may compare either way, and those pixels are
// not compared. Identical geometry drawn twice is the exception: GL's invariance rule (Appendix A,
// rule 1: the same commands with the same state give the same fragments) makes the second draw's z
// equal the stored one exactly, so LEQUAL passes and LESS fails, determined.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ref/glenum.h"
#include "ref/outputs.h"

namespace ff::ref {

// The part of a conforming depth buffer's precision the bound assumes: 16 bits, the fewest a
// framebuffer with a depth buffer offers on the platforms the suite runs (the backends report
// GL_DEPTH_BITS; 24 on OSMesa and EGL). A stored value and a fragment value each round by at most
// one step of that grid, so they may meet once closer than 2^-16.
inline constexpr double kDepthQuantum = 1.0 / 65536.0;

struct DepthState {
  bool test = false;         // DEPTH_TEST, initially disabled (Table 6.21)
  gl::Enum func = gl::LESS;  // DEPTH_FUNC, initially LESS
  bool mask = true;          // DEPTH_WRITEMASK, initially TRUE (Table 6.23)
  double clear = 1.0;        // DEPTH_CLEAR_VALUE, initially 1, clamped to [0,1] when given (§4.2.3)
};

// §4.1.6: the fragment passes when its z compares as func says against the stored value. NaN
// compares false under every ordered function, so passes only ALWAYS and NOTEQUAL.
inline bool depth_passes(gl::Enum func, double zf, double zd) {
  switch (func) {
    case gl::NEVER: return false;
    case gl::LESS: return zf < zd;
    case gl::EQUAL: return zf == zd;
    case gl::LEQUAL: return zf <= zd;
    case gl::GREATER: return zf > zd;
    case gl::NOTEQUAL: return !(zf == zd);
    case gl::GEQUAL: return zf >= zd;
    default: return true;  // ALWAYS
  }
}

enum class DepthOutcome : std::uint8_t { Pass, Fail, Either };

// The outcome for any fragment value in [flo, fhi] against any stored value in [dlo, dhi]; exactTie:
// the two are equal by construction (see the file comment). Determined only when every pair agrees,
// so a boundary pair (flo == dhi under LESS) makes it Either; NaN bounds make every ordered test Either.
inline DepthOutcome depth_outcome(gl::Enum func, double flo, double fhi, double dlo, double dhi, bool exactTie) {
  auto of = [](bool b) { return b ? DepthOutcome::Pass : DepthOutcome::Fail; };
  if (func == gl::NEVER) return DepthOutcome::Fail;
  if (func == gl::ALWAYS) return DepthOutcome::Pass;
  if (exactTie) return of(depth_passes(func, 0.5, 0.5));
  const bool below = fhi<dlo, above = flo> dhi;  // false for NaN: undetermined
  switch (func) {
    case gl::LESS:
    case gl::LEQUAL: return below ? DepthOutcome::Pass : above ? DepthOutcome::Fail : DepthOutcome::Either;
    case gl::GREATER:
    case gl::GEQUAL: return above ? DepthOutcome::Pass : below ? DepthOutcome::Fail : DepthOutcome::Either;
    case gl::EQUAL: return below || above ? DepthOutcome::Fail : DepthOutcome::Either;
    default: return below || above ? DepthOutcome::Pass : DepthOutcome::Either;  // NOTEQUAL
  }
}

// One primitive's depth as the test sees it: z at a pixel centre (§3.3 the point's z, §3.4.1 eq. 3.7
// interpolated along the line without perspective correction, §3.5.1 eq. 3.9 the plane through the
// triangle's window vertices), the freedom around it, and the identity key of its geometry (0: none).
struct DepthPrimitive {
  enum Kind : std::uint8_t { Point, Line, Plane } kind = Point;
  double z0 = 0;                                  // Point: z; Line: z at (x0, y0); Plane: z at the window origin
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, z1 = 0;  // Line: its window endpoints
  double dzdx = 0, dzdy = 0;                      // Plane: the gradient
  double slack = 0;                               // |GL's z - this z| may reach this much (window z units)
  std::uint64_t key = 0;

  double z_at(double px, double py) const {
    if (kind == Point) return z0;
    if (kind == Plane) return z0 + dzdx * px + dzdy * py;
    const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0;  // nearest point of the segment
    t = std::clamp(t, 0.0, 1.0);
    return z0 * (1 - t) + z1 * t;
  }
};

// The plane of window triangle (a, b, c), each {x, y, z}: z = z0 + dzdx·x + dzdy·y (§3.5.1 eq. 3.9 is
// barycentric interpolation in window coordinates, which is this plane). A degenerate triangle
// (zero area) rasterizes nothing; its plane is flat at a's z.
inline DepthPrimitive depth_plane(const double a[3], const double b[3], const double c[3]) {
  DepthPrimitive p;
  p.kind = DepthPrimitive::Plane;
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double det = ux * vy - uy * vx;
  if (det != 0 && std::isfinite(det)) {
    p.dzdx = (uz * vy - uy * vz) / det;
    p.dzdy = (ux * vz - uz * vx) / det;
  }
  p.z0 = a[2] - p.dzdx * a[0] - p.dzdy * a[1];
  return p;
}

// 64-bit FNV-1a over raw bytes: the identity key of a primitive's inputs.
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h == 0 ? 1 : h;  // 0 means "no key"
}

class DepthBuffer {
 public:
  DepthBuffer() = default;
  DepthBuffer(int w, int h)
      : w_(w), z_(size_t(w) * h, 1.0), lo_(size_t(w) * h, 1.0), hi_(size_t(w) * h, 1.0), key_(size_t(w) * h, 0) {}

  // §4.2.3: the cleared pixels take the clear value, exactly (0 and 1 are exact at any precision,
  // other values round to the buffer's grid: the freedom is kept).
  void clear(int x, int y, double v) {
    const size_t i = idx(x, y);
    z_[i] = v;
    const bool exact = v == 0.0 || v == 1.0;
    lo_[i] = exact ? v : v - kDepthQuantum;
    hi_[i] = exact ? v : v + kDepthQuantum;
    key_[i] = 0;
  }

  // The reference's own test: whether the fragment passes against its own buffer, which it then
  // updates when mask is set (§4.1.6: a passing fragment's z replaces the stored value).
  bool test_and_write(int x, int y, double zf, const DepthState& s) {
    const size_t i = idx(x, y);
    if (!depth_passes(s.func, zf, z_[i])) return false;
    if (s.mask) z_[i] = zf;
    return true;
  }

  // What a conforming implementation's fragment of p at pixel (x, y) meets.
  DepthOutcome outcome(int x, int y, const DepthPrimitive& p, gl::Enum func) const {
    const size_t i = idx(x, y);
    const double z = p.z_at(x + 0.5, y + 0.5);
    const bool tie = p.key != 0 && key_[i] == p.key;
    return depth_outcome(func, z - p.slack, z + p.slack, lo_[i], hi_[i], tie);
  }

  // After p's fragment at (x, y): `certain` when the implementation surely wrote it (the pixel is one
  // it must produce and the test surely passed), else it may or may not have.
  void update(int x, int y, const DepthPrimitive& p, bool certain) {
    const size_t i = idx(x, y);
    const double z = p.z_at(x + 0.5, y + 0.5);
    if (certain) {
      lo_[i] = z - p.slack, hi_[i] = z + p.slack, key_[i] = p.key;
      return;
    }
    if (key_[i] != 0 && key_[i] == p.key) return;  // the same value whether written or not
    lo_[i] = std::min(lo_[i], z - p.slack), hi_[i] = std::max(hi_[i], z + p.slack), key_[i] = 0;
  }

 private:
  size_t idx(int x, int y) const { return static_cast<size_t>(y) * w_ + x; }
  int w_ = 0;
  std::vector<double> z_, lo_, hi_;  // the reference's value; the interval GL's value lies in
  std::vector<std::uint64_t> key_;   // identity of the geometry that surely wrote the value (0: none)
};

// How a depth-tested primitive's coverage class at a pixel follows from the outcome there: a fragment
// surely rejected writes nothing (MUST-NOT), one that may be rejected at most MAY; `sole` when its
// fragment surely lands and replaces what was there (no blending), so earlier writers no longer count.
struct DepthCap {
  Coverage cls;
  bool sole;
};
inline DepthCap depth_cap(Coverage c, DepthOutcome o, bool blending) {
  if (o == DepthOutcome::Fail) return {Coverage::MustNot, false};
  if (o == DepthOutcome::Either) return {std::min(c, Coverage::May), false};
  return {c, c == Coverage::Must && !blending};
}

}  // namespace ff::ref
