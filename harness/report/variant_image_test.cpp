// Tests of `run --variant`'s picture (harness/report/variant_image.h): the names, and the image it writes for
// the seed's large triangle. Expected values are hand calculations (shown beside each).
#include "harness/report/variant_image.h"

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "harness/case/parser.h"

namespace ff {
namespace {

namespace fs = std::filesystem;

TEST(VariantImage, NamesRoundTripAndAnUnknownNameListsTheKnownOnes) {
  EXPECT_EQ(parse_named_variant("phong"), NamedVariant::phong);
  EXPECT_EQ(variant_name(NamedVariant::phong), "phong");
  EXPECT_EQ(variant_label(NamedVariant::phong), "Phong (not GL)");
  EXPECT_EQ(variants_for(NamedVariant::phong).shading, ref::Shading::Phong);
  EXPECT_EQ(variants_for(NamedVariant::phong).mutant, ref::Mutant::None);  // a variant is not a mutant
  try {
    parse_named_variant("gouraud-ish");
    FAIL() << "an unknown name must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gouraud-ish"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("phong"), std::string::npos);
  }
}

// cases/seed/shading_triangle_gouraud.case: every corner lights to red 0.2436 (its comment's hand
// calculation), which GL interpolates unchanged; Phong's centroid pixel (32, 32) has normal (0,0,1):
// red 0.1 + 0.8·0.2 + 0.5 = 0.76, green and blue clamped to 1. The PNG is 8-bit, top row first, so
// the pixel is PNG row 63 - 32 = 31 and the values are within 1/255 of the hand ones.
TEST(VariantImage, WritesThePhongPictureOfTheSeedTriangle) {
  const Scene s = parse_case_file(std::string(FF_SOURCE_DIR) + "/cases/seed/shading_triangle_gouraud.case");
  const fs::path dir = fs::temp_directory_path() / ("ff_variant_image_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CaseResult c;
  write_variant_image(s, NamedVariant::phong, Tier::Double, dir.string(), "tri", c);
  ASSERT_EQ(c.extraImages.size(), 1u);
  EXPECT_EQ(c.extraImages.at("Phong (not GL)"), (dir / "tri.variant.png").string());
  OIIO::ImageBuf png(c.extraImages.at("Phong (not GL)"));
  ASSERT_EQ(png.spec().width, 64);
  float px[4] = {};
  png.getpixel(32, 31, px, 4);
  EXPECT_NEAR(px[0], 0.76, 1.0 / 255);
  EXPECT_NEAR(px[1], 1.0, 1.0 / 255);
  EXPECT_NEAR(px[2], 1.0, 1.0 / 255);
  // Pixel (32, 20), PNG row 43, near the bottom edge: weights (1/18, 17/36, 17/36) of the corners
  // (top, left, right), normal (0, 0.5/18 - 0.25·17/18, 0.8660254) = (0, -0.2083, 0.8660) renormalised
  // (0, -0.2339, 0.9723): red 0.1 + 0.16·0.9723 + 0.5·0.9723^32 = 0.1 + 0.1556 + 0.2033 = 0.4588.
  png.getpixel(32, 43, px, 4);
  EXPECT_NEAR(px[0], 0.4588, 1.0 / 255);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ff
