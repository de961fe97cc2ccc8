// SHA-256 (FIPS 180-4), for the report's Content-Security-Policy: the page's one script is allowed
// by its hash ('sha256-...'), so no other script and no inline event handler can run.
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

namespace ff {

std::array<std::uint8_t, 32> sha256(std::string_view bytes);

}  // namespace ff
