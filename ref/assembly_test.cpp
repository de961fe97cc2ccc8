// Provoking vertices by GL 3.2 §2.19 Table 2.12 (1-based there, 0-based here), per primitive type.
#include "ref/assembly.h"

#include <gtest/gtest.h>

namespace ff::ref {
namespace {

// The provoking vertex of every line / polygon primitive, as indices into the Begin/End vertices.
std::vector<std::size_t> provoking(gl::Enum mode, std::size_t n, Provoking pv) {
  std::vector<std::size_t> out;
  assemble(
      mode, n, pv, [&](std::size_t i) { out.push_back(i); },
      [&](const AssembledLine& l) { out.push_back(l.provoking); },
      [&](const AssembledPolygon& p) { out.push_back(p.v[p.provoking]); });
  return out;
}
using V = std::vector<std::size_t>;

TEST(Provoking, TableTwoTwelveFirstConvention) {
  EXPECT_EQ(provoking(gl::LINES, 4, Provoking::First), (V{0, 2}));              // 2i-1
  EXPECT_EQ(provoking(gl::LINE_STRIP, 3, Provoking::First), (V{0, 1}));         // i
  EXPECT_EQ(provoking(gl::LINE_LOOP, 3, Provoking::First), (V{0, 1, 2}));       // i; closing n
  EXPECT_EQ(provoking(gl::TRIANGLES, 6, Provoking::First), (V{0, 3}));          // 3i-2
  EXPECT_EQ(provoking(gl::TRIANGLE_STRIP, 5, Provoking::First), (V{0, 1, 2}));  // i
  EXPECT_EQ(provoking(gl::TRIANGLE_FAN, 4, Provoking::First), (V{1, 2}));       // i+1
  // Quads under FIRST: 4i-3 / 2i-1 only where QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is TRUE; the
  // reference models FALSE, so they keep LAST's 4i / 2i+2.
  EXPECT_EQ(provoking(gl::QUADS, 8, Provoking::First), (V{3, 7}));
  EXPECT_EQ(provoking(gl::QUAD_STRIP, 6, Provoking::First), (V{3, 5}));
  EXPECT_EQ(provoking(gl::POLYGON, 5, Provoking::First), (V{0}));               // 1
}

TEST(Provoking, TableTwoTwelveLastConvention) {
  EXPECT_EQ(provoking(gl::LINES, 4, Provoking::Last), (V{1, 3}));              // 2i
  EXPECT_EQ(provoking(gl::LINE_STRIP, 3, Provoking::Last), (V{1, 2}));         // i+1
  EXPECT_EQ(provoking(gl::LINE_LOOP, 3, Provoking::Last), (V{1, 2, 0}));       // i+1; closing 1
  EXPECT_EQ(provoking(gl::TRIANGLES, 6, Provoking::Last), (V{2, 5}));          // 3i
  EXPECT_EQ(provoking(gl::TRIANGLE_STRIP, 5, Provoking::Last), (V{2, 3, 4}));  // i+2
  EXPECT_EQ(provoking(gl::TRIANGLE_FAN, 4, Provoking::Last), (V{2, 3}));       // i+2
  EXPECT_EQ(provoking(gl::QUADS, 8, Provoking::Last), (V{3, 7}));              // 4i
  EXPECT_EQ(provoking(gl::QUAD_STRIP, 6, Provoking::Last), (V{3, 5}));         // 2i+2
  EXPECT_EQ(provoking(gl::POLYGON, 5, Provoking::Last), (V{0}));               // 1 under both
}

TEST(Assembly, StippleResetOnlyForLinesAndAtBegin) {
  // §3.4.2: reset before each LINES segment; a strip or loop resets only at its first segment.
  std::vector<bool> lines, loop;
  auto none = [](std::size_t) {};
  auto nopoly = [](const AssembledPolygon&) {};
  assemble(
      gl::LINES, 6, Provoking::Last, none, [&](const AssembledLine& l) { lines.push_back(l.resetStipple); }, nopoly);
  assemble(
      gl::LINE_LOOP, 3, Provoking::Last, none, [&](const AssembledLine& l) { loop.push_back(l.resetStipple); }, nopoly);
  EXPECT_EQ(lines, (std::vector<bool>{true, true, true}));
  EXPECT_EQ(loop, (std::vector<bool>{true, false, false}));
}

TEST(Assembly, EdgeFlagsOnlyForSeparatePrimitivesAndPolygon) {
  // §2.6.2: POLYGON, TRIANGLES, QUADS carry the edge flags; strips and fans do not.
  auto flags = [](gl::Enum mode) {
    bool f = false;
    assemble(
        mode, 4, Provoking::Last, [](std::size_t) {}, [](const AssembledLine&) {},
        [&](const AssembledPolygon& p) { f = p.edgeFlags; });
    return f;
  };
  EXPECT_TRUE(flags(gl::TRIANGLES));
  EXPECT_TRUE(flags(gl::QUADS));
  EXPECT_TRUE(flags(gl::POLYGON));
  EXPECT_FALSE(flags(gl::TRIANGLE_STRIP));
  EXPECT_FALSE(flags(gl::TRIANGLE_FAN));
  EXPECT_FALSE(flags(gl::QUAD_STRIP));
}

}  // namespace
}  // namespace ff::ref
