// `ffconform bench`'s SIMD batch tier section and llvmpipe anchor section (harness/bench_anchor.h).
// The SIMD tier is timed on the rigs' point clouds through its whole per-vertex path (transform, normal,
// lighting, clip codes, division, viewport; no rasterization), best of several runs; its error against
// the MPFR oracle is measured per term (colour channel, window x/y) beside the bound of
// docs/error-model.md §7. llvmpipe's figures include its point rasterization into a small target.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include <ctime>

#include "bench/bench_anchor.h"
#include "ref/error_model.h"
#include "ref/simd_batch.h"
#include "ref/simd_machine.h"
#include "ref/vertex_bounds.h"
#include "ref/window.h"

namespace ff {
namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;
using ref::Mpfr;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr int kPx = 64;  // the target of rig_case_text and the anchor

ref::Transform<float> rig_projection() { return ref::ortho<float>(-1, 1, -1, 1, -10, 10); }

ref::simd::BatchState rig_batch_state(const LightRig& rig) {
  const auto ls = rig_state<float>(rig);
  return ref::simd::make_state(ls, ref::derive_features(ls), ref::Transform<float>{}, rig_projection().m,
                               ref::ViewportBox{0, 0, kPx, kPx}, ref::DepthRangeS<float>{});
}

void fill_io(const std::vector<RigVertex>& vs, ref::simd::BatchIO& io) {
  io.resize(vs.size());
  using namespace ref::simd;
  for (size_t i = 0; i < vs.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      io.in_plane(kObjX + k)[i] = vs[i].pos[k];
      io.in_plane(kNrmX + k)[i] = vs[i].normal[k];
    }
    io.in_plane(kObjW)[i] = 1;
  }
}

