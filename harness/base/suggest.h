// "Did you mean": the closest of a list of valid spellings to a misspelt word, for every hint of the
// case language and the command line alike.
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ff {

// Levenshtein distance (insert, delete, substitute each cost 1), case-sensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, compared case-insensitively; ties go to the earlier candidate.
// A candidate that starts with `word` (3+ characters: an abbreviation) counts as 1 edit away.
// Empty when no candidate is within max(2, |word|/2) edits (a suggestion that far off misleads).
std::string nearest_name(std::string_view word, std::span<const std::string_view> candidates);

// "did you mean 'x'? " when nearest_name() finds one, else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& valid);

// "a, b, c": for "expected one of" lists.
std::string join_names(const std::vector<std::string>& names, std::string_view sep = ", ");

}  // namespace ff
