// JSON read from files a run did not necessarily write itself (results.json from shards, a
// bench's JSON): bounded nesting, and every defect an input error that names the file.
#pragma once
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace ff {

// A malformed or hostile input file: the CLI answers exit status 2 (std::invalid_argument is its
// usage/input error), with what() naming the file.
struct InputFileError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Deeper than any file the suite writes (results.json nests 6 levels) and far below what the
// recursive formatting and destruction of a json value can take on a thread's stack.
inline constexpr int kMaxJsonDepth = 64;

// Parses `text`; `what` names the source in errors ("FILE: ..."). Throws InputFileError when the
// text is not JSON or nests arrays/objects deeper than maxDepth (checked before parsing, so a
// 100,000-deep file costs one linear scan and no recursion).
nlohmann::json parse_json_bounded(const std::string& text, const std::string& what, int maxDepth = kMaxJsonDepth);

// Reads a regular file whole (InputFileError when it cannot be read or is not a regular file).
std::string read_input_file(const std::string& path);

}  // namespace ff
