#include "harness/report/markup.h"

namespace ff {

namespace {

bool in(unsigned char c, unsigned lo, unsigned hi) { return c >= lo && c <= hi; }

}  // namespace

// RFC 3629 §4's grammar, byte by byte: the second byte's range depends on the first, which is
// what rules out overlong forms (C0, C1, E0 80-9F, F0 80-8F), the surrogates U+D800-DFFF (ED A0-BF)
// and code points above U+10FFFF (F4 90-BF, F5-FF).
std::size_t utf8_len(std::string_view s, std::size_t i) {
  if (i >= s.size()) return 0;
  auto at = [&](std::size_t k) -> unsigned char { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0; };
  const unsigned char c = at(0);
  if (c < 0x80) return 1;
  auto tail = [&](std::size_t k) { return in(at(k), 0x80, 0xBF); };
  if (in(c, 0xC2, 0xDF)) return tail(1) ? 2 : 0;
  if (c == 0xE0) return in(at(1), 0xA0, 0xBF) && tail(2) ? 3 : 0;
  if (in(c, 0xE1, 0xEC) || in(c, 0xEE, 0xEF)) return tail(1) && tail(2) ? 3 : 0;
  if (c == 0xED) return in(at(1), 0x80, 0x9F) && tail(2) ? 3 : 0;
  if (c == 0xF0) return in(at(1), 0x90, 0xBF) && tail(2) && tail(3) ? 4 : 0;
  if (in(c, 0xF1, 0xF3)) return tail(1) && tail(2) && tail(3) ? 4 : 0;
  if (c == 0xF4) return in(at(1), 0x80, 0x8F) && tail(2) && tail(3) ? 4 : 0;
  return 0;  // 80-C1 (a lone continuation byte or an overlong lead), F5-FF
}

std::string valid_utf8(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_len(s, i);
    if (n == 0) {
      o += "\xEF\xBF\xBD";
      ++i;
    } else {
      o.append(s.substr(i, n));
      i += n;
    }
  }
  return o;
}

std::string escape_markup(std::string_view s, Markup m) {
  const bool xml = m == Markup::Xml;
  std::string o;
  o.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const std::size_t n = utf8_len(s, i);
    const bool control = c < 0x20 && c != '\t' && c != '\n' && !(xml && c == '\r');
    if (n == 0 || control || (!xml && c == 0x7F)) {
      o += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += xml ? "&apos;" : "&#39;"; break;
      case '\r': o += "&#13;"; break;
      default: o.append(s.substr(i, n));
    }
    i += n;
  }
  return o;
}

}  // namespace ff
