// §2.8 array components: sizes, and the Table 2.9 linear map for integer normals and colours.
// Expected values by hand from the map: unsigned c -> c / (2^b - 1), signed c -> (2c + 1) / (2^b - 1).
#include "ref/arrays.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

namespace ff::ref {
namespace {

template <class T>
double conv(gl::Enum type, T v, bool normalized) {
  std::uint8_t b[8] = {};
  std::memcpy(b, &v, sizeof v);
  return component(type, b, normalized);
}

TEST(Arrays, ComponentBytes) {
  EXPECT_EQ(component_bytes(gl::BYTE), 1);
  EXPECT_EQ(component_bytes(gl::UNSIGNED_SHORT), 2);
  EXPECT_EQ(component_bytes(gl::FLOAT), 4);
  EXPECT_EQ(component_bytes(gl::DOUBLE), 8);
  EXPECT_EQ(component_bytes(gl::LIGHTING), 0);
}

TEST(Arrays, SignedIntegersMapLinearlyMaxToOneMinToMinusOne) {
  EXPECT_EQ(conv(gl::BYTE, std::int8_t{127}, true), 1.0);      // (254 + 1) / 255
  EXPECT_EQ(conv(gl::BYTE, std::int8_t{-128}, true), -1.0);    // (-256 + 1) / 255
  EXPECT_EQ(conv(gl::BYTE, std::int8_t{0}, true), 1.0 / 255);  // 0 does not map to 0
  EXPECT_EQ(conv(gl::SHORT, std::int16_t{0}, true), 1.0 / 65535);
  EXPECT_EQ(conv(gl::SHORT, std::int16_t{32767}, true), 1.0);
  EXPECT_EQ(conv(gl::INT, std::int32_t{-2147483647 - 1}, true), -1.0);
}

TEST(Arrays, UnsignedIntegersMapZeroToZeroMaxToOne) {
  EXPECT_EQ(conv(gl::UNSIGNED_BYTE, std::uint8_t{255}, true), 1.0);
  EXPECT_EQ(conv(gl::UNSIGNED_BYTE, std::uint8_t{0}, true), 0.0);
  EXPECT_EQ(conv(gl::UNSIGNED_BYTE, std::uint8_t{51}, true), 0.2);  // 51 / 255 = 1/5, rounded once
  EXPECT_EQ(conv(gl::UNSIGNED_SHORT, std::uint16_t{65535}, true), 1.0);
  EXPECT_EQ(conv(gl::UNSIGNED_INT, std::uint32_t{4294967295u}, true), 1.0);
}

TEST(Arrays, PositionsAndIndicesKeepTheirValue) {
  EXPECT_EQ(conv(gl::SHORT, std::int16_t{-7}, false), -7.0);
  EXPECT_EQ(conv(gl::UNSIGNED_INT, std::uint32_t{70000}, false), 70000.0);
  EXPECT_EQ(conv(gl::FLOAT, 0.1f, false), double(0.1f));
  EXPECT_EQ(conv(gl::DOUBLE, 0.1, false), 0.1);
}

TEST(Arrays, ElementAddressHonoursStride) {
  const std::uint8_t block[64] = {};
  ClientArray a{true, 2, gl::FLOAT, 0, block};
  EXPECT_EQ(a.element(3), block + 24);  // packed: 2 floats = 8 bytes per element
  a.stride = 12;
  EXPECT_EQ(a.element(3), block + 36);
}

}  // namespace
}  // namespace ff::ref