double cpu_seconds() {  // this process's CPU time, all threads (the scheduler's count, in ns; not ticks)
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Timing {
  double best = 1e30;  // seconds of the fastest run
  double cores = 0;    // CPU seconds over wall seconds across the repetitions: the cores the runs got
};

// Best seconds of one run(st, io, threads) over repetitions lasting at least minTime (after a warm-up,
// which also faults the output pages in).
Timing timed_runs(const ref::simd::BatchState& st, ref::simd::BatchIO& io, int threads, double minTime) {
  ref::simd::run(st, io, threads);
  Timing r;
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  int reps = 0;
  do {
    const auto t = Clock::now();
    ref::simd::run(st, io, threads);
    r.best = std::min(r.best, since(t));
    ++reps;
  } while (since(t0) < minTime || reps < 3);
  r.cores = (cpu_seconds() - c0) / since(t0);
  return r;
}
double best_run(const ref::simd::BatchState& st, ref::simd::BatchIO& io, int threads, double minTime) {
  return timed_runs(st, io, threads, minTime).best;
}

struct Errs {
  std::vector<double> color, xy;
};

// The MPFR oracle on the first vertices: colours from the all-terms kernel on eye-space inputs (the
// modelview is the identity), window x/y from the projection and viewport of §2.11.
Errs errors_vs_mpfr(const LightRig& rig, const std::vector<RigVertex>& vs, const ref::simd::BatchIO& io) {
  using namespace ref::simd;
  const auto st = rig_state<Mpfr>(rig);
  const auto in = rig_inputs<Mpfr>(vs, st);
  const auto k = ref::generic_kernel<Mpfr>(ref::derive_features(st).kernel_key());
  const ref::Mat4<Mpfr> proj = ref::ortho<Mpfr>(Mpfr(-1), Mpfr(1), Mpfr(-1), Mpfr(1), Mpfr(-10), Mpfr(10)).m;
  Errs e;
  for (size_t i = 0; i < vs.size(); ++i) {
    const auto lit = k(st, in[i], {});
    for (int c = 0; c < 3; ++c) {
      Mpfr v = (&lit.primary[0].x)[c];
      v = v < 0 ? Mpfr(0) : (v > 1 ? Mpfr(1) : v);  // §2.14.6, as the tier clamps
      e.color.push_back(std::fabs(double(io.out_plane(kFrontR + c)[i]) - v.convert_to<double>()));
    }
    ref::PipeVertex<Mpfr> p;
    p.clip = proj * ref::Vec4<Mpfr>(Mpfr(vs[i].pos[0]), Mpfr(vs[i].pos[1]), Mpfr(vs[i].pos[2]), Mpfr(1));
    const auto w = ref::to_window(p, ref::ViewportBox{0, 0, kPx, kPx}, ref::DepthRangeS<Mpfr>{}, false);
    e.xy.push_back(std::max(std::fabs(double(io.out_plane(kWinX)[i]) - w.win.x.convert_to<double>()),
                            std::fabs(double(io.out_plane(kWinY)[i]) - w.win.y.convert_to<double>())));
  }
  return e;
}

json max_p999(std::vector<double> v, double unit) {
  std::sort(v.begin(), v.end());
  const double mx = v.empty() ? 0 : v.back();
  const double p = v.empty() ? 0 : v[std::min(v.size() - 1, size_t(std::ceil(0.999 * double(v.size()))) - 1)];
  return {{"max", mx}, {"p999", p}, {"max_lsb255", mx * 255}, {"max_float_ulp", mx / unit}, {"n", v.size()}};
}

// docs/error-model.md §7: the float tier's bound (every operation within 4·2^-23 relative) holds for
// the batch, whose operations are IEEE-rounded (≤ 2^-24), fused (one rounding) or SLEEF's pow (≤ 2^-23).
// GL's bound is the largest per-vertex bound (ref/vertex_bounds.h) over the vertices measured.
ref::ErrorBounds rig_bound(const LightRig& rig, const std::vector<RigVertex>& vs) {
  const auto st = rig_state<double>(rig);
  const ref::Features f = ref::derive_features(st);
  ref::ErrorBounds gl;
  for (const ref::LightingInput<double>& in : rig_inputs(vs, st)) {
    const double mag = std::max({std::fabs(in.eyePos.x), std::fabs(in.eyePos.y), std::fabs(in.eyePos.z)});
    const ref::VertexColorBound vb =
        ref::vertex_color_bound(st, f, ref::VertexBoundInput<double>{in.eyePos, mag, in.normal, 1.0});
    gl.color = std::max(gl.color, ref::errmodel::kOpsClip * ref::errmodel::kEps + ref::errmodel::kHalfLsb + vb.color);
  }
  gl.merge(ref::position_bounds(1.0, kPx, kPx, ref::Variants{}.subpixelBits));
  return ref::tier_bounds(gl, ref::kTierEpsMultiple * std::ldexp(1.0, -23), ref::Variants{}.subpixelBits);
}

}  // namespace

std::string rig_label(const LightRig& r) {
  return std::string(scenario_name(r.scenario)) + " x" + std::to_string(r.lights);
}

