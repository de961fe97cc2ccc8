// Escaping text for HTML and XML (report.html, junit.xml): one routine, two dialects.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace ff {

// Length of the valid UTF-8 sequence at s[i], or 0 when there is none.
std::size_t utf8_len(std::string_view s, std::size_t i);

enum class Markup { Html, Xml };
// Markup characters escaped; invalid UTF-8 and control characters (other than tab and newline;
// XML also keeps carriage return, as &#13;) replaced by U+FFFD, so the output is always well-formed.
// HTML also replaces DEL; the apostrophe is &#39; in HTML and &apos; in XML.
std::string escape_markup(std::string_view s, Markup m);

}  // namespace ff
