// The UTF-8 check against RFC 3629 §4's grammar and the escaper built on it. Expected values are
// the RFC's table (which byte ranges may follow which lead byte), worked by hand per sequence.
#include "harness/report/markup.h"

#include <gtest/gtest.h>

#include <string>

namespace ff {
namespace {

const std::string kFFFD = "\xEF\xBF\xBD";

TEST(Utf8, AcceptsEachFormAtItsLimits) {
  EXPECT_EQ(utf8_len("\x7F", 0), 1u);
  EXPECT_EQ(utf8_len("\xC2\x80", 0), 2u);          // U+0080, the smallest 2-byte value
  EXPECT_EQ(utf8_len("\xDF\xBF", 0), 2u);          // U+07FF
  EXPECT_EQ(utf8_len("\xE0\xA0\x80", 0), 3u);      // U+0800, the smallest 3-byte value
  EXPECT_EQ(utf8_len("\xED\x9F\xBF", 0), 3u);      // U+D7FF, just below the surrogates
  EXPECT_EQ(utf8_len("\xEE\x80\x80", 0), 3u);      // U+E000, just above them
  EXPECT_EQ(utf8_len("\xF0\x90\x80\x80", 0), 4u);  // U+10000
  EXPECT_EQ(utf8_len("\xF4\x8F\xBF\xBF", 0), 4u);  // U+10FFFF, the largest code point
}

TEST(Utf8, RejectsOverlongsSurrogatesAndBeyondU10FFFF) {
  for (const char* bad : {"\xC0\xBC",                           // '<' as an overlong 2-byte form
                          "\xC1\xBF",                           // overlong U+007F
                          "\xE0\x9F\xBF",                       // overlong U+07FF
                          "\xF0\x8F\xBF\xBF",                   // overlong U+FFFF
                          "\xED\xA0\x80",                       // U+D800, a surrogate
                          "\xED\xBF\xBF",                       // U+DFFF
                          "\xF4\x90\x80\x80",                   // U+110000
                          "\xF5\x80\x80\x80",                   // lead byte past F4
                          "\xFF", "\x80", "\xC2", "\xE1\x80"})  // not a lead byte; truncated
    EXPECT_EQ(utf8_len(bad, 0), 0u) << "bytes of length " << std::string(bad).size();
}

TEST(Utf8, ValidUtf8ReplacesEachBadByte) {
  EXPECT_EQ(valid_utf8("LIGHT\xED\xA0\x80"), "LIGHT" + kFFFD + kFFFD + kFFFD);
  EXPECT_EQ(valid_utf8("a\xC0\xBC"
                       "b"),
            "a" + kFFFD + kFFFD + "b");
  EXPECT_EQ(valid_utf8("caf\xC3\xA9"), "caf\xC3\xA9");
}

TEST(EscapeMarkup, BadBytesBecomeReplacementInXmlAndHtml) {
  for (Markup m : {Markup::Xml, Markup::Html}) {
    EXPECT_EQ(escape_markup("x\xC0\xBCy", m), "x" + kFFFD + kFFFD + "y");
    EXPECT_EQ(escape_markup("\xF4\x90\x80\x80", m), kFFFD + kFFFD + kFFFD + kFFFD);
    EXPECT_EQ(escape_markup("\xF0\x9F\x98\x80", m), "\xF0\x9F\x98\x80");  // U+1F600 kept
  }
  EXPECT_EQ(escape_markup("'", Markup::Xml), "&apos;");
  EXPECT_EQ(escape_markup("'", Markup::Html), "&#39;");
}

}  // namespace
}  // namespace ff