json simd_section(bool quick, double minTime) {
  json j;
  j["isa"] = std::string(ref::simd::isa_name());
  j["lanes"] = ref::simd::lanes();
  j["method"] =
      "the whole per-vertex path (transform, normal, lighting, clip codes, division, viewport) over the "
      "rig's point cloud, one thread, best of repeated runs; no rasterization";
  const int n = quick ? 10000 : 100000, nErr = quick ? 256 : 4096;
  const auto vs = rig_vertices(n);
  json rows = json::array();
  using LS = LightScenario;
  for (LS sc : {LS::DiffuseDirectional, LS::FullSpecular, LS::SpotAttenuated})
    for (int lights : {1, 2, 8}) {
      const LightRig rig{sc, lights};
      const auto st = rig_batch_state(rig);
      ref::simd::BatchIO io;
      fill_io(vs, io);
      json r = {{"scenario", scenario_name(sc)}, {"lights", lights}, {"vertices", n}};
      const double sec = best_run(st, io, 1, minTime);
      r["ns_per_vertex"] = sec / n * 1e9;
      r["flop_per_vertex"] = ref::simd::flops_per_vertex(st);
      r["gflops_one_thread"] = ref::simd::flops_per_vertex(st) / (sec / n * 1e9);
      ref::simd::BatchIO small;
      fill_io(std::vector<RigVertex>(vs.begin(), vs.begin() + nErr), small);
      ref::simd::run(st, small, 1);
      const Errs e = errors_vs_mpfr(rig, std::vector<RigVertex>(vs.begin(), vs.begin() + nErr), small);
      const ref::ErrorBounds b = rig_bound(rig, std::vector<RigVertex>(vs.begin(), vs.begin() + nErr));
      r["color_err"] = max_p999(e.color, std::ldexp(1.0, -24));
      r["window_xy_err_px"] = max_p999(e.xy, std::ldexp(1.0, -24) * kPx);
      r["color_bound"] = b.color;
      r["window_xy_bound_px"] = b.position;
      r["within_bound"] =
          r["color_err"]["max"].get<double>() <= b.color && r["window_xy_err_px"]["max"].get<double>() <= b.position;
      rows.push_back(r);
    }
  j["rigs"] = rows;
  // The same rigs on the narrower instruction sets this CPU has (run-time dispatch at work).
  json isas = json::object();
  for (const char* isa : {"avx512", "avx2", "sse2"}) {
    if (!ref::simd::force_isa(isa)) continue;
    json per = json::object();
    for (const LightRig& rig : kAnchorRigs) {
      const auto st = rig_batch_state(rig);
      ref::simd::BatchIO io;
      fill_io(vs, io);
      per[rig_label(rig)] = best_run(st, io, 1, minTime) / n * 1e9;
    }
    isas[isa] = per;
  }
  ref::simd::force_isa("");
  j["ns_per_vertex_by_isa"] = isas;
  // Threads, 1 and 2, at two sizes: kThreadMinVertices (the smallest draw that is split; ≈ 3.3 MB of
  // inputs and outputs, each thread's half within its core's L2) and 10^6 vertices (≈ 100 MB: the
  // planes stream through memory). "cores" is the CPU time over the wall time of the 2-thread runs:
  // below 2 the machine gave the run less than two cores (other work), whatever the code does.
  json th = json::array();
  for (const int size : {int(ref::simd::kThreadMinVertices), 1000000}) {
    const auto tVs = rig_vertices(size);
    for (const LightRig& rig : {LightRig{LightScenario::SpotAttenuated, 8}, LightRig{LightScenario::FullSpecular, 1}}) {
      const auto st = rig_batch_state(rig);
      ref::simd::BatchIO io;
      fill_io(tVs, io);
      const Timing t1 = timed_runs(st, io, 1, minTime), t2 = timed_runs(st, io, 2, minTime);
      th.push_back({{"rig", rig_label(rig)},
                    {"vertices", size},
                    {"one_thread_s", t1.best},
                    {"two_threads_s", t2.best},
                    {"two_threads_cores_used", t2.cores},
                    {"one_thread_ns_per_vertex", t1.best / size * 1e9},
                    {"speedup_1_to_2", t1.best / t2.best}});
    }
  }
  j["threads"] = th;
  // The thread figures need idle cores: the 1-minute load average when they were taken, for context.
  std::ifstream load("/proc/loadavg");
  double la = NAN;
  if (load >> la) j["load_average_1min"] = la;
  return j;
}

