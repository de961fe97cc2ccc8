#include "harness/explore/generator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "harness/case/parser.h"

namespace ff::explore {
namespace {

TEST(ExploreGenerator, EveryGeneratedSceneParses) {
  for (std::uint64_t seed : {1u, 2u, 977u})
    for (std::uint64_t i = 0; i < 400; ++i) {
      const std::string text = generate_scene(seed, i);
      EXPECT_NO_THROW(parse_case_text(text, "explore/gen.case")) << "seed " << seed << " scene " << i << "\n" << text;
    }
}

TEST(ExploreGenerator, SameSeedAndIndexSameText) {
  EXPECT_EQ(generate_scene(7, 42), generate_scene(7, 42));
  EXPECT_NE(generate_scene(7, 42), generate_scene(7, 43));
  EXPECT_NE(generate_scene(7, 42), generate_scene(8, 42));
}

// The grammar reaches every construct the brief lists; a weight set to 0 by mistake fails here.
TEST(ExploreGenerator, GrammarReachesEveryConstruct) {
  std::string all;
  for (std::uint64_t i = 0; i < 3000; ++i) all += generate_scene(3, i);
  for (const char* s : {"Begin POINTS",
                        "Begin LINES",
                        "Begin LINE_STRIP",
                        "Begin LINE_LOOP",
                        "Begin TRIANGLES",
                        "Begin TRIANGLE_STRIP",
                        "Begin TRIANGLE_FAN",
                        "Begin QUADS",
                        "Begin QUAD_STRIP",
                        "Begin POLYGON",
                        "Frustum",
                        "LookAt",
                        "LoadMatrix",
                        "MultMatrix",
                        "Rotate",
                        "Scale",
                        "ClipPlane",
                        "Enable CLIP_PLANE",
                        "SPOT_CUTOFF 90",
                        "SPOT_CUTOFF 0\n",
                        "SPOT_CUTOFF 180",
                        "SPOT_EXPONENT 128",
                        "SPOT_EXPONENT 0",
                        "SHININESS 0",
                        "SHININESS 128",
                        "LIGHT_MODEL_TWO_SIDE 1",
                        "LIGHT_MODEL_LOCAL_VIEWER 1",
                        "SEPARATE_SPECULAR_COLOR",
                        "Enable COLOR_MATERIAL",
                        "ColorMaterial BACK",
                        "  Material BACK",
                        "ShadeModel FLAT",
                        "Enable BLEND",
                        "PointSize",
                        "LineWidth",
                        "Enable NORMALIZE",
                        "Enable RESCALE_NORMAL",
                        "QUADRATIC_ATTENUATION",
                        "4.2949673e+09",
                        "Enable LIGHT7",
                        "Enable CULL_FACE",
                        "Viewport"})
    EXPECT_NE(all.find(s), std::string::npos) << s;
}

// Expected strings by hand: the shortest decimal that reads back as the same binary32.
TEST(ExploreGenerator, FormatNumberIsShortestRoundTrip) {
  EXPECT_EQ(format_number(0.0f), "0");
  EXPECT_EQ(format_number(1.0f), "1");
  EXPECT_EQ(format_number(0.1f), "0.1");
  EXPECT_EQ(format_number(-0.25f), "-0.25");
  EXPECT_EQ(format_number(1.0f / 3.0f), "0.33333334");
  EXPECT_EQ(format_number(4294967296.0f), "4.2949673e+09");  // 2^32; floats there are 512 apart
  EXPECT_EQ(format_number(0x1p-32f), "2.3283064e-10");
  EXPECT_EQ(format_number(90.0f), "90");
  EXPECT_EQ(format_number(1e8f), "100000000");
}

}  // namespace
}  // namespace ff::explore
