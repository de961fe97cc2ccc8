// The bench's growth curves at the extremes: each tier against MPFR on the same binary32 inputs, as a
// far clipped endpoint, a shininess near n·h = 1, a huge or tiny normal and a long DDA line grow.
#pragma once
#include <nlohmann/json.hpp>

namespace ff {

nlohmann::json growth_section();

}  // namespace ff
