// Rasterization and clipping throughput: lines/s and pixels/s per LineAlgo and tier, segments
// clipped/s for Cohen–Sutherland and the homogeneous clip_line.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "ref/clip.h"
#include "ref/cohen_sutherland.h"
#include "ref/raster_line.h"

namespace ff::ref {
namespace {

template <class S>
std::vector<std::pair<WindowVertex<S>, WindowVertex<S>>> random_lines(int n, double len) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1024), d(-len, len);
  std::vector<std::pair<WindowVertex<S>, WindowVertex<S>>> v;
  for (int i = 0; i < n; ++i) {
    WindowVertex<S> a, b;
    a.win = Vec3<S>(S(u(rng)), S(u(rng)), S(0));
    b.win = Vec3<S>(S(a.win.x + S(d(rng))), S(a.win.y + S(d(rng))), S(0));
    v.push_back({a, b});
  }
  return v;
}

template <class S, LineAlgo algo>
void BM_Line(benchmark::State& st) {
  const auto lines = random_lines<S>(1024, double(st.range(0)));
  size_t i = 0, pixels = 0, count = 0;
  for (auto _ : st) {
    const auto& l = lines[i++ % lines.size()];
    auto f = rasterize_line(l.first, l.second, 1, 8, algo);
    pixels += f.size();
    ++count;
    benchmark::DoNotOptimize(f.data());
  }
  st.counters["lines/s"] = benchmark::Counter(double(count), benchmark::Counter::kIsRate);
  st.counters["pixels/s"] = benchmark::Counter(double(pixels), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Line<double, LineAlgo::DiamondExit>)->Arg(16)->Arg(256);
BENCHMARK(BM_Line<double, LineAlgo::Bresenham>)->Arg(16)->Arg(256);
BENCHMARK(BM_Line<double, LineAlgo::Midpoint>)->Arg(16)->Arg(256);
BENCHMARK(BM_Line<double, LineAlgo::DDA>)->Arg(16)->Arg(256);
BENCHMARK(BM_Line<float, LineAlgo::DiamondExit>)->Arg(256);
BENCHMARK(BM_Line<float, LineAlgo::DDA>)->Arg(256);
BENCHMARK(BM_Line<Mpfr, LineAlgo::DiamondExit>)->Arg(256);

template <class S>
std::vector<std::array<S, 4>> random_segments(int n) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<std::array<S, 4>> v;
  for (int i = 0; i < n; ++i) v.push_back({S(u(rng)), S(u(rng)), S(u(rng)), S(u(rng))});
  return v;
}

template <class S>
void BM_CohenSutherland(benchmark::State& st) {
  const auto segs = random_segments<S>(4096);
  size_t i = 0, count = 0;
  for (auto _ : st) {
    const auto& s = segs[i++ % segs.size()];
    Segment2<S> out{};
    bool ok = cohen_sutherland<S>({s[0], s[1], s[2], s[3]}, S(-1), S(-1), S(1), S(1), out);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(out);
    ++count;
  }
  st.counters["segments/s"] = benchmark::Counter(double(count), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CohenSutherland<float>);
BENCHMARK(BM_CohenSutherland<double>);

template <class S>
void BM_ClipLine(benchmark::State& st) {
  const auto segs = random_segments<S>(4096);
  ClipPlanes<S> planes;
  if (st.range(0)) {  // one user plane on: the exact sign_dot4 path
    planes.enabled[0] = true;
    planes.eye[0] = Vec4<S>(S(1), S(0.5), S(0), S(0.25));
  }
  size_t i = 0, count = 0;
  for (auto _ : st) {
    const auto& s = segs[i++ % segs.size()];
    PipeVertex<S> a, b;
    a.clip = Vec4<S>(s[0], s[1], S(0), S(1));
    b.clip = Vec4<S>(s[2], s[3], S(0), S(1));
    a.eye = a.clip;
    b.eye = b.clip;
    bool ok = clip_line(a, b, planes);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(a);
    ++count;
  }
  st.counters["segments/s"] = benchmark::Counter(double(count), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClipLine<float>)->Arg(0)->Arg(1);
BENCHMARK(BM_ClipLine<double>)->Arg(0)->Arg(1);
BENCHMARK(BM_ClipLine<Mpfr>)->Arg(0);

}  // namespace
}  // namespace ff::ref
