// SHA-256 against the FIPS 180-4 examples (NIST's published digests of "abc", the empty message
// and the 448-bit two-block message).
#include "harness/report/sha256.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace ff {
namespace {

std::string hex(std::string_view s) {
  std::string o;
  char b[3];
  for (std::uint8_t v : sha256(s)) std::snprintf(b, sizeof b, "%02x", v), o += b;
  return o;
}

TEST(Sha256, NistVectors) {
  EXPECT_EQ(hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

}  // namespace
}  // namespace ff
