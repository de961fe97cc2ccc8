// A short quotation of user text for an error message: a hostile 100 MB token must not be echoed
// into the message (twice), so messages quote at most a bounded excerpt of what they name.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace ff {

// How many bytes of a token an error message quotes.
inline constexpr std::size_t kExcerptBytes = 80;

// `text` itself when it has at most maxBytes bytes; else its first bytes (cut back to a UTF-8
// character boundary, so the excerpt never ends inside a character) followed by
// "… (N bytes)", N being the whole length.
// Inline, so that code compiled on its own (the fuzz target) needs no extra source.
inline std::string excerpt(std::string_view text, std::size_t maxBytes = kExcerptBytes) {
  if (text.size() <= maxBytes) return std::string(text);
  std::size_t cut = maxBytes;
  // A UTF-8 continuation byte is 10xxxxxx: back up to the lead byte of the character it belongs to,
  // at most 3 bytes (the longest character is 4 bytes, RFC 3629 section 3).
  for (int back = 0; back < 3 && cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80; ++back) --cut;
  return std::string(text.substr(0, cut)) + "\xE2\x80\xA6 (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace ff
