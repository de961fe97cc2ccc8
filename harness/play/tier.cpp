#include "harness/play/tier.h"

#include <stdexcept>

#include "harness/base/suggest.h"

namespace ff {

std::vector<std::string> tier_names() {
  std::vector<std::string> out;
  for (Tier t : kAllTiers) out.emplace_back(tier_name(t));
  return out;
}

Tier parse_tier(const std::string& s) {
  for (Tier t : kAllTiers)
    if (s == tier_name(t)) return t;
  throw std::invalid_argument("unknown tier '" + s + "'; " + did_you_mean(s, tier_names()) +
                              "tiers: " + join_names(tier_names()));
}

}  // namespace ff
