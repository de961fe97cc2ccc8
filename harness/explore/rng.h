// A small deterministic generator for `ffconform explore`: SplitMix64 (Steele, Lea, Flood 2014).
// The standard library's distributions are implementation-defined, so every draw is made here and a
// seed gives the same scenes on every compiler and library.
#pragma once
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace ff::explore {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  // Scene `index` of run `seed` gets its own stream, so -j and the order scenes run in change nothing.
  static Rng for_scene(std::uint64_t seed, std::uint64_t index) {
    Rng r(seed ^ 0x6a09e667f3bcc909ull);
    r.s_ ^= r.next() + index * 0x9e3779b97f4a7c15ull;
    r.next();
    return r;
  }
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform integer in [lo, hi] (hi - lo < 2^32; the modulo bias is below 2^-32).
  int range(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
  // Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
  bool chance(double p) { return unit() < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[next() % v.size()];
  }
  const char* pick(std::initializer_list<const char*> v) { return v.begin()[next() % v.size()]; }

 private:
  std::uint64_t s_;
};

}  // namespace ff::explore
