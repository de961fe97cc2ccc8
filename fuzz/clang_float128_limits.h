// Fuzz build only (tools/fuzz.sh force-includes it): Clang's libstdc++ headers leave
// std::numeric_limits<__float128> unspecialised, which GCC's gnu++20 mode provides and
// Boost.Multiprecision's interoperability checks (ref/scalar.h) require. Values: IEEE binary128.
#pragma once
#if defined(__clang__) && defined(__SIZEOF_FLOAT128__)
#include <limits>
namespace std {
template <>
struct numeric_limits<__float128> {
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true, is_integer = false, is_exact = false;
  static constexpr bool has_infinity = true, has_quiet_NaN = true, has_signaling_NaN = true;
  static constexpr float_denorm_style has_denorm = denorm_present;
  static constexpr bool has_denorm_loss = false, is_iec559 = true, is_bounded = true, is_modulo = false;
  static constexpr bool traps = false, tinyness_before = false;
  static constexpr float_round_style round_style = round_to_nearest;
  static constexpr int digits = 113, digits10 = 33, max_digits10 = 36, radix = 2;
  static constexpr int min_exponent = -16381, min_exponent10 = -4931, max_exponent = 16384, max_exponent10 = 4932;
  static constexpr __float128 min() noexcept { return 0x1p-16382Q; }
  static constexpr __float128 max() noexcept { return 0x1.ffffffffffffffffffffffffffffp16383Q; }
  static constexpr __float128 lowest() noexcept { return -max(); }
  static constexpr __float128 epsilon() noexcept { return 0x1p-112Q; }
  static constexpr __float128 round_error() noexcept { return 0.5; }
  static constexpr __float128 infinity() noexcept { return __builtin_inf(); }
  static constexpr __float128 quiet_NaN() noexcept { return __builtin_nan(""); }
  static constexpr __float128 signaling_NaN() noexcept { return __builtin_nans(""); }
  static constexpr __float128 denorm_min() noexcept { return 0x1p-16494Q; }
};
}  // namespace std
#endif
