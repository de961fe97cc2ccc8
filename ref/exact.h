// Exact predicates and exact conversions for every scalar tier (float … MPFR).
// Every tier value is a dyadic rational, so a sign, a comparison or a grid snap can be decided
// exactly: comparisons directly, products through a floating filter with an exact GMP fallback,
// and snapped coordinates as integers. Clip and raster decisions go through here, so a tie is a
// tie in every tier (Shewchuk's adaptive predicates: a float filter, exact only when it cannot decide).
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>

#include <gmpxx.h>

#include "ref/scalar.h"
#include "ref/vertex.h"

namespace ff::ref {

__extension__ typedef __int128 i128;  // exact products of snapped coordinates (|v| < 2^41 each)

// ---- floor in each tier (no Traits<S>::floor exists; floor of a dyadic value is exact) ----
inline float tier_floor(float x) { return std::floor(x); }
inline double tier_floor(double x) { return std::floor(x); }
inline long double tier_floor(long double x) { return std::floor(x); }
#ifndef FF_NO_EXTENDED_TIERS
inline Quad tier_floor(Quad x) { return floorq(x); }
inline Mpfr tier_floor(const Mpfr& x) { return boost::multiprecision::floor(x); }
#endif

// ---- exact conversion of a tier value to a GMP rational (finite inputs only) ----
inline mpq_class to_rational(float x) { return mpq_class(static_cast<double>(x)); }
inline mpq_class to_rational(double x) { return mpq_class(x); }  // mpq_set_d is exact
// m·2^(e-64) with m a 64-bit integer: the x87 mantissa is 64 bits.
inline mpq_class to_rational(long double x) {
  int e = 0;
  long double m = std::frexp(x, &e);
  bool neg = m < 0;
  auto mant = static_cast<unsigned long long>(std::ldexp(neg ? -m : m, 64));
  mpz_class z;
  mpz_import(z.get_mpz_t(), 1, 1, sizeof mant, 0, 0, &mant);
  mpq_class q(z);
  if (e - 64 >= 0)
    mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(e - 64));
  else
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(64 - e));
  return neg ? mpq_class(-q) : q;
}
#ifndef FF_NO_EXTENDED_TIERS
// 113-bit mantissa split into two 64-bit halves.
inline mpq_class to_rational(Quad x) {
  int e = 0;
  Quad m = frexpq(x, &e);
  bool neg = m < 0;
  Quad big = ldexpq(neg ? -m : m, 113);  // integer < 2^113
  Quad hiq = floorq(ldexpq(big, -64));
  auto hi = static_cast<unsigned long long>(hiq);
  auto lo = static_cast<unsigned long long>(big - ldexpq(hiq, 64));
  mpz_class z = mpz_class(static_cast<unsigned long>(hi));
  z <<= 64;
  z += mpz_class(static_cast<unsigned long>(lo));
  mpq_class q(z);
  if (e - 113 >= 0)
    mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(e - 113));
  else
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(113 - e));
  return neg ? mpq_class(-q) : q;
}
inline mpq_class to_rational(const Mpfr& x) {
  mpz_class z;
  mpfr_exp_t e = mpfr_get_z_2exp(z.get_mpz_t(), x.backend().data());
  mpq_class q(z);
  if (e >= 0)
    mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(e));
  else
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(-e));
  return q;
}
#endif  // FF_NO_EXTENDED_TIERS

inline int sign_of(const mpq_class& q) { return sgn(q); }
template <class S>
int sign_of(const S& x) {
  return x > S(0) ? 1 : (x < S(0) ? -1 : 0);
}

// sign(a - b), exact in every tier: a comparison never rounds. NaN gives 0 (caller rejects NaN first).
template <class S>
int sign_diff(const S& a, const S& b) {
  return a > b ? 1 : (a < b ? -1 : 0);
}

