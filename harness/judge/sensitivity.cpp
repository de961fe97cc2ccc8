#include "harness/judge/sensitivity.h"

#include <cmath>
#include <cstdio>

#include "harness/judge/compare.h"

namespace ff {
namespace {

// Moves v by `amount` towards the middle of [0, 1], so the moved value stays one a GL could output.
double nudge01(double v, double amount) { return v >= 0.5 ? v - amount : v + amount; }

std::string what(const char* item, double from, double to) {
  char b[160];
  std::snprintf(b, sizeof b, "%s %.9g -> %.9g", item, from, to);
  return b;
}

// The first pixel (scan order from the bottom row) covered in the image whose class is `want`
// (and, with `soleWriter`, that one primitive alone may write); -1 when there is none.
long first_pixel(const Outputs& out, const float clear[4], Coverage want, bool soleWriter) {
  const Image& im = out.image;
  const size_t n = static_cast<size_t>(im.width) * im.height;
  if (out.coverage.size() != n || im.rgba.size() != n * 4) return -1;
  for (size_t i = 0; i < n; ++i) {
    if (out.coverage[i] != want || !pixel_covered(&im.rgba[i * 4], clear)) continue;
    if (soleWriter && !(out.writers.size() == n && out.writers[i] == 1)) continue;
    return static_cast<long>(i);
  }
  return -1;
}

}  // namespace

bool is_sensitivity_mutant(ref::Mutant m) {
  for (ref::Mutant s : ref::kSensitivityMutants)
    if (s == m) return true;
  return false;
}

const char* sensitivity_layer(ref::Mutant m) {
  switch (m) {
    case ref::Mutant::SensePixelColor: return "color";
    case ref::Mutant::SensePixelRemoved: return "coverage";
    default: return "vertices";
  }
}

std::string apply_sensitivity(ref::Mutant m, const Scene& s, Outputs& out) {
  float clear[4];
  scene_clear_color(s, clear);
  const bool vertexMutant =
      m == ref::Mutant::SenseVertexColor || m == ref::Mutant::SenseWindowXY || m == ref::Mutant::SenseWindowZ;
  if (vertexMutant) {
    if (out.primitives.empty() || out.primitives[0].v.empty()) return "";
    OutVertex& v = out.primitives[0].v[0];
    if (m == ref::Mutant::SenseVertexColor) {
      const double from = v.color[0];
      v.color[0] = nudge01(from, kSenseColor);
      return what("first vertex r", from, v.color[0]);
    }
    if (m == ref::Mutant::SenseWindowXY) {
      const double from = v.x;
      v.x += kSenseWindowXY;
      return what("first vertex window x", from, v.x);
    }
    const double from = v.z;
    v.z = nudge01(from, kSenseWindowZ);
    return what("first vertex window z", from, v.z);
  }
  if (m == ref::Mutant::SensePixelColor) {
    // A pixel the colour layer compares: covered, one writer; MUST first, then NEAR/MAY line pixels.
    long i = -1;
    for (Coverage c : {Coverage::Must, Coverage::Near, Coverage::May})
      if (i < 0) i = first_pixel(out, clear, c, true);
    if (i < 0) return "";
    float& ch = out.image.rgba[static_cast<size_t>(i) * 4];
    const double from = ch;
    ch = static_cast<float>(nudge01(from, kSenseColor));
    const std::string at = std::to_string(i % out.image.width) + "," + std::to_string(i / out.image.width);
    return what(("pixel " + at + " r").c_str(), from, ch);
  }
  if (m == ref::Mutant::SensePixelRemoved) {
    // A pixel some fragment must reach: MUST first, else a NEAR (line) pixel.
    long i = first_pixel(out, clear, Coverage::Must, false);
    const char* cls = "MUST";
    if (i < 0) i = first_pixel(out, clear, Coverage::Near, false), cls = "NEAR";
    if (i < 0) return "";
    for (int c = 0; c < 4; ++c) out.image.rgba[static_cast<size_t>(i) * 4 + c] = clear[c];
    return std::string(cls) + " pixel " + std::to_string(i % out.image.width) + "," +
           std::to_string(i / out.image.width) + " removed";
  }
  return "";
}

}  // namespace ff
