// "Did you mean": the closest of a list of valid spellings to a misspelt word, for every usage hint.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace ff {

// The valid spelling closest to `word` (Levenshtein distance, case-insensitive), or "" when none is within max(2,
// |word|/3) edits (a guess that far off would mislead more than it helps).
std::string suggest(std::string_view word, const std::vector<std::string>& valid);

// "did you mean 'x'? " when suggest() finds one, else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& valid);

// "a, b, c": for "expected one of" lists.
std::string join_names(const std::vector<std::string>& names, std::string_view sep = ", ");

}  // namespace ff
