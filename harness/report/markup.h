// Escaping text for HTML and XML (report.html, junit.xml): one routine, two dialects.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace ff {

// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629 §4: no overlong form, no surrogate,
// nothing above U+10FFFF), or 0 when there is none (also for i past the end).
std::size_t utf8_len(std::string_view s, std::size_t i);

// `s` with each byte that starts no well-formed sequence replaced by U+FFFD (one per byte).
std::string valid_utf8(std::string_view s);

enum class Markup { Html, Xml };
// Markup characters escaped; invalid UTF-8 and control characters (other than tab and newline;
// XML also keeps carriage return, as &#13;) replaced by U+FFFD, so the output is always well-formed.
// HTML also replaces DEL; the apostrophe is &#39; in HTML and &apos; in XML.
std::string escape_markup(std::string_view s, Markup m);

}  // namespace ff