// A floating filter: |value| > bound proves the sign of a sum whose summands' magnitudes add to
// `mag`, after n roundings (Higham's gamma_n, doubled for safety). Returns 0 when unproven.
template <class S>
int filtered_sign(const S& value, const S& mag, int n) {
  using T = Traits<S>;
  S bound = S(2 * n + 2) * T::epsilon() * mag;
  // Near the subnormal range the relative bound fails (underflow is absolute): exact path.
  if (!(mag > std::numeric_limits<S>::min() / T::epsilon())) return 0;
  if (value > bound) return 1;
  if (value < -bound) return -1;
  return 0;
}

// sign(p·e) for a user clip plane (§2.12: inside iff p·e >= 0), exact. Inputs must be finite.
template <class S>
int sign_dot4(const Vec4<S>& p, const Vec4<S>& e) {
  using T = Traits<S>;
  S v = p.x * e.x + p.y * e.y + p.z * e.z + p.w * e.w;
  S mag = T::abs(p.x * e.x) + T::abs(p.y * e.y) + T::abs(p.z * e.z) + T::abs(p.w * e.w);
  if (int s = filtered_sign(v, mag, 4)) return s;
  mpq_class q = to_rational(p.x) * to_rational(e.x) + to_rational(p.y) * to_rational(e.y) +
                to_rational(p.z) * to_rational(e.z) + to_rational(p.w) * to_rational(e.w);
  return sign_of(q);
}

// sign(a·b - c·d) (orientation, area sign), exact. Inputs must be finite.
template <class S>
int sign_diff_of_products(const S& a, const S& b, const S& c, const S& d) {
  using T = Traits<S>;
  S v = a * b - c * d;
  S mag = T::abs(a * b) + T::abs(c * d);
  if (int s = filtered_sign(v, mag, 2)) return s;
  mpq_class q = to_rational(a) * to_rational(b) - to_rational(c) * to_rational(d);
  return sign_of(q);
}

// ---- integer helpers on the snapped grid ----
inline i128 floor_div(i128 a, i128 b) {  // b != 0; rounds toward -inf
  i128 q = a / b, r = a % b;
  return (r != 0 && ((r < 0) != (b < 0))) ? q - 1 : q;
}
inline i128 ceil_div(i128 a, i128 b) { return -floor_div(-a, b); }

// Largest |coordinate| a snap accepts, in grid units: keeps every product of the raster
// predicates inside 128 bits and every snapped value exactly representable in double.
inline constexpr std::int64_t kMaxGridCoord = std::int64_t(1) << 40;

// Snaps x to the grid of 2^bits per unit, rounding half to even (the rasterizer's fixed point,
// coordinates at k/2^(bits+1) are ties). x·2^bits and x - floor(x)
// are exact in a binary tier, so the snap is exact. False for NaN/Inf or |x·2^bits| > kMaxGridCoord.
template <class S>
bool snap_to_grid(const S& x, int bits, std::int64_t& out) {
  using T = Traits<S>;
  if (!T::isfinite(x)) return false;
  S v = x * S(double(std::int64_t(1) << bits));
  if (!(T::abs(v) <= S(double(kMaxGridCoord)))) return false;
  S f = tier_floor(v);
  S r = v - f;
  auto fi = static_cast<std::int64_t>(T::to_double(f));  // integer below 2^41: exact in double
  if (r > S(0.5))
    fi += 1;
  else if (r == S(0.5) && (fi & 1))
    fi += 1;  // tie: to even
  out = fi;
  return true;
}

// floor(x) as an integer, or false for NaN/Inf/|x| > 2^40.
template <class S>
bool floor_to_int(const S& x, std::int64_t& out) {
  using T = Traits<S>;
  if (!T::isfinite(x) || !(T::abs(x) <= S(double(kMaxGridCoord)))) return false;
  out = static_cast<std::int64_t>(T::to_double(tier_floor(x)));
  return true;
}

}  // namespace ff::ref
