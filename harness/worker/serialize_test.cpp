#include "harness/worker/serialize.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <memory>
#include <limits>
#include <random>

namespace ff {
namespace {

// A payload exercising every field, with values that must survive bit-exactly: -0, NaN, denormal,
// infinity, and an info string holding a NUL byte.
Outputs sample_outputs() {
  Outputs o;
  OutPrimitive pt{PrimKind::Point, {}, 0};
  OutVertex v;
  v.x = 10.25;
  v.y = -0.0;
  v.z = std::numeric_limits<double>::denorm_min();
  v.w = 1;
  v.color[0] = std::numeric_limits<double>::quiet_NaN();
  v.secondary[2] = std::numeric_limits<double>::infinity();
  pt.v.push_back(v);
  o.primitives.push_back(pt);
  o.primitives.push_back({PrimKind::Polygon, {v, v, v}, 2});
  o.primitives.push_back({PrimKind::LineReset, {v, v}, 1});
  o.image.width = 3;
  o.image.height = 2;
  for (int i = 0; i < 24; ++i) o.image.rgba.push_back(static_cast<float>(i) / 7.f);
  o.image.rgba[5] = -0.f;
  o.coverage = {Coverage::Must, Coverage::May, Coverage::MustNot, Coverage::Near};
  o.writers = {1, 2, 0, 255};
  RasterPosRecord rp;
  rp.valid = false;
  rp.pos[1] = -0.0, rp.color[2] = std::numeric_limits<double>::quiet_NaN(), rp.secondary[0] = 0.25;
  rp.distance = 7.5, rp.zDistance = 3, rp.wBound = 1e-9, rp.distanceBound = 2e-7;
  o.rasterPos = {rp, RasterPosRecord{}};
  o.feedbackType = 0x0602;  // GL_3D_COLOR
  o.feedback = {1793.f, 1.5f, -0.f, std::numeric_limits<float>::infinity()};
  o.glErrors = {0x0500, 0x0502};
  o.info = {{"GL_RENDERER", "llvmpipe"}, {std::string("nul\0key", 7), ""}};
  return o;
}

template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same(const OutVertex& a, const OutVertex& b) {
  for (auto [x, y] : {std::pair{a.x, b.x}, {a.y, b.y}, {a.z, b.z}, {a.w, b.w}}) EXPECT_TRUE(same_bits(x, y));
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(same_bits(a.color[i], b.color[i]));
    EXPECT_TRUE(same_bits(a.secondary[i], b.secondary[i]));
  }
}

TEST(Serialize, RoundTripsEveryFieldBitExactly) {
  const Outputs in = sample_outputs();
  Outputs out;
  std::string err;
  ASSERT_TRUE(deserialize(serialize(in), out, err)) << err;
  ASSERT_EQ(out.primitives.size(), in.primitives.size());
  for (std::size_t i = 0; i < in.primitives.size(); ++i) {
    EXPECT_EQ(out.primitives[i].kind, in.primitives[i].kind);
    EXPECT_EQ(out.primitives[i].drawIndex, in.primitives[i].drawIndex);
    ASSERT_EQ(out.primitives[i].v.size(), in.primitives[i].v.size());
    for (std::size_t k = 0; k < in.primitives[i].v.size(); ++k)
      expect_same(out.primitives[i].v[k], in.primitives[i].v[k]);
  }
  EXPECT_EQ(out.image.width, 3);
  EXPECT_EQ(out.image.height, 2);
  ASSERT_EQ(out.image.rgba.size(), in.image.rgba.size());
  for (std::size_t i = 0; i < in.image.rgba.size(); ++i) EXPECT_TRUE(same_bits(out.image.rgba[i], in.image.rgba[i]));
  EXPECT_EQ(out.coverage, in.coverage);
  EXPECT_EQ(out.writers, in.writers);
  ASSERT_EQ(out.rasterPos.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const RasterPosRecord &a = in.rasterPos[i], &b = out.rasterPos[i];
    EXPECT_EQ(a.valid, b.valid);
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(same_bits(a.pos[k], b.pos[k]));
      EXPECT_TRUE(same_bits(a.color[k], b.color[k]));
      EXPECT_TRUE(same_bits(a.secondary[k], b.secondary[k]));
    }
    for (auto [x, y] : {std::pair{a.distance, b.distance}, {a.zDistance, b.zDistance}, {a.wBound, b.wBound},
                        {a.distanceBound, b.distanceBound}})
      EXPECT_TRUE(same_bits(x, y));
  }
  EXPECT_EQ(out.feedbackType, 0x0602u);
  ASSERT_EQ(out.feedback.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(same_bits(out.feedback[i], in.feedback[i]));
  EXPECT_EQ(out.glErrors, in.glErrors);
  EXPECT_EQ(out.info, in.info);
}

TEST(Serialize, EmptyOutputsRoundTrip) {
  Outputs out;
  out.glErrors = {7};  // must be overwritten, not appended to
  std::string err;
  ASSERT_TRUE(deserialize(serialize(Outputs{}), out, err)) << err;
  EXPECT_TRUE(out.primitives.empty());
  EXPECT_TRUE(out.glErrors.empty());
  EXPECT_EQ(out.image.width, 0);
}

TEST(Serialize, RejectsEveryTruncationPrefix) {
  const std::string bytes = serialize(sample_outputs());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    Outputs out;
    std::string err;
    EXPECT_FALSE(deserialize(bytes.substr(0, n), out, err)) << "prefix of " << n << " bytes accepted";
    EXPECT_FALSE(err.empty());
  }
}

