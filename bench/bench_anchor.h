// The bench's llvmpipe anchor (harness/gl_bench_anchor.cpp) and the SIMD batch tier's section
// (harness/bench_simd.cpp): the parts of `ffconform bench` that compare the reference's fastest tier
// with llvmpipe driven as a fast program drives it (docs/bench.md).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "bench/bench.h"

namespace ff {

struct AnchorResult {
  bool ok = false;
  std::string error, renderer, lpThreads;
  int vertices = 0;
  double firstDrawS = 0;   // the first glDrawArrays + glFinish: shader compilation (JIT) and one draw
  double bestClientS = 0;  // best steady draw from client arrays
  double bestVboS = 0;     // best steady draw from a buffer object
};

// n points of `rig` in a px × px OSMesa target; lpThreads: LP_NUM_THREADS's value, or nullptr for
// Mesa's default. Best of `reps` draws. Runs in a forked child; never throws.
AnchorResult run_llvmpipe_anchor(const LightRig& rig, int n, int px, const char* lpThreads, int reps);

// The rigs the anchor and the SIMD tier are compared on: 1 directional light with specular, 8
// positional spot lights with attenuation and specular, and 1 diffuse directional light.
inline constexpr LightRig kAnchorRigs[] = {
    {LightScenario::FullSpecular, 1}, {LightScenario::SpotAttenuated, 8}, {LightScenario::DiffuseDirectional, 1}};
std::string rig_label(const LightRig& r);

// {"rigs": [...llvmpipe fast path per rig and LP_NUM_THREADS...]}; `error` when GL is not built.
nlohmann::json anchor_section(bool quick);
// The SIMD tier per rig: ns per vertex (whole per-vertex path), error per term against MPFR with its
// bound, thread scaling for 10^6 vertices.
nlohmann::json simd_section(bool quick, double minTime);

}  // namespace ff

namespace ff {
// The ratios of the SIMD tier (and the float kernel) to llvmpipe's fast path, the SIMD tier's fraction
// of one core's single-precision peak, its thread scaling; from a bench.json holding "machine",
// "lighting", "simd" and "llvmpipe_fast".
nlohmann::json simd_targets(const nlohmann::json& j);
void print_simd_tables(const nlohmann::json& j);
}  // namespace ff
