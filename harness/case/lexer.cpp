#include "harness/case/lexer.h"

#include <mpfr.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "harness/case/error.h"

namespace ff {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

bool scan_digits(std::string_view t, std::size_t& i, bool hex) {
  const std::size_t start = i;
  while (i < t.size() &&
         (hex ? std::isxdigit(static_cast<unsigned char>(t[i])) : std::isdigit(static_cast<unsigned char>(t[i]))))
    ++i;
  return i > start;
}

// Whether the significand (before the exponent) has a non-zero digit: a value that is not zero.
bool significand_nonzero(std::string_view t, bool hex) {
  std::size_t i = t.find_first_not_of("+-");
  if (hex) i += 2;
  for (; i < t.size(); ++i) {
    const char c = t[i];
    if (hex ? (c == 'p' || c == 'P') : (c == 'e' || c == 'E')) break;
    if (std::isxdigit(static_cast<unsigned char>(c)) && c != '0') return true;
  }
  return false;
}

// A hex float is exact iff its value (read at a precision wide enough to hold every digit)
// equals the binary32 that strtof rounded it to.
bool hex_exact_in_binary32(const std::string& t, float f) {
  mpfr_t x;
  mpfr_init2(x, static_cast<mpfr_prec_t>(4 * t.size() + 16));
  const int inexactRead = mpfr_strtofr(x, t.c_str(), nullptr, 0, MPFR_RNDN);
  const bool exact = inexactRead == 0 && mpfr_cmp_d(x, static_cast<double>(f)) == 0;
  mpfr_clear(x);
  return exact;
}

std::string hexfloat(float f) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%a", static_cast<double>(f));
  return buf;
}

constexpr const char* kNumberHint =
    "numbers are decimal (0.5, -2, 1e-3) or C hex floats (0x1.8p-1); nan, inf, -inf need @robustness";

}  // namespace

Line split_line(std::string_view raw, int number, const std::string& file) {
  if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
  Line L;
  L.number = number;
  L.body = std::string(raw.substr(0, raw.find('#')));
  for (std::size_t i = 0; i < L.body.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(L.body[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      throw UserError({file, number, static_cast<int>(i) + 1}, "control character in case file", hex,
                      "case files are plain text; remove the character (only tabs and spaces separate tokens)");
    }
  }
  for (std::size_t i = 0; i < L.body.size();) {
    if (is_blank(L.body[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < L.body.size() && !is_blank(L.body[j])) ++j;
    L.tokens.push_back({L.body.substr(i, j - i), static_cast<int>(i) + 1});
    i = j;
  }
  return L;
}

std::vector<std::string_view> physical_lines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte order mark
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

std::string trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return std::string(s);
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::string join(std::span<const std::string_view> names, std::string_view sep) {
  std::string s;
  for (std::string_view n : names) s += (s.empty() ? "" : std::string(sep)) + std::string(n);
  return s;
}

// decimal: [+-]? (D+ (. D*)? | . D+) ([eE] [+-]? D+)?    hex: [+-]? 0x (H+ (. H*)? | . H+) ([pP] [+-]? D+)?
// special: nan, inf, +inf, -inf
NumKind classify_number(std::string_view t) {
  if (t == "nan" || t == "inf" || t == "+inf" || t == "-inf") return NumKind::Special;
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  const bool hex = t.size() >= i + 2 && t[i] == '0' && (t[i + 1] == 'x' || t[i + 1] == 'X');
  if (hex) i += 2;
  const bool whole = scan_digits(t, i, hex);
  bool frac = false;
  if (i < t.size() && t[i] == '.') ++i, frac = scan_digits(t, i, hex);
  if (!whole && !frac) return NumKind::Bad;
  if (i < t.size() && (hex ? (t[i] == 'p' || t[i] == 'P') : (t[i] == 'e' || t[i] == 'E'))) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!scan_digits(t, i, false)) return NumKind::Bad;
  }
  if (i != t.size()) return NumKind::Bad;
  return hex ? NumKind::Hex : NumKind::Decimal;
}

float parse_binary32(const std::string& file, int line, int col, std::string_view text, bool robust) {
  auto fail = [&](std::string msg, std::string hint) -> void {
    throw UserError({file, line, col}, std::move(msg), std::string(text), std::move(hint));
  };
  const std::string s(text);
  const NumKind kind = classify_number(text);
  if (kind == NumKind::Bad) fail("`" + s + "` is not a number", kNumberHint);
  if (kind == NumKind::Special && !robust)
    fail("`" + s + "` is only allowed in an @robustness case",
         "add an `@robustness` line to the file to send nan/inf to GL on purpose");
  errno = 0;
  const float f = std::strtof(s.c_str(), nullptr);
  if (kind == NumKind::Special) return f;
  if (std::isinf(f))
    fail("`" + s + "` is outside the binary32 range",
         "the largest float is 3.40282347e38 (0x1.fffffep127); infinity is `inf`, under @robustness");
  if (f == 0.0f && significand_nonzero(text, kind == NumKind::Hex))
    fail("`" + s + "` underflows to zero in binary32",
         "the smallest positive float is 1.4e-45 (0x1p-149); write 0 for zero");
  if (kind == NumKind::Hex && !hex_exact_in_binary32(s, f))
    fail("hex float `" + s + "` is not exactly a binary32 value",
         "binary32 has a 24-bit significand; the nearest one is " + hexfloat(f) +
             " (write a decimal if rounding is intended)");
  return f;
}

}  // namespace ff
