// `ffconform bench` (docs/bench.md): in one run, on the same scenes, per precision tier —
//   ns per lit vertex (kernels, specialised and generic; the whole reference pipeline), ns per line
//   pixel per LineAlgo, clipped segments per second; the error of each tier against the MPFR oracle
//   per term (colour per channel, window x/y, clipped endpoint) as max and 99.9th percentile, in float
//   ULPs and in 1/255; the SIMD tier and llvmpipe's fast path (vertex arrays), which every llvmpipe ratio
//   uses (harness/bench_simd.cpp); llvmpipe's harness path (immediate mode, two passes); growth curves. Writes a
//   console table, bench.json and bench.svg (time against error, the Pareto front per tier) under --out.
#include "bench/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "harness/base/atomic_file.h"
#include "bench/bench_anchor.h"
#include "bench/bench_extremes.h"
#include "harness/play/backend_spec.h"
#include "bench/bench_phong.h"
#include "harness/case/parser.h"
#include "harness/play/ref_context.h"
#include "harness/worker/worker.h"
#include "ref/clip.h"
#include "ref/cohen_sutherland.h"
#include "ref/raster_line.h"
#include "ref/vertex_stage.h"

namespace ff {
namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;
using ref::Mpfr;
using ref::Quad;
using ref::Traits;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using Opts = BenchOptions;

// Runs f (which processes `items` items) until minTime has passed; seconds per item.
template <class F>
double time_per_item(F&& f, double items, double minTime) {
  f();  // warm-up
  size_t reps = 0;
  const auto t0 = Clock::now();
  do {
    f();
    ++reps;
  } while (since(t0) < minTime);
  return since(t0) / (double(reps) * items);
}

// Error samples -> max and 99.9th percentile.
struct Stat {
  double max = 0, p999 = 0;
  size_t n = 0;
};
Stat stat_of(std::vector<double> v) {
  Stat s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.max = v.back();
  s.p999 = v[std::min(v.size() - 1, size_t(std::ceil(0.999 * double(v.size()))) - 1)];
  return s;
}
// One float ULP at the value's magnitude (2^-24 relative, 2^-149 at zero): the unit GL's float32 has.
double float_ulp(double ref) {
  float f = float(std::fabs(ref));
  return double(std::nextafter(f, INFINITY)) - double(f);
}
json stat_json(const Stat& s, double ulpScale) {
  return {{"max", s.max},
          {"p999", s.p999},
          {"n", s.n},
          {"max_lsb255", s.max * 255},
          {"p999_lsb255", s.p999 * 255},
          {"max_float_ulp", s.max / ulpScale}};
}

const char* kTierNames[] = {
#define FF_X(id, name) name,
    FF_TIERS(FF_X)
#undef FF_X
};

// ---------------------------------------------------------------------------------------------
// Lighting kernels: time and per-channel error against the MPFR kernel on the same inputs.
// ---------------------------------------------------------------------------------------------

template <class S>
std::vector<double> kernel_colors(const LightRig& rig, const std::vector<RigVertex>& vs, bool spec) {
  const auto st = rig_state<S>(rig);
  const auto in = rig_inputs<S>(vs, st);
  const std::uint32_t key = ref::derive_features(st).kernel_key();
  ref::LightKernel<S> k = spec ? ref::specialised_kernel<S>(key) : ref::generic_kernel<S>(key);
  std::vector<double> c;
  c.reserve(vs.size() * 3);
  for (const auto& v : in) {
    auto lit = k(st, v, {});
    for (int ch = 0; ch < 3; ++ch) c.push_back(Traits<S>::to_double((&lit.primary[0].x)[ch]));
  }
  return c;
}

template <class S>
double kernel_time(const LightRig& rig, const std::vector<RigVertex>& vs, bool spec, double minTime) {
  const auto st = rig_state<S>(rig);
  const auto in = rig_inputs<S>(vs, st);
  const std::uint32_t key = ref::derive_features(st).kernel_key();
  ref::LightKernel<S> k = spec ? ref::specialised_kernel<S>(key) : ref::generic_kernel<S>(key);
  volatile double sink = 0;
  return time_per_item(
      [&] {
        S acc = S(0);
        for (const auto& v : in) acc += k(st, v, {}).primary[0].x;
        sink = sink + Traits<S>::to_double(acc);
      },
      double(in.size()), minTime);
}

template <class S>
json kernel_row(const LightRig& rig, const std::vector<RigVertex>& vs, const std::vector<double>& oracle, const Opts& o,
                bool hardware) {
  json row;
  const int nTime = hardware ? int(vs.size()) : std::min<int>(int(vs.size()), o.quick ? 50 : 400);
  std::vector<RigVertex> tv(vs.begin(), vs.begin() + nTime);
  row["generic_ns"] = kernel_time<S>(rig, tv, false, o.minTime()) * 1e9;
  auto gen = kernel_colors<S>(rig, vs, false);
  if (hardware) {
    row["specialised_ns"] = kernel_time<S>(rig, tv, true, o.minTime()) * 1e9;
    auto spe = kernel_colors<S>(rig, vs, true);
    row["bit_identical"] = std::memcmp(gen.data(), spe.data(), gen.size() * sizeof(double)) == 0;
    row["speedup"] = row["generic_ns"].get<double>() / row["specialised_ns"].get<double>();
  }
  std::vector<double> err, ulps;
  for (size_t i = 0; i < gen.size(); ++i) {
    err.push_back(std::fabs(gen[i] - oracle[i]));
    ulps.push_back(err.back() / float_ulp(oracle[i]));
  }
  Stat e = stat_of(err), u = stat_of(ulps);
  row["color_err"] = {
      {"max", e.max},           {"p999", e.p999},          {"max_lsb255", e.max * 255}, {"p999_lsb255", e.p999 * 255},
      {"max_float_ulp", u.max}, {"p999_float_ulp", u.p999}};
  return row;
}

json lighting_section(const Opts& o) {
  json out = json::array();
  const int n = o.quick ? 256 : 4096;
  const auto vs = rig_vertices(n);
  for (LightScenario sc :
       {LightScenario::DiffuseDirectional, LightScenario::FullSpecular, LightScenario::SpotAttenuated})
    for (int lights : {1, 2, 8}) {
      LightRig rig{sc, lights};
      auto oracle = kernel_colors<Mpfr>(rig, vs, false);
      json r = {{"scenario", scenario_name(sc)}, {"lights", lights}, {"vertices", n}};
      r["tiers"]["float"] = kernel_row<float>(rig, vs, oracle, o, true);
      r["tiers"]["double"] = kernel_row<double>(rig, vs, oracle, o, true);
      r["tiers"]["long-double"] = kernel_row<long double>(rig, vs, oracle, o, true);
      r["tiers"]["float128"] = kernel_row<Quad>(rig, vs, oracle, o, false);
      r["tiers"]["mpfr"] = {
          {"generic_ns", kernel_time<Mpfr>(rig, std::vector<RigVertex>(vs.begin(), vs.begin() + (o.quick ? 20 : 100)),
                                           false, o.minTime()) *
                             1e9}};
      out.push_back(r);
    }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Whole-pipeline scenes through run_reference: time per vertex, window x/y and clipped-endpoint errors.
// ---------------------------------------------------------------------------------------------

std::string clip_scene_text(int n) {
  // Lines from inside the view volume to far outside (up to 8x the volume), in random directions.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> in(-0.9f, 0.9f), out(-8.0f, 8.0f);
  std::string t = "@size 64 64\nMatrixMode PROJECTION\nOrtho -1 1 -1 1 -10 10\nMatrixMode MODELVIEW\nBegin LINES\n";
  char b[128];
  for (int i = 0; i < n; ++i) {
    float ox = out(rng), oy = out(rng);
    if (std::fabs(ox) < 1.5f) ox = ox < 0 ? ox - 1.5f : ox + 1.5f;
    std::snprintf(b, sizeof b, "Color 1 0 0\nVertex %a %a\nColor 0 0 1\nVertex %a %a\n", double(in(rng)),
                  double(in(rng)), double(ox), double(oy));
    t += b;
  }
  return t + "End\n";
}

struct PipeErr {
  std::vector<double> xy, color, clipXY;
};

// Per-vertex errors of `a` against the oracle `o`; `prefix`: compare the common leading primitives
// (a bigger scene whose first primitives are the oracle's scene), else only equal-length outputs.
void collect_errors(const Outputs& a, const Outputs& o, PipeErr& e, bool prefix = false) {
  if (!prefix && a.primitives.size() != o.primitives.size()) return;
  for (size_t i = 0; i < std::min(a.primitives.size(), o.primitives.size()); ++i)
    for (size_t j = 0; j < a.primitives[i].v.size() && j < o.primitives[i].v.size(); ++j) {
      const OutVertex &u = a.primitives[i].v[j], &w = o.primitives[i].v[j];
      double dxy = std::max(std::fabs(u.x - w.x), std::fabs(u.y - w.y));
      (a.primitives[i].kind == PrimKind::Line && j == 1 ? e.clipXY : e.xy).push_back(dxy);
      for (int k = 0; k < 4; ++k) e.color.push_back(std::fabs(u.color[k] - w.color[k]));
    }
}

json pipeline_section(const Opts& o, double& floatNsPerVertex, const Scene& lit, const Outputs& litOracle) {
  json out;
  Scene clip = parse_case_text(clip_scene_text(o.quick ? 200 : 2000), "bench/clip.case");
  RefOptions mo;
  mo.tier = Tier::Mpfr;
  Outputs clipOracle = run_reference(clip, mo).out;
  int nVerts = 0;
  for (const Call& c : lit.calls) nVerts += c.op == Op::Vertex;
  for (Tier t : {Tier::Float, Tier::Double, Tier::LongDouble, Tier::Float128, Tier::Mpfr, Tier::SimdFloat}) {
    RefOptions ro;
    ro.tier = t;
    json r;
    RefRun run;
    double sec = time_per_item([&] { run = run_reference(lit, ro); }, nVerts, t == Tier::Mpfr ? 0 : o.minTime());
    r["ns_per_vertex"] = sec * 1e9;
    if (t == Tier::Float) floatNsPerVertex = sec * 1e9;
    PipeErr e;
    collect_errors(run.out, litOracle, e);
    collect_errors(run_reference(clip, ro).out, clipOracle, e);
    const double pxUlp = std::ldexp(1.0, -24) * 64;  // a float ULP of a 64-px window coordinate
    r["window_xy_err_px"] = stat_json(stat_of(e.xy), pxUlp);
    r["clipped_endpoint_err_px"] = stat_json(stat_of(e.clipXY), pxUlp);
    r["color_err"] = stat_json(stat_of(e.color), std::ldexp(1.0, -24));
    out[std::string(tier_name(t))] = r;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Lines and clipping throughput.
// ---------------------------------------------------------------------------------------------

template <class S>
json line_rows(const Opts& o) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 512), d(-200, 200);
  std::vector<std::pair<ref::WindowVertex<S>, ref::WindowVertex<S>>> lines(256);
  for (auto& l : lines) {
    l.first.win = ref::Vec3<S>(S(float(u(rng))), S(float(u(rng))), S(0));
    l.second.win = ref::Vec3<S>(S(float(Traits<S>::to_double(l.first.win.x) + d(rng))),
                                S(float(Traits<S>::to_double(l.first.win.y) + d(rng))), S(0));
  }
  json r;
  for (auto [algo, name] : {std::pair{ref::LineAlgo::DiamondExit, "diamond-exit"},
                            {ref::LineAlgo::Bresenham, "bresenham"},
                            {ref::LineAlgo::Midpoint, "midpoint"},
                            {ref::LineAlgo::DDA, "dda"}}) {
    size_t pixels = 0;
    for (auto& l : lines) pixels += ref::rasterize_line(l.first, l.second, 1, 8, algo).size();
    double s = time_per_item(
        [&] {
          for (auto& l : lines) {
            auto f = ref::rasterize_line(l.first, l.second, 1, 8, algo);
            if (f.size() == 7777777) std::abort();
          }
        },
        double(pixels), o.minTime());
    r[name] = {{"ns_per_pixel", s * 1e9}};
  }
  std::uniform_real_distribution<double> c(-3, 3);
  std::vector<std::array<S, 4>> segs(1024);
  for (auto& s : segs) s = {S(float(c(rng))), S(float(c(rng))), S(float(c(rng))), S(float(c(rng)))};
  ref::ClipPlanes<S> planes;
  volatile int kept = 0;
  double hs = time_per_item(
      [&] {
        for (auto& s : segs) {
          ref::PipeVertex<S> a, b;
          a.clip = ref::Vec4<S>(s[0], s[1], S(0), S(1));
          b.clip = ref::Vec4<S>(s[2], s[3], S(0), S(1));
          a.eye = a.clip;
          b.eye = b.clip;
          kept = kept + ref::clip_line(a, b, planes);
        }
      },
      double(segs.size()), o.minTime());
  double cs = time_per_item(
      [&] {
        for (auto& s : segs) {
          ref::Segment2<S> out{};
          kept = kept + ref::cohen_sutherland<S>({s[0], s[1], s[2], s[3]}, S(-1), S(-1), S(1), S(1), out);
        }
      },
      double(segs.size()), o.minTime());
  r["clip_line_segments_per_s"] = 1 / hs;
  r["cohen_sutherland_segments_per_s"] = 1 / cs;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Mesa (llvmpipe through OSMesa, in a worker process).
// ---------------------------------------------------------------------------------------------

json mesa_section(const Opts&, const LightRig& rig, int n, double refFloatNs, const Outputs& oracle) {
  json m;
  BackendSpec be = parse_backend("osmesa:llvmpipe");
  auto run = [&](int verts, const std::string& tag, WorkerResult* keep) {
    Scene s = parse_case_text(rig_case_text(rig, verts), "bench/" + tag + ".case");
    if (verts == 0) {  // no draw at all: context creation and the two passes' fixed cost
      s.calls.erase(std::remove_if(s.calls.begin(), s.calls.end(),
                                   [](const Call& c) {
                                     return c.op == Op::Begin || c.op == Op::End || c.op == Op::Vertex ||
                                            c.op == Op::Normal;
                                   }),
                    s.calls.end());
    }
    WorkerResult r = run_in_worker(s, be, 120);
    if (r.status != WorkerStatus::Ok)
      throw std::runtime_error(std::string("worker: ") + to_string(r.status) + " " + r.message);
    double sec = r.seconds;
    if (keep) *keep = std::move(r);
    return sec;
  };
  try {
    // Best of 3 for the small scenes (fork and context creation are noisy), one run for the big one.
    auto best = [&](int verts, const std::string& tag) {
      double b = 1e9;
      for (int i = 0; i < 3; ++i) b = std::min(b, run(verts, tag, nullptr));
      return b;
    };
    const double t0 = best(0, "mesa_empty"), t1 = best(1, "mesa_one");
    WorkerResult big;
    const double tn = run(n, "mesa_big", &big);
    const double steady = (tn - t1) / double(n - 1);
    m = {{"backend", be.label()},
         {"vertices", n},
         {"empty_s", t0},
         {"one_vertex_s", t1},
         {"big_s", tn},
         {"first_draw_jit_s", t1 - t0},
         {"steady_ns_per_vertex", steady * 1e9},
         {"path",
          "harness: immediate-mode calls, a feedback pass and a render pass (not a fast program's path; "
          "the llvmpipe ratios use llvmpipe_fast)"},
         {"method",
          "worker wall times of a no-draw, a 1-vertex and an n-vertex scene of the same state: "
          "JIT = T1 - T0, steady = (Tn - T1)/(n - 1); each includes Mesa's two passes (feedback + render)"},
         {"reference_float_ns_per_vertex", refFloatNs}};
    for (const auto& kv : big.out.info)
      if (kv.first == "GL_RENDERER") m["renderer"] = kv.second;
    PipeErr e;
    collect_errors(big.out, oracle, e, true);
    m["color_err"] = stat_json(stat_of(e.color), std::ldexp(1.0, -24));
    m["window_xy_err_px"] = stat_json(stat_of(e.xy), std::ldexp(1.0, -24) * 64);
    m["compared_vertices"] = e.xy.size();
  } catch (const std::exception& ex) {
    m = {{"error", ex.what()}};
  }
  return m;
}

// ---------------------------------------------------------------------------------------------
// Machine peak, console table, SVG.
// ---------------------------------------------------------------------------------------------

json machine_section() {
  json m;
  std::ifstream f("/proc/cpuinfo");
  std::string line, model, flags;
  double mhz = 0;
  while (std::getline(f, line)) {
    auto val = [&] { return line.substr(line.find(':') + 2); };
    if (model.empty() && line.rfind("model name", 0) == 0) model = val();
    if (!mhz && line.rfind("cpu MHz", 0) == 0) mhz = std::stod(val());
    if (flags.empty() && line.rfind("flags", 0) == 0) {
      flags = " ";
      flags += val();
      flags += " ";
    }
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const bool avx512 = flags.find(" avx512f ") != std::string::npos, fma = flags.find(" fma ") != std::string::npos;
  // SP FLOP/cycle/core: 2 FMA pipes × lanes × 2 (an FMA is 2 FLOP): 64 with 512-bit pipes, 32 with AVX2+FMA.
  const double perCycle = avx512 ? 64 : (fma ? 32 : 16);
  m = {{"cpu", model},
       {"cores", cores},
       {"mhz", mhz},
       {"avx512f", avx512},
       {"fma", fma},
       {"sp_flop_per_cycle_core", perCycle},
       {"peak_sp_gflops", perCycle * mhz * 1e-3 * cores},
       {"peak_sp_gflops_avx2", 32 * mhz * 1e-3 * cores},
       {"note", "peak assumes 2 FMA pipes of the widest vector ISA at the nominal clock; a VM's clock may differ"}};
  return m;
}

void print_tables(const json& j) {
  std::printf("\n== lighting kernels: ns per lit vertex (error vs MPFR: max, in 1/255 and float ULPs) ==\n");
  std::printf("%-20s %2s  %-11s %9s %9s %6s %4s  %10s %10s\n", "scenario", "L", "tier", "special", "generic", "x",
              "bit=", "max/255", "max ulp");
  for (const auto& r : j["lighting"]) {
    for (const char* t : kTierNames) {
      const json& x = r["tiers"][t];
      auto g = [&](const char* k) { return x.contains(k) ? x[k].get<double>() : NAN; };
      std::printf("%-20s %2d  %-11s %9.1f %9.1f %6.2f %4s  %10.3g %10.3g\n", r["scenario"].get<std::string>().c_str(),
                  r["lights"].get<int>(), t, g("specialised_ns"), g("generic_ns"), g("speedup"),
                  x.contains("bit_identical") ? (x["bit_identical"].get<bool>() ? "yes" : "NO") : "-",
                  x.contains("color_err") ? x["color_err"]["max_lsb255"].get<double>() : NAN,
                  x.contains("color_err") ? x["color_err"]["max_float_ulp"].get<double>() : NAN);
    }
  }
  std::printf("\n== whole reference pipeline (lit points + clipped lines), error vs MPFR ==\n");
  std::printf("%-11s %10s %12s %12s %12s %12s\n", "tier", "ns/vertex", "colour max", "colour p999", "win xy max",
              "clip xy max");
  for (const char* t : kTierNames) {
    const json& x = j["pipeline"][t];
    std::printf("%-11s %10.1f %12.3g %12.3g %12.3g %12.3g\n", t, x["ns_per_vertex"].get<double>(),
                x["color_err"]["max"].get<double>(), x["color_err"]["p999"].get<double>(),
                x["window_xy_err_px"]["max"].get<double>(), x["clipped_endpoint_err_px"]["max"].get<double>());
  }
  std::printf("\n== lines: ns per pixel; clipping: segments/s ==\n");
  for (const char* t : {"float", "double"}) {
    const json& x = j["lines"][t];
    std::printf(
        "%-7s diamond %.2f  bresenham %.2f  midpoint %.2f  dda %.2f ns/px   clip_line %.3g/s  cohen-sutherland "
        "%.3g/s\n",
        t, x["diamond-exit"]["ns_per_pixel"].get<double>(), x["bresenham"]["ns_per_pixel"].get<double>(),
        x["midpoint"]["ns_per_pixel"].get<double>(), x["dda"]["ns_per_pixel"].get<double>(),
        x["clip_line_segments_per_s"].get<double>(), x["cohen_sutherland_segments_per_s"].get<double>());
  }
  if (j.contains("mesa")) {
    const json& m = j["mesa"];
    std::printf("\n== Mesa ==\n");
    if (m.contains("error"))
      std::printf("unavailable: %s\n", m["error"].get<std::string>().c_str());
    else
      std::printf(
          "harness path (immediate mode, feedback + render pass; no ratio uses it): %s, %d vertices: first "
          "draw (JIT) %.1f ms, steady %.1f ns/vertex; Mesa colour err max %.3g (%.3g/255)\n",
          m.value("renderer", m["backend"].get<std::string>()).c_str(), m["vertices"].get<int>(),
          m["first_draw_jit_s"].get<double>() * 1e3, m["steady_ns_per_vertex"].get<double>(),
          m["color_err"]["max"].get<double>(), m["color_err"]["max_lsb255"].get<double>());
  }
  print_simd_tables(j);
  std::printf("\n== targets ==\n");
  for (const auto& [k, v] : j["targets"].items()) std::printf("%-40s %s\n", k.c_str(), v.dump().c_str());
  std::printf("\n== growth at the extremes (abs error vs MPFR) ==\n");
  for (const auto& r : j["growth"]["clipped_endpoint_vs_far_distance"])
    std::printf("clip far=%-10.3g float %.3g  double %.3g   (far-endpoint rule: float %.3g)\n", r["far"].get<double>(),
                r["err_ndc"]["float"].get<double>(), r["err_ndc"]["double"].get<double>(),
                r["far_rule_err_ndc"]["float"].get<double>());
  for (const auto& r : j["growth"]["specular_vs_shininess_and_ndoth"])
    std::printf("spec s=%-5g n.h=%-12.9g float %.3g  double %.3g\n", r["shininess"].get<double>(),
                r["n_dot_h"].get<double>(), r["err"]["float"].get<double>(), r["err"]["double"].get<double>());
  for (const auto& r : j["growth"]["normalize_vs_length"])
    std::printf("normalize |n|=%-8.3g scaled float %.3g  naive float %.3g  naive double %.3g\n",
                r["length"].get<double>(), r["scaled_rel_err"]["float"].get<double>(),
                r["naive_rel_err"]["float"].get<double>(), r["naive_rel_err"]["double"].get<double>());
  for (const auto& r : j["growth"]["dda_drift_vs_length"])
    std::printf("dda len=%-6g float drift %.3g px, %ld wrong px; double drift %.3g px, %ld wrong\n",
                r["length_px"].get<double>(), r["drift_px"]["float"].get<double>(),
                r["wrong_pixels"]["float"].get<long>(), r["drift_px"]["double"].get<double>(),
                r["wrong_pixels"]["double"].get<long>());
}

// Time against error per tier (log-log), the Pareto front drawn through the non-dominated points.
std::string pareto_svg(const json& j) {
  struct P {
    std::string label;
    double ns, err;
  };
  std::vector<P> pts;
  for (const char* t : kTierNames) {
    const json& x = j["pipeline"][t];
    pts.push_back({t, x["ns_per_vertex"].get<double>(), std::max(1e-40, x["color_err"]["max"].get<double>())});
  }
  pts.push_back({"mpfr (oracle, 0)", j["pipeline"]["mpfr"]["ns_per_vertex"].get<double>(), 1e-40});
  pts.erase(pts.begin() + 4);  // the oracle's error is 0 by definition: plotted at the floor instead
  const json& sf = j["pipeline"]["simd-float"];
  pts.push_back(
      {"simd-float", sf["ns_per_vertex"].get<double>(), std::max(1e-40, sf["color_err"]["max"].get<double>())});
  // llvmpipe: its fast path's time on the same rig (LP_NUM_THREADS=1), its colour error from the harness run.
  if (j.contains("mesa") && j["mesa"].contains("color_err") && j.contains("llvmpipe_fast"))
    for (const auto& r : j["llvmpipe_fast"]["rigs"])
      if (r["rig"] == "spot-attenuated x8" && r["LP_NUM_THREADS"] == "1" && r.contains("ns_per_vertex"))
        pts.push_back({"llvmpipe", r["ns_per_vertex"].get<double>(),
                       std::max(1e-40, j["mesa"]["color_err"]["max"].get<double>())});
  const double W = 640, H = 420, L = 70, R = 20, T = 30, B = 50;
  double x0 = 1e9, x1 = 0, y0 = 1e9, y1 = 0;
  for (auto& p : pts) {
    x0 = std::min(x0, p.ns);
    x1 = std::max(x1, p.ns);
    y0 = std::min(y0, p.err);
    y1 = std::max(y1, p.err);
  }
  x0 = std::floor(std::log10(x0));
  x1 = std::ceil(std::log10(x1)) + 0.01;
  y0 = std::floor(std::log10(y0));
  y1 = std::ceil(std::log10(y1)) + 0.01;
  auto X = [&](double v) { return L + (std::log10(v) - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double v) { return H - B - (std::log10(v) - y0) / (y1 - y0) * (H - T - B); };
  std::string s;
  char b[512];
  std::snprintf(b, sizeof b,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" font-family=\"sans-serif\" "
                "font-size=\"12\">\n",
                W, H);
  s += b;
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::snprintf(
      b, sizeof b,
      "<text x=\"%g\" y=\"18\">ffconform bench: ns per lit vertex vs max colour error against MPFR (log-log)</text>\n",
      L);
  s += b;
  for (int e = int(x0); e <= int(x1); ++e) {
    std::snprintf(b, sizeof b,
                  "<line x1=\"%.1f\" y1=\"%g\" x2=\"%.1f\" y2=\"%g\" stroke=\"#ddd\"/><text x=\"%.1f\" y=\"%g\" "
                  "text-anchor=\"middle\">1e%d</text>\n",
                  X(std::pow(10, e)), T, X(std::pow(10, e)), H - B, X(std::pow(10, e)), H - B + 16, e);
    s += b;
  }
  for (int e = int(y0); e <= int(y1); e += std::max(1, int((y1 - y0) / 8))) {
    std::snprintf(b, sizeof b,
                  "<line x1=\"%g\" y1=\"%.1f\" x2=\"%g\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"%g\" y=\"%.1f\" "
                  "text-anchor=\"end\">1e%d</text>\n",
                  L, Y(std::pow(10, e)), W - R, Y(std::pow(10, e)), L - 4, Y(std::pow(10, e)) + 4, e);
    s += b;
  }
  std::snprintf(b, sizeof b,
                "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">ns per lit vertex (whole reference pipeline; llvmpipe "
                "fast path, spot x8)</text>\n",
                (W + L) / 2, H - 12);
  s += b;
  // Pareto front: sorted by time, keep points whose error is below every faster point's.
  std::vector<P> sorted = pts;
  std::sort(sorted.begin(), sorted.end(), [](const P& a, const P& c) { return a.ns < c.ns; });
  std::string poly;
  double bestErr = INFINITY;
  for (auto& p : sorted)
    if (p.err < bestErr) {
      bestErr = p.err;
      std::snprintf(b, sizeof b, "%.1f,%.1f ", X(p.ns), Y(p.err));
      poly += b;
    }
  s += "<polyline fill=\"none\" stroke=\"#c33\" stroke-width=\"1.5\" points=\"" + poly + "\"/>\n";
  for (auto& p : pts) {
    std::snprintf(
        b, sizeof b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
        X(p.ns), Y(p.err), p.label == "llvmpipe" ? "#36c" : "#333", X(p.ns) + 6, Y(p.err) - 6, p.label.c_str());
    s += b;
  }
  return s + "</svg>\n";
}

json targets(const json& j) {
  json t;
  const json& d1 = j["lighting"][0]["tiers"]["float"];  // diffuse-directional, 1 light
  t["specialised_over_generic_1_light_float"] = d1["speedup"];
  t["specialised_bit_identical_all_rigs"] = [&] {
    for (const auto& r : j["lighting"])
      for (const char* k : {"float", "double", "long-double"})
        if (!r["tiers"][k]["bit_identical"].get<bool>()) return false;
    return true;
  }();
  // FLOP count per lit vertex: kernel only, 8 positional spot lights
  // with attenuation and specular, one face: 113 per light.
  const json& s8 = j["lighting"][8]["tiers"]["float"];
  const double flop = 113.0 * 8, ns = s8["specialised_ns"].get<double>();
  const double gflops = flop / ns;
  t["spot8_float_kernel_gflops_one_core"] = gflops;
  t["fraction_of_machine_sp_peak"] = gflops / j["machine"]["peak_sp_gflops"].get<double>();
  t["fraction_of_one_core_sp_peak"] =
      gflops / (j["machine"]["peak_sp_gflops"].get<double>() / j["machine"]["cores"].get<double>());
  return t;
}

}  // namespace

// One row per (scenario, lights, tier): the table the report embeds ({"columns", "rows"}).
static json flat_columns() {
  return json::array({"scenario", "lights", "tier", "specialised ns/vertex", "generic ns/vertex", "speedup",
                      "bit-identical", "colour max err (1/255)", "colour p99.9 (1/255)", "colour max (float ULP)"});
}
static json flat_rows(const json& j) {
  json rows = json::array();
  for (const auto& r : j["lighting"])
    for (auto it = r["tiers"].begin(); it != r["tiers"].end(); ++it) {
      const json& t = it.value();
      auto get = [&](const json& o, const char* k) { return o.contains(k) ? o[k] : json(); };
      json ce = t.contains("color_err") ? t["color_err"] : json::object();
      rows.push_back({{"scenario", r["scenario"]},
                      {"lights", r["lights"]},
                      {"tier", it.key()},
                      {"specialised ns/vertex", get(t, "specialised_ns")},
                      {"generic ns/vertex", get(t, "generic_ns")},
                      {"speedup", get(t, "speedup")},
                      {"bit-identical", get(t, "bit_identical")},
                      {"colour max err (1/255)", get(ce, "max_lsb255")},
                      {"colour p99.9 (1/255)", get(ce, "p999_lsb255")},
                      {"colour max (float ULP)", get(ce, "max_float_ulp")}});
    }
  return rows;
}

void run_bench(const BenchOptions& o) {
  const auto t0 = Clock::now();
  json j;
  j["quick"] = o.quick;
  j["machine"] = machine_section();
  std::fprintf(stderr, "bench: lighting kernels...\n");
  j["lighting"] = lighting_section(o);
  const LightRig mesaRig{LightScenario::SpotAttenuated, 8};
  const int nLit = o.quick ? 500 : 5000;
  Scene lit = parse_case_text(rig_case_text(mesaRig, nLit), "bench/lit.case");
  RefOptions mo;
  mo.tier = Tier::Mpfr;
  std::fprintf(stderr, "bench: pipeline per tier...\n");
  Outputs litOracle = run_reference(lit, mo).out;
  double refFloatNs = 0;
  j["pipeline"] = pipeline_section(o, refFloatNs, lit, litOracle);
  std::fprintf(stderr, "bench: lines and clipping...\n");
  j["lines"]["float"] = line_rows<float>(o);
  j["lines"]["double"] = line_rows<double>(o);
  std::fprintf(stderr, "bench: growth curves...\n");
  j["growth"] = growth_section();
  if (o.mesa) {
    std::fprintf(stderr, "bench: Mesa...\n");
    const int nMesa = o.quick ? 10000 : 100000;
    // The oracle for the Mesa scene's colours: the same rig, MPFR, on the first nLit vertices.
    Scene big = parse_case_text(rig_case_text(mesaRig, nMesa), "bench/mesa.case");
    RefOptions fo;
    fo.tier = Tier::Float;
    auto ts = Clock::now();
    run_reference(big, fo);
    const double bigRefNs = since(ts) / nMesa * 1e9;
    j["mesa"] = mesa_section(o, mesaRig, nMesa, bigRefNs, litOracle);
    j["mesa"]["reference_float_ns_per_vertex_same_scene"] = bigRefNs;
  }
  std::fprintf(stderr, "bench: Gouraud against Phong...\n");
  j["phong"] = phong_section(o.quick, o.minTime());
  std::fprintf(stderr, "bench: simd-float tier...\n");
  j["simd"] = simd_section(o.quick, o.minTime());
  if (o.mesa) j["llvmpipe_fast"] = anchor_section(o.quick);
  j["targets"] = targets(j);
  j["targets"].update(simd_targets(j));
  j["seconds"] = since(t0);
  std::filesystem::create_directories(o.out);
  j["columns"] = flat_columns();
  j["rows"] = flat_rows(j);  // the speed/accuracy table the HTML report shows
  write_file_atomic(o.out + "/bench.json", j.dump(2) + "\n");
  write_file_atomic(o.out + "/bench.svg",
                    svg_side_by_side(pareto_svg(j), 640, phong_svg(j["phong"], 600, 420), 600, 420));
  print_tables(j);
  print_phong_table(j["phong"]);
  std::printf("\nbench: %.1f s; wrote %s/bench.json and %s/bench.svg\n", since(t0), o.out.c_str(), o.out.c_str());
}

}  // namespace ff