json anchor_section(bool quick) {
  json j;
  const int n = quick ? 10000 : 100000, reps = quick ? 3 : 7;
  j["method"] =
      "llvmpipe (OSMesa) in a child process: rig state set once, client vertex+normal arrays then a "
      "buffer object, glDrawArrays(GL_POINTS) of n points into a 64x64 target + glFinish; first draw "
      "(JIT included) apart, steady = best of " +
      std::to_string(reps) + " draws";
  json rows = json::array();
#ifdef FFCONFORM_WITH_GL
  for (const LightRig& rig : kAnchorRigs)
    for (const char* lp : {"1", static_cast<const char*>(nullptr)}) {
      const AnchorResult a = run_llvmpipe_anchor(rig, n, kPx, lp, reps);
      json r = {{"rig", rig_label(rig)},
                {"scenario", scenario_name(rig.scenario)},
                {"lights", rig.lights},
                {"LP_NUM_THREADS", a.lpThreads},
                {"vertices", n}};
      if (!a.ok) {
        r["error"] = a.error;
        rows.push_back(r);
        continue;
      }
      r["renderer"] = a.renderer;
      r["first_draw_s"] = a.firstDrawS;
      r["jit_s"] = a.firstDrawS - a.bestClientS;  // the first draw less a steady one
      r["client_arrays_ns_per_vertex"] = a.bestClientS / n * 1e9;
      r["buffer_object_ns_per_vertex"] = a.bestVboS / n * 1e9;
      r["ns_per_vertex"] = std::min(a.bestClientS, a.bestVboS) / n * 1e9;  // the faster of the two
      rows.push_back(r);
    }
#else
  j["error"] = "built without GL (FFCONFORM_WITH_GL=OFF)";
#endif
  j["rigs"] = rows;
  return j;
}

}  // namespace ff

