#include "harness/report/json_input.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ff {

nlohmann::json parse_json_bounded(const std::string& text, const std::string& what, int maxDepth) {
  // RFC 8259 §7: inside a string only '"' ends it and '\' escapes the next character, so brackets
  // there are not structure. Outside strings every '[' / '{' opens a level.
  int depth = 0;
  bool inString = false;
  long line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"')
      inString = true;
    else if (c == '[' || c == '{') {
      if (++depth > maxDepth)
        throw InputFileError(what + ":" + std::to_string(line) + ": JSON nests deeper than " +
                             std::to_string(maxDepth) + " levels");
    } else if (c == ']' || c == '}')
      --depth;
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number out of range (out_of_range.406)
    throw InputFileError(what + ": not valid JSON: " + e.what());
  }
}

std::string read_input_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputFileError(path + ": not a readable regular file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputFileError(path + ": cannot read");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace ff
