// The vertex-array paths through the reference: §2.8 defines DrawArrays, DrawElements,
// DrawRangeElements and ArrayElement as the immediate-mode calls they stand for, so every twin in
// cases/arrays/fan_* must give the immediate-mode twin's outputs bit for bit (a metamorphic check:
// the expected value is the other path's output, not this code's).
#include <gtest/gtest.h>

#include <filesystem>

#include "harness/case/parser.h"
#include "harness/play/ref_context.h"
#include "harness/play/ref_testing.h"

namespace ff {
namespace {

namespace fs = std::filesystem;

RefRun run(const std::string& file) {
  RefOptions o;
  o.tier = Tier::Double;
  return run_reference(parse_case_file(file), o);
}

TEST(ArraysMetamorphic, EveryFanTwinEqualsImmediateMode) {
  const fs::path dir = fs::path(FF_SOURCE_DIR) / "cases/arrays";
  const RefRun base = run((dir / "fan_begin_end.case").string());
  ASSERT_FALSE(base.out.primitives.empty());
  int twins = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("fan_") || name == "fan_begin_end.case") continue;
    ++twins;
    const RefRun r = run(e.path().string());
    expect_same_outputs(r, base, name);
  }
  EXPECT_GE(twins, 7);
}

TEST(ArraysReference, ByteNormalZeroIsNotZero) {
  // Table 2.9: BYTE 0 -> 1/255. With the normal (127, 0, 0) = (1, 1/255, 1/255) lit along +z the
  // diffuse term is N.L = (1/255) / |N| > 0, so the third point is not black (by hand: 0.0039 * 0.5
  // in green).
  const RefRun r = run(FF_SOURCE_DIR "/cases/arrays/lit_byte_normals.case");
  ASSERT_EQ(r.out.primitives.size(), 3u);
  EXPECT_GT(r.out.primitives[2].v[0].color[0], 0.0);
  EXPECT_LT(r.out.primitives[2].v[0].color[0], 0.01);
}

}  // namespace
}  // namespace ff
