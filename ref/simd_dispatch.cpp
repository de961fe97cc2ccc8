// Run-time choice of the batch kernels' instruction set (the widest the CPU has: __builtin_cpu_supports),
// and the split of a large draw across threads. Compiled without -m flags: runs on any x86-64.
#include <algorithm>
#include <atomic>
#include <bit>
#include <thread>
#include <vector>

#include "ref/features.h"
#include "ref/simd_isa.h"

namespace ff::ref::simd {
namespace {

constexpr std::size_t kThreadChunk = 4096;  // vertices a thread claims at a time (a multiple of kMaxLanes)

struct Isa {
  std::string_view name;
  int lanes;
  KernelFn (*select)(const BatchState&);
  PowFn pow;
  bool (*supported)();
};

const Isa kIsas[] = {
    {"avx512", 16, &avx512::select, &avx512::pow_array,
     [] { return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq"); }},
    {"avx2", 8, &avx2::select, &avx2::pow_array,
     [] { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }},
    {"sse2", 4, &sse2::select, &sse2::pow_array, [] { return true; }},  // the x86-64 baseline
};

const Isa* best() {
  for (const Isa& i : kIsas)
    if (i.supported()) return &i;
  return &kIsas[2];
}

const Isa*& current() {
  static const Isa* c = best();
  return c;
}

}  // namespace

std::string_view isa_name() { return current()->name; }
int lanes() { return current()->lanes; }

bool force_isa(std::string_view name) {
  if (name.empty()) {
    current() = best();
    return true;
  }
  for (const Isa& i : kIsas)
    if (i.name == name) {
      if (!i.supported()) return false;
      current() = &i;
      return true;
    }
  return false;
}

std::vector<float> pow(const std::vector<float>& x, float y) {
  std::vector<float> in(x), out;
  in.resize((x.size() + kMaxLanes - 1) / kMaxLanes * kMaxLanes, 1.0f);
  out.resize(in.size());
  current()->pow(in.data(), y, out.data(), in.size());
  out.resize(x.size());
  return out;
}

void run(const BatchState& st, BatchIO& io, int threads) {
  const KernelFn k = current()->select(st);
  const std::size_t n = io.stride;  // whole lane groups; the padding lanes are computed and unread
  if (n == 0) return;
  auto part = [&](std::size_t b, std::size_t e) {
    k(st, io.in.data(), io.out.data(), io.code.data(), io.stride, b, e);
  };
  const std::size_t t = io.n < kThreadMinVertices ? 1 : std::size_t(std::max(1, threads));
  if (t == 1) {
    part(0, n);
    return;
  }
  // Chunks claimed from a shared counter, not equal shares: on a machine whose cores are also busy with
  // other work a fixed half waits for its slowest thread; each chunk's inputs and outputs (≈ 100 B a
  // vertex) fit in a core's L2.
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t b; (b = next.fetch_add(kThreadChunk)) < n;) part(b, std::min(n, b + kThreadChunk));
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j + 1 < t; ++j) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
}

namespace {
// The operations of one x^s as the kernel does it: 0 for s = 0 (x^0 = 1), the multiplies of binary powering
// for an integer s (⌊log2 s⌋ squarings, popcount(s) − 1 products), about 25 for SLEEF's log2 and exp2.
double pow_flops(float s) {
  if (s == 0.0f) return 0;
  if (s >= 1 && s <= 128 && float(int(s)) == s) {
    const unsigned u = unsigned(s);
    return double(std::bit_width(u) - 1 + std::popcount(u) - 1);
  }
  return 25;
}
}  // namespace

// The FLOP model (an FMA counts 2, a division or square root 1, a pow as pow_flops): fixed ≈90 per
// vertex (transforms, normal, normalise, divide and viewport); a directional diffuse-only light 11, a
// positional attenuated spot light with specular 63 + its two pows: +12 positional, +8 attenuation,
// +17 spot, +15 specular.
double flops_per_vertex(const BatchState& st) {
  double f = st.lighting ? 90 : 59;
  if (!st.lighting) return f;
  for (int i = 0; i < st.lightCount; ++i) {
    const BatchLight& l = st.light[i];
    f += 11 + (l.positional ? 12 : 0) + (l.attenuated ? 8 : 0) + (l.spot ? 17 + pow_flops(l.spotExp) : 0) +
         (l.specular[0] ? 15 + pow_flops(st.shininess[0]) : 0);
  }
  return f;
}

}  // namespace ff::ref::simd
