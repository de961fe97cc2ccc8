// The case format's lexical layer (docs/case-format.md): physical lines, comments, tokens with
// their columns, and the binary32 number rules every numeric argument goes through.
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ff {

struct Token {
  std::string text;
  int col = 0;  // 1-based column of the token's first character (a tab counts as one column)
  int end() const { return col + static_cast<int>(text.size()); }  // column just past it
};

struct Line {
  int number = 0;
  std::string body;  // the line without its comment
  std::vector<Token> tokens;
};

// Splits one physical line: '#' starts a comment anywhere; tokens are runs of non-blanks.
// A control character (other than tab, or a final CR) is a UserError: it is invisible in an editor.
Line split_line(std::string_view raw, int number, const std::string& file);

// The text's lines without their '\n' (a leading UTF-8 byte order mark is dropped).
std::vector<std::string_view> physical_lines(std::string_view text);

std::string trim(std::string_view s);
std::string upper(std::string_view s);
std::string join(std::span<const std::string_view> names, std::string_view sep = ", ");

// decimal: [+-]? (D+ (. D*)? | . D+) ([eE] [+-]? D+)?    hex: [+-]? 0x (H+ (. H*)? | . H+) ([pP] [+-]? D+)?
// special: nan, inf, +inf, -inf
enum class NumKind { Decimal, Hex, Special, Bad };
NumKind classify_number(std::string_view t);

// The binary32 a number token denotes: decimals round to nearest, hex floats must be exact.
// A UserError at file:line:col for a non-number, an overflow, an underflow to zero, an inexact hex
// float, or nan/inf outside an @robustness case (`robust` false).
float parse_binary32(const std::string& file, int line, int col, std::string_view text, bool robust);

}  // namespace ff
