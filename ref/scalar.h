// Scalar tiers of the reference and their traits (sqrt, pow, cos of degrees, fma, epsilon).
// Every ref/ algorithm is `template <class S>` and does its maths through Traits<S>, so a tier
// drops in by specialising Traits. Constants (pi/180, 1/255) are built in the tier's own precision.
#pragma once
#include <cmath>
#include <limits>
#include <string_view>

// FF_NO_EXTENDED_TIERS (the Clang libFuzzer build, CMakeLists.txt "fuzzing"): no __float128 and no
// MPFR tier. Clang's libstdc++ lacks numeric_limits<__float128>, which Boost.Multiprecision needs.
#ifndef FF_NO_EXTENDED_TIERS
#include <quadmath.h>
#include <boost/multiprecision/mpfr.hpp>
#endif

namespace ff::ref {

#ifndef FF_NO_EXTENDED_TIERS
// The oracle tier: MPFR at 200 bits (Boost.Multiprecision over MPFR), expression templates off
// so that `auto` and GLM's operators see plain values.
using Mpfr = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<61>,
                                           boost::multiprecision::et_off>;  // 61 digits ≥ 200 bits
using Quad = __float128;
#endif

template <class S>
struct Traits;

template <class S>
struct IeeeTraits {
  static S sqrt(S x) { return std::sqrt(x); }
  static S pow(S x, S y) { return std::pow(x, y); }
  static S fma(S a, S b, S c) { return std::fma(a, b, c); }
  static S abs(S x) { return std::fabs(x); }
  static bool isnan(S x) { return std::isnan(x); }
  static bool isfinite(S x) { return std::isfinite(x); }
  static S epsilon() { return std::numeric_limits<S>::epsilon(); }
  static S from(double d) { return static_cast<S>(d); }
  static double to_double(S x) { return static_cast<double>(x); }
  static S pi() { return static_cast<S>(3.141592653589793238462643383279502884L); }
  // cos of an angle in degrees, exact at the multiples of 90 degrees that GL cutoffs hit (§2.14.1).
  static S cos_deg(S deg) {
    if (deg == S(90)) return S(0);
    if (deg == S(0)) return S(1);
    if (deg == S(180)) return S(-1);
    return std::cos(deg * (pi() / S(180)));
  }
};

template <>
struct Traits<float> : IeeeTraits<float> {
  static constexpr std::string_view name = "float";
};
template <>
struct Traits<double> : IeeeTraits<double> {
  static constexpr std::string_view name = "double";
};
template <>
struct Traits<long double> : IeeeTraits<long double> {
  static constexpr std::string_view name = "long-double";
};

#ifndef FF_NO_EXTENDED_TIERS
template <>
struct Traits<Quad> {
  static constexpr std::string_view name = "float128";
  static Quad sqrt(Quad x) { return sqrtq(x); }
  static Quad pow(Quad x, Quad y) { return powq(x, y); }
  static Quad fma(Quad a, Quad b, Quad c) { return fmaq(a, b, c); }
  static Quad abs(Quad x) { return fabsq(x); }
  static bool isnan(Quad x) { return isnanq(x); }
  static bool isfinite(Quad x) { return finiteq(x); }
  static Quad epsilon() { return ldexpq(Quad(1), -112); }  // FLT128_EPSILON without the Q suffix
  static Quad from(double d) { return static_cast<Quad>(d); }
  static double to_double(Quad x) { return static_cast<double>(x); }
  static Quad pi() {
    static const Quad p = acosq(Quad(-1));
    return p;
  }
  static Quad cos_deg(Quad deg) {
    if (deg == 90) return 0;
    if (deg == 0) return 1;
    if (deg == 180) return -1;
    return cosq(deg * (pi() / 180));
  }
};

template <>
struct Traits<Mpfr> {
  static constexpr std::string_view name = "mpfr";
  static Mpfr sqrt(const Mpfr& x) { return boost::multiprecision::sqrt(x); }
  static Mpfr pow(const Mpfr& x, const Mpfr& y) { return boost::multiprecision::pow(x, y); }
  static Mpfr fma(const Mpfr& a, const Mpfr& b, const Mpfr& c) { return a * b + c; }  // exact enough at 200 bits
  static Mpfr abs(const Mpfr& x) { return boost::multiprecision::abs(x); }
  static bool isnan(const Mpfr& x) { return boost::multiprecision::isnan(x); }
  static bool isfinite(const Mpfr& x) { return boost::multiprecision::isfinite(x); }
  static Mpfr epsilon() { return std::numeric_limits<Mpfr>::epsilon(); }
  static Mpfr from(double d) { return Mpfr(d); }
  static double to_double(const Mpfr& x) { return x.convert_to<double>(); }
  static Mpfr pi() { return boost::multiprecision::default_ops::get_constant_pi<Mpfr::backend_type>(); }
  // mpfr_cosu(x, 360) is cos(2*pi*x/360), correctly rounded: exactly 0 at 90 degrees.
  static Mpfr cos_deg(const Mpfr& deg) {
    Mpfr r;
    mpfr_cosu(r.backend().data(), deg.backend().data(), 360, MPFR_RNDN);
    return r;
  }
};
#endif  // FF_NO_EXTENDED_TIERS

// pow with the spec's 0^0 = 1 (§2.1.1), whatever the tier's library does.
template <class S>
S spec_pow(const S& x, const S& y) {
  if (y == S(0)) return S(1);
  if (x == S(0)) return S(0);
  return Traits<S>::pow(x, y);
}

}  // namespace ff::ref
