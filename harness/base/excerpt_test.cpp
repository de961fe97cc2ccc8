#include "harness/base/excerpt.h"

#include <gtest/gtest.h>

namespace ff {
namespace {

TEST(Excerpt, ShortTextIsQuotedWhole) {
  EXPECT_EQ(excerpt("LIGHT0"), "LIGHT0");
  EXPECT_EQ(excerpt(std::string(kExcerptBytes, 'x')), std::string(kExcerptBytes, 'x'));
}

TEST(Excerpt, LongTextIsCutAndSaysItsLength) {
  // 10^8 bytes, as the hostile token of issue 15 item 2: the excerpt is 80 bytes plus the suffix.
  const std::string huge(100'000'000, 'A');
  const std::string e = excerpt(huge);
  EXPECT_EQ(e, std::string(80, 'A') + "\xE2\x80\xA6 (100000000 bytes)");
}

TEST(Excerpt, NeverCutsInsideAUtf8Character) {
  // "é" is C3 A9; with the cut at byte 5 of "abcdé..." (after C3), the excerpt backs up to byte 4.
  const std::string s = "abcd\xC3\xA9" + std::string(20, 'z');
  EXPECT_EQ(excerpt(s, 5), "abcd\xE2\x80\xA6 (26 bytes)");
  EXPECT_EQ(excerpt(s, 6), "abcd\xC3\xA9\xE2\x80\xA6 (26 bytes)");
}

}  // namespace
}  // namespace ff
