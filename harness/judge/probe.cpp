#include "harness/judge/probe.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ff {
namespace {

std::string rgba_text(const double* c) {
  std::ostringstream s;
  s << "(" << c[0] << "," << c[1] << "," << c[2] << "," << c[3] << ")";
  return s.str();
}

std::string where(const Probe& p) {
  return p.vertex ? "vertex " + std::to_string(p.x) : "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
}

}  // namespace

std::optional<std::array<double, 4>> probed_value(const Probe& p, const Outputs& o) {
  std::array<double, 4> v{};
  if (!p.vertex) {
    const Image& im = o.image;
    if (p.x < 0 || p.y < 0 || p.x >= im.width || p.y >= im.height || im.rgba.empty()) return std::nullopt;
    const float* px = im.at(p.x, p.y);
    for (int c = 0; c < 4; ++c) v[c] = px[c];
    return v;
  }
  int k = 0;
  for (const OutPrimitive& prim : o.primitives)
    for (const OutVertex& ov : prim.v)
      if (k++ == p.x) {
        for (int c = 0; c < 4; ++c) v[c] = ov.color[c];
        return v;
      }
  return std::nullopt;
}

std::string probe_mismatch(const Probe& p, const Outputs& o) {
  const auto v = probed_value(p, o);
  if (!v) return p.vertex ? "has no vertex " + std::to_string(p.x) : "has no pixel " + where(p);
  double worst = 0;
  for (int c = 0; c < 4; ++c) {
    const double d = std::fabs((*v)[c] - double(p.rgba[c]));
    worst = std::isnan(d) ? INFINITY : std::max(worst, d);  // NaN never matches
  }
  if (worst <= p.tolerance) return "";
  const double want[4] = {p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]};
  std::ostringstream s;
  s << rgba_text(v->data()) << " vs expected " << rgba_text(want) << ", " << (worst - p.tolerance)
    << " beyond tolerance " << p.tolerance;
  return s.str();
}

void compare_probes(const Scene& scene, const Outputs& ref, const Outputs& actual, CompareResult& out) {
  out.probe = LayerResult{};
  out.probe.ran = true;
  std::string refText, glText;
  long refFails = 0, glFails = 0;
  for (const Probe& p : scene.probes) {
    const std::string head = "@probe line " + std::to_string(p.line) + " (" + p.reason + ") at " + where(p) + ": ";
    if (const std::string m = probe_mismatch(p, ref); !m.empty())
      ++refFails, refText += (refText.empty() ? "" : "; ") + head + "reference " + m;
    if (const std::string m = probe_mismatch(p, actual); !m.empty())
      ++glFails, glText += (glText.empty() ? "" : "; ") + head + "GL " + m;
  }
  out.probe.failures = refFails + glFails;
  out.probe.pass = out.probe.failures == 0;
  const std::string n = std::to_string(scene.probes.size());
  if (out.probe.pass) {
    out.probe.summary = n + " probe(s) met by the reference and GL";
    return;
  }
  out.probe.summary = refFails ? "reference FAIL: " + std::to_string(refFails) + " of " + n +
                                     " probe(s) missed by the reference (the reference disagrees with the case's "
                                     "own expectation): " + refText
                               : "";
  if (glFails)
    out.probe.summary += (refFails ? "; " : "") + std::string("probe FAIL: ") + std::to_string(glFails) + " of " + n +
                         " probe(s) missed by GL: " + glText;
}

}  // namespace ff
