// Lighting throughput: ns per lit vertex through the §2.14.1 kernels, specialised against generic,
// float and double, for 1 directional diffuse light and for 8 positional spot lights with attenuation
// and specular (the rigs of bench/bench.h, the same scenes `ffconform bench` uses), and the whole
// per-vertex stage through Machine::process_vertex. Numbers only; correctness lives in the tests.
#include <benchmark/benchmark.h>

#include "bench/bench.h"
#include "ref/machine.h"

namespace ff::ref {
namespace {

constexpr int kVertices = 4096;

template <class S>
S sink_of(const LitColors<S>& c) {
  return c.primary[0].x + c.primary[0].y + c.primary[0].w;
}

template <class S, bool Specialised>
void BM_LightKernel(benchmark::State& st, LightRig rig) {
  const LightingState<S> ls = rig_state<S>(rig);
  const auto in = rig_inputs<S>(rig_vertices(kVertices), ls);
  const std::uint32_t key = derive_features(ls).kernel_key();
  const LightKernel<S> k = Specialised ? specialised_kernel<S>(key) : generic_kernel<S>(key);
  const LightingOptions opt;
  for (auto _ : st) {
    S acc = S(0);
    for (const auto& v : in) acc += sink_of(k(ls, v, opt));
    benchmark::DoNotOptimize(acc);
  }
  st.SetItemsProcessed(st.iterations() * kVertices);
  st.counters["s/vertex"] = benchmark::Counter(
      double(kVertices), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The whole vertex stage (transform, normal, lighting, clamp) through the machine, state set by the
// GL-shaped entry points.
template <class S, bool Specialised>
void BM_ProcessVertex(benchmark::State& st, LightRig rig) {
  Machine<S> m(64, 64, MachineOptions{Variants{}, Specialised});
  m.enable(gl::LIGHTING, true);
  m.enable(gl::NORMALIZE, true);
  for (int i = 0; i < rig.lights; ++i) {
    RigLight l = rig_light(rig, i);
    const gl::Enum L = gl::LIGHT0 + i;
    m.enable(L, true);
    m.light(L, gl::POSITION, l.position);
    m.light(L, gl::SPOT_DIRECTION, l.spotDirection);
    m.light(L, gl::AMBIENT, l.ambient);
    m.light(L, gl::DIFFUSE, l.diffuse);
    m.light(L, gl::SPECULAR, l.specular);
    m.light(L, gl::SPOT_CUTOFF, &l.cutoff);
    m.light(L, gl::SPOT_EXPONENT, &l.exponent);
    m.light(L, gl::CONSTANT_ATTENUATION, &l.k0);
    m.light(L, gl::LINEAR_ATTENUATION, &l.k1);
    m.light(L, gl::QUADRATIC_ATTENUATION, &l.k2);
  }
  RigMaterial mat = rig_material(rig);
  m.material(gl::FRONT_AND_BACK, gl::AMBIENT, mat.ambient);
  m.material(gl::FRONT_AND_BACK, gl::DIFFUSE, mat.diffuse);
  m.material(gl::FRONT_AND_BACK, gl::SPECULAR, mat.specular);
  m.material(gl::FRONT_AND_BACK, gl::SHININESS, &mat.shininess);
  m.begin(gl::POINTS);  // derives the features the kernel is chosen by
  const auto vs = rig_vertices(kVertices);
  for (auto _ : st) {
    S acc = S(0);
    for (const auto& v : vs) {
      m.normal(v.normal[0], v.normal[1], v.normal[2]);
      acc += m.process_vertex(Vec4<S>(S(v.pos[0]), S(v.pos[1]), S(v.pos[2]), S(1))).front.x;
    }
    benchmark::DoNotOptimize(acc);
  }
  st.SetItemsProcessed(st.iterations() * kVertices);
  st.counters["s/vertex"] = benchmark::Counter(
      double(kVertices), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const LightRig kDiffuse1{LightScenario::DiffuseDirectional, 1};
const LightRig kSpot8{LightScenario::SpotAttenuated, 8};

// BENCHMARK_CAPTURE cannot take a template-id, so the variants are registered here.
const bool kRegistered = [] {
  auto reg = [](const char* name, auto fn, LightRig rig) {
    benchmark::RegisterBenchmark(name, [fn, rig](benchmark::State& st) { fn(st, rig); });
  };
  reg("Light/diffuse1/float/specialised", BM_LightKernel<float, true>, kDiffuse1);
  reg("Light/diffuse1/float/generic", BM_LightKernel<float, false>, kDiffuse1);
  reg("Light/diffuse1/double/specialised", BM_LightKernel<double, true>, kDiffuse1);
  reg("Light/diffuse1/double/generic", BM_LightKernel<double, false>, kDiffuse1);
  reg("Light/spot8/float/specialised", BM_LightKernel<float, true>, kSpot8);
  reg("Light/spot8/float/generic", BM_LightKernel<float, false>, kSpot8);
  reg("Light/spot8/double/specialised", BM_LightKernel<double, true>, kSpot8);
  reg("Light/spot8/double/generic", BM_LightKernel<double, false>, kSpot8);
  reg("ProcessVertex/diffuse1/float/specialised", BM_ProcessVertex<float, true>, kDiffuse1);
  reg("ProcessVertex/diffuse1/float/generic", BM_ProcessVertex<float, false>, kDiffuse1);
  reg("ProcessVertex/spot8/float/specialised", BM_ProcessVertex<float, true>, kSpot8);
  reg("ProcessVertex/spot8/double/specialised", BM_ProcessVertex<double, true>, kSpot8);
  return true;
}();

}  // namespace
}  // namespace ff::ref
