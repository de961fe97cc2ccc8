// The reference's precision tiers: one list (FF_TIERS), from which the enum, the names, the parser and
// every help text and hint are generated.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace ff {

// id, name on the command line and in goldens
#define FF_TIERS(X)            \
  X(Float, "float")            \
  X(Double, "double")          \
  X(LongDouble, "long-double") \
  X(Float128, "float128")      \
  X(Mpfr, "mpfr")              \
  X(SimdFloat, "simd-float") /* the SIMD batch tier (ref/simd_batch.h): float32, its own bound */

enum class Tier {
#define FF_X(id, name) id,
  FF_TIERS(FF_X)
#undef FF_X
};

inline constexpr Tier kAllTiers[] = {
#define FF_X(id, name) Tier::id,
    FF_TIERS(FF_X)
#undef FF_X
};

constexpr std::string_view tier_name(Tier t) {
  switch (t) {
#define FF_X(id, name) \
  case Tier::id: return name;
    FF_TIERS(FF_X)
#undef FF_X
  }
  return "?";
}

std::vector<std::string> tier_names();
// Throws std::invalid_argument naming the tiers, with a did-you-mean.
Tier parse_tier(const std::string& s);

}  // namespace ff