TEST(Serialize, RejectsEverySingleByteChange) {
  // FNV-1a maps a one-byte change of the body to a different hash (each step is a bijection of the
  // state), and header bytes are checked directly, so every flip must be caught.
  const std::string bytes = serialize(sample_outputs());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x5a);
    Outputs out;
    std::string err;
    EXPECT_FALSE(deserialize(bad, out, err)) << "flip at byte " << i << " accepted";
  }
}

TEST(Serialize, RejectsTrailingBytesAndGarbage) {
  Outputs out;
  std::string err;
  EXPECT_FALSE(deserialize(serialize(sample_outputs()) + "x", out, err));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string g(rng() % 300, '\0');
    for (char& c : g) c = static_cast<char>(rng());
    if (trial % 2 == 0 && g.size() >= 6) std::memcpy(g.data(), "FFOUT", 6);  // past the magic check
    EXPECT_FALSE(deserialize(g, out, err));
  }
}

// Builds a payload by hand (the documented format, not serialize()) whose checksum is right but whose
// primitive count claims 2^32-1 entries: it must be refused before anything is allocated.
TEST(Serialize, RejectsHugeCountsWithValidChecksum) {
  std::string body(4, '\xff');
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64, by its published definition
  for (unsigned char c : body) h = (h ^ c) * 0x100000001b3ull;
  std::string p("FFOUT\0", 6);
  auto le = [&](std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) p.push_back(static_cast<char>(v >> (8 * i)));
  };
  le(kSerializeVersion, 4);
  le(body.size(), 8);
  p += body;
  le(h, 8);
  Outputs out;
  std::string err;
  EXPECT_FALSE(deserialize(p, out, err));
  EXPECT_NE(err.find("exceeds"), std::string::npos) << err;
}

// The long-lived worker's request: a scene's name, file, size and calls come back exactly (NaN
// argument bits included); truncation and a flipped byte are refused.
TEST(Serialize, SceneRoundTripAndCorruption) {
  Scene s;
  s.file = "cases/x/y.case";
  s.name = "x/y";
  s.width = 17;
  s.height = 3;
  s.expect.feedbackType = 0x0601;  // GL_3D: the one expectation that travels
  s.calls = {Call{Op::Light, {gl::LIGHT0, gl::POSITION}, {0, 1, -0.f, std::nanf("0x123")}, 4, 2},
             Call{Op::End, {}, {}, 0, 0}};
  const std::string bytes = serialize_scene(s);
  Scene back;
  std::string err;
  ASSERT_TRUE(deserialize_scene(bytes, back, err)) << err;
  EXPECT_EQ(back.file, s.file);
  EXPECT_EQ(back.name, s.name);
  EXPECT_EQ(back.width, 17);
  EXPECT_EQ(back.expect.feedbackType, 0x0601u);
  EXPECT_EQ(back.height, 3);
  ASSERT_EQ(back.calls.size(), 2u);
  EXPECT_EQ(back.calls[0].op, Op::Light);
  EXPECT_EQ(back.calls[0].e, s.calls[0].e);
  EXPECT_EQ(back.calls[0].line, 4);
  EXPECT_EQ(back.calls[0].column, 2);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(std::memcmp(&back.calls[0].v[k], &s.calls[0].v[k], sizeof(float)), 0) << k;
  EXPECT_FALSE(deserialize_scene(bytes.substr(0, bytes.size() - 1), back, err));
  std::string flipped = bytes;
  flipped[20] ^= 0x40;
  EXPECT_FALSE(deserialize_scene(flipped, back, err));
  EXPECT_NE(err.find("checksum"), std::string::npos) << err;
}

// Vertex-array data (Call::data) travels with the scene: a block two calls share arrives once and is
// shared again, byte for byte; a call without one has none.
TEST(Serialize, SceneArrayBlocksTravelOnceAndStayShared) {
  auto block = std::make_shared<const std::vector<std::uint8_t>>(std::vector<std::uint8_t>{1, 2, 0, 255, 7});
  Scene s;
  s.width = s.height = 4;
  s.calls.resize(3);
  s.calls[0].op = Op::VertexPointer;
  s.calls[0].data = block;
  s.calls[1].op = Op::ColorPointer;
  s.calls[1].data = block;
  s.calls[2].op = Op::End;
  Scene back;
  std::string err;
  ASSERT_TRUE(deserialize_scene(serialize_scene(s), back, err)) << err;
  ASSERT_EQ(back.calls.size(), 3u);
  ASSERT_TRUE(back.calls[0].data);
  EXPECT_EQ(*back.calls[0].data, *block);
  EXPECT_EQ(back.calls[0].data, back.calls[1].data);
  EXPECT_FALSE(back.calls[2].data);
}

}  // namespace
}  // namespace ff
