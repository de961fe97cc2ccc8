// `ffconform bench`'s growth curves (bench/bench_extremes.h).
#include "bench/bench_extremes.h"

#include <cmath>
#include <utility>
#include <vector>

#include "ref/clip.h"
#include "ref/lighting.h"
#include "ref/normals.h"
#include "ref/raster_line.h"
#include "ref/scalar.h"
#include "ref/vertex_stage.h"

namespace ff {
namespace {

using nlohmann::json;
using ref::Mpfr;
using ref::Quad;
using ref::Traits;

// ---------------------------------------------------------------------------------------------
// Growth curves at the extremes (each tier against MPFR on the same float inputs).
// ---------------------------------------------------------------------------------------------

// Clipped endpoint of the segment (0.25, 0.1) -> (d, 0.3·d) against x = w: y of the new vertex. With
// fromFar, t is measured from the outside point (the mutant ClipFromFarEndpoint's rule, for contrast).
template <class S>
double clipped_y(double d, bool fromFar = false) {
  ref::PipeVertex<S> a, b;
  a.clip = ref::Vec4<S>(S(0.25f), S(0.1f), S(0), S(1));
  b.clip = ref::Vec4<S>(S(float(d)), S(float(0.3 * d)), S(0), S(1));
  a.eye = a.clip;
  b.eye = b.clip;
  ref::ClipPlanes<S> p;
  if (!ref::clip_line(a, b, p, fromFar)) return NAN;
  return Traits<S>::to_double(b.clip.y / b.clip.w);
}

// (n⊙ĥ)^s through the kernel: directional light (0,0,1,0), infinite viewer, so ĥ = (0,0,1), and the
// normal at angle θ from it with cos θ = nh (a float input, normalised in the tier).
template <class S>
double specular_at(double shin, double nh) {
  ref::LightingState<S> st;
  st.enabled = true;
  st.lights[0].enabled = true;
  st.lights[0].diffuse = ref::Vec4<S>(S(0), S(0), S(0), S(1));
  st.model.ambient = ref::Vec4<S>(S(0), S(0), S(0), S(1));
  st.material[0].specular = ref::Vec4<S>(S(1), S(1), S(1), S(1));
  st.material[0].shininess = S(float(shin));
  ref::LightingInput<S> in;
  in.eyePos = ref::Vec3<S>(S(0), S(0), S(0));
  const double sn = std::sqrt(std::max(0.0, 1 - nh * nh));
  in.normal = ref::normalize(ref::Vec3<S>(S(float(sn)), S(0), S(float(nh))));
  in.material[0] = in.material[1] = &st.material[0];
  auto k = ref::generic_kernel<S>(ref::derive_features(st).kernel_key());
  return Traits<S>::to_double(k(st, in, {}).primary[0].x);
}

// Normalising (0.6, 0, 0.8)·m: the reference's scaled normalize and the naive n/√(n·n) most GL
// implementations use; relative error of the x component.
template <class S>
std::pair<double, double> normalized_x(double m) {
  ref::Vec3<S> n(S(float(0.6 * m)), S(0), S(float(0.8 * m)));
  ref::Vec3<S> a = ref::eye_normal(n, ref::Mat3<S>(S(1)), false, true);
  S len = Traits<S>::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  return {Traits<S>::to_double(a.x), Traits<S>::to_double(n.x / len)};
}

// DDA along a slope-1/3 line of `len` px: largest drift of the accumulated minor coordinate from the
// exact one, and the pixels that differ from the exact-arithmetic DDA (MPFR).
template <class S>
std::pair<double, long> dda_drift(double len, const std::vector<ref::DdaSample<Mpfr>>& exact) {
  ref::WindowVertex<S> a, b;
  a.win = ref::Vec3<S>(S(0.3f), S(0.7f), S(0));
  b.win = ref::Vec3<S>(S(float(0.3 + len)), S(float(0.7 + len / 3)), S(0));
  auto tr = ref::dda_trace(a, b, false);
  double drift = 0;
  long wrong = 0;
  for (size_t i = 0; i < tr.size() && i < exact.size(); ++i) {
    drift = std::max(drift, std::fabs(Traits<S>::to_double(tr[i].minor) - Traits<Mpfr>::to_double(exact[i].minor)));
    wrong += tr[i].x != exact[i].x || tr[i].y != exact[i].y;
  }
  wrong += long(std::max(tr.size(), exact.size()) - std::min(tr.size(), exact.size()));
  return {drift, wrong};
}

template <class F>
json per_tier(F&& f) {
  return {{"float", f(float{})},
          {"double", f(double{})},
          {"long-double", f(static_cast<long double>(0))},
          {"float128", f(Quad{})}};
}

}  // namespace

json growth_section() {
  json g;
  json clip = json::array();
  for (double d : {1e2, 1e4, 1e6, 1e8, 4294967296.0}) {
    const double o = clipped_y<Mpfr>(d);
    json row = {{"far", d}};
    row["err_ndc"] = per_tier([&](auto s) { return std::fabs(clipped_y<decltype(s)>(d) - o); });
    row["far_rule_err_ndc"] = per_tier([&](auto s) { return std::fabs(clipped_y<decltype(s)>(d, true) - o); });
    clip.push_back(row);
  }
  g["clipped_endpoint_vs_far_distance"] = clip;
  json spec = json::array();
  for (double s : {1.0, 16.0, 64.0, 128.0})
    for (double nh : {0.5, 0.999, 1 - std::ldexp(1.0, -20), 1 - std::ldexp(1.0, -24)}) {
      const double o = specular_at<Mpfr>(s, nh);
      json row = {{"shininess", s}, {"n_dot_h", nh}, {"oracle", o}};
      row["err"] = per_tier([&](auto t) { return std::fabs(specular_at<decltype(t)>(s, nh) - o); });
      spec.push_back(row);
    }
  g["specular_vs_shininess_and_ndoth"] = spec;
  json norm = json::array();
  for (double m : {1e-30, 1e-20, 1e-10, 1.0, 1e10, 1e19, 1e20, 1e30}) {
    const double o = normalized_x<Mpfr>(m).first;
    json row = {{"length", m}};
    row["scaled_rel_err"] = per_tier([&](auto t) { return std::fabs(normalized_x<decltype(t)>(m).first - o) / o; });
    row["naive_rel_err"] = per_tier([&](auto t) {
      double v = normalized_x<decltype(t)>(m).second;
      return std::isfinite(v) ? std::fabs(v - o) / o : 1e300;  // NaN/Inf: total loss, shown as 1e300
    });
    norm.push_back(row);
  }
  g["normalize_vs_length"] = norm;
  json dda = json::array();
  for (double len : {64.0, 256.0, 1024.0, 4096.0, 8192.0}) {
    ref::WindowVertex<Mpfr> a, b;
    a.win = ref::Vec3<Mpfr>(Mpfr(0.3f), Mpfr(0.7f), Mpfr(0));
    b.win = ref::Vec3<Mpfr>(Mpfr(float(0.3 + len)), Mpfr(float(0.7 + len / 3)), Mpfr(0));
    auto exact = ref::dda_trace(a, b, false);
    json row = {{"length_px", len}};
    row["drift_px"] = per_tier([&](auto t) { return dda_drift<decltype(t)>(len, exact).first; });
    row["wrong_pixels"] = per_tier([&](auto t) { return dda_drift<decltype(t)>(len, exact).second; });
    dda.push_back(row);
  }
  g["dda_drift_vs_length"] = dda;
  return g;
}

}  // namespace ff
