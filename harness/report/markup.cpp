#include "harness/report/markup.h"

namespace ff {

std::size_t utf8_len(std::string_view s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  return n;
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