namespace ff {

namespace {
// llvmpipe's fast-path ns per vertex for a rig and LP_NUM_THREADS value ("1" or "default"); NaN if absent.
double anchor_ns(const json& j, const std::string& rig, const std::string& lp) {
  if (!j.contains("llvmpipe_fast")) return NAN;
  for (const auto& r : j["llvmpipe_fast"]["rigs"])
    if (r["rig"] == rig && r["LP_NUM_THREADS"] == lp && r.contains("ns_per_vertex"))
      return r["ns_per_vertex"].get<double>();
  return NAN;
}
double simd_ns(const json& j, const LightRig& rig) {
  for (const auto& r : j["simd"]["rigs"])
    if (r["scenario"] == scenario_name(rig.scenario) && r["lights"] == rig.lights)
      return r["ns_per_vertex"].get<double>();
  return NAN;
}
double float_kernel_ns(const json& j, const LightRig& rig) {
  for (const auto& r : j["lighting"])
    if (r["scenario"] == scenario_name(rig.scenario) && r["lights"] == rig.lights)
      return r["tiers"]["float"]["specialised_ns"].get<double>();
  return NAN;
}
json num(double v) { return std::isfinite(v) ? json(v) : json(); }
}  // namespace

json simd_targets(const json& j) {
  json t;
  for (const LightRig& rig : kAnchorRigs) {
    const std::string k = rig_label(rig);
    const double lp1 = anchor_ns(j, k, "1"), lpd = anchor_ns(j, k, "default");
    t["simd_over_llvmpipe_lp1 " + k] = num(simd_ns(j, rig) / lp1);
    t["simd_over_llvmpipe_default " + k] = num(simd_ns(j, rig) / lpd);
    t["float_kernel_over_llvmpipe_lp1 " + k] = num(float_kernel_ns(j, rig) / lp1);
  }
  const LightRig spot{LightScenario::SpotAttenuated, 8};
  for (const auto& r : j["simd"]["rigs"])
    if (r["scenario"] == scenario_name(spot.scenario) && r["lights"] == spot.lights) {
      const double corePeak = j["machine"]["peak_sp_gflops"].get<double>() / j["machine"]["cores"].get<double>();
      t["simd_spot8_gflops_one_thread"] = r["gflops_one_thread"];
      t["simd_spot8_fraction_of_one_core_sp_peak"] = r["gflops_one_thread"].get<double>() / corePeak;
    }
  bool within = true;
  for (const auto& r : j["simd"]["rigs"]) within = within && r["within_bound"].get<bool>();
  t["simd_error_within_bound_all_rigs"] = within;
  for (const auto& r : j["simd"]["threads"])
    t["simd_speedup_1_to_2_threads " + r["rig"].get<std::string>() + " " + std::to_string(r["vertices"].get<int>()) +
      " vertices"] = r["speedup_1_to_2"];
  double worst = INFINITY;  // specialised over generic, every rig and hardware tier
  for (const auto& r : j["lighting"])
    for (const char* tier : {"float", "double", "long-double"})
      worst = std::min(worst, r["tiers"][tier]["speedup"].get<double>());
  t["specialised_over_generic_min_all_rigs"] = worst;
  return t;
}

void print_simd_tables(const json& j) {
  if (j.contains("llvmpipe_fast")) {
    std::printf("\n== llvmpipe fast path (vertex arrays, glDrawArrays(GL_POINTS), 64x64): ns per vertex ==\n");
    std::printf("%-22s %8s %10s %10s %10s %10s\n", "rig", "LP_NUM_T", "client", "buffer", "first ms", "JIT ms");
    for (const auto& r : j["llvmpipe_fast"]["rigs"]) {
      if (r.contains("error")) {
        std::printf("%-22s unavailable: %s\n", r["rig"].get<std::string>().c_str(),
                    r["error"].get<std::string>().c_str());
        continue;
      }
      std::printf("%-22s %8s %10.1f %10.1f %10.2f %10.2f\n", r["rig"].get<std::string>().c_str(),
                  r["LP_NUM_THREADS"].get<std::string>().c_str(), r["client_arrays_ns_per_vertex"].get<double>(),
                  r["buffer_object_ns_per_vertex"].get<double>(), r["first_draw_s"].get<double>() * 1e3,
                  r["jit_s"].get<double>() * 1e3);
    }
  }
  const json& s = j["simd"];
  std::printf("\n== simd-float (%s, %d lanes), one thread: ns per vertex, error vs MPFR (bound) ==\n",
              s["isa"].get<std::string>().c_str(), s["lanes"].get<int>());
  std::printf("%-20s %2s %9s %8s %12s %12s %12s %12s\n", "scenario", "L", "ns/vert", "GFLOP/s", "colour max", "bound",
              "win xy max", "bound");
  for (const auto& r : s["rigs"])
    std::printf("%-20s %2d %9.2f %8.1f %12.3g %12.3g %12.3g %12.3g%s\n", r["scenario"].get<std::string>().c_str(),
                r["lights"].get<int>(), r["ns_per_vertex"].get<double>(), r["gflops_one_thread"].get<double>(),
                r["color_err"]["max"].get<double>(), r["color_bound"].get<double>(),
                r["window_xy_err_px"]["max"].get<double>(), r["window_xy_bound_px"].get<double>(),
                r["within_bound"].get<bool>() ? "" : "  OVER BOUND");
  for (const auto& [isa, per] : s["ns_per_vertex_by_isa"].items()) {
    std::printf("isa %-7s", isa.c_str());
    for (const auto& [rig, ns] : per.items()) std::printf("  %s %.2f", rig.c_str(), ns.get<double>());
    std::printf(" ns/vertex\n");
  }
  if (s.contains("load_average_1min")) std::printf("load average (1 min) %.1f\n", s["load_average_1min"].get<double>());
  for (const auto& r : s["threads"])
    std::printf(
        "threads: %-20s %7d vertices: 1 thread %8.3f ms (%.2f ns/vertex), 2 threads %8.3f ms, speedup %.2f "
        "(the 2-thread runs got %.2f cores)\n",
        r["rig"].get<std::string>().c_str(), r["vertices"].get<int>(), r["one_thread_s"].get<double>() * 1e3,
        r["one_thread_ns_per_vertex"].get<double>(), r["two_threads_s"].get<double>() * 1e3,
        r["speedup_1_to_2"].get<double>(), r["two_threads_cores_used"].get<double>());
}

}  // namespace ff
