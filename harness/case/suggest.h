// The one "did you mean" hint: every unknown name in a case file is answered through suggest().
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/case/enum_names.h"

namespace ff {

// "did you mean `NEAREST`? " (the closing space lets a caller append more), or "" when no candidate
// is near enough (nearest_name's rule). `tail` is appended to the candidate, e.g. "=..." for keys.
inline std::string suggest(std::string_view word, std::span<const std::string_view> candidates,
                           std::string_view tail = "") {
  const std::string near = nearest_name(word, candidates);
  return near.empty() ? "" : "did you mean `" + near + std::string(tail) + "`? ";
}
inline std::string suggest(std::string_view word, const std::vector<std::string_view>& candidates,
                           std::string_view tail = "") {
  return suggest(word, std::span<const std::string_view>(candidates), tail);
}

}  // namespace ff
