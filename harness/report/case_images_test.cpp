// The case pictures as the report and CI show them, read back with OpenImageIO. Expected bytes are
// worked by hand: an 8-bit sample is round(255 v) (image_stats.h), the heatmap puts the bound at
// the middle of its palette and 2 x bound at the top.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "harness/judge/image_stats.h"
#include "harness/report/results.h"

namespace ff {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_case_images_" + name + "_" +
                                                  std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The PNG's stored bytes, top row first (unassociated: OpenImageIO told not to premultiply).
std::vector<int> png_pixel(const std::string& path, int x, int y, int channels) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf b(path, 0, 0, nullptr, &config);
  std::vector<unsigned char> px(static_cast<size_t>(b.spec().width) * b.spec().height * b.spec().nchannels);
  EXPECT_TRUE(b.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, px.data())) << b.geterror();
  std::vector<int> o;
  for (int c = 0; c < channels; ++c)
    o.push_back(px[(static_cast<size_t>(y) * b.spec().width + x) * b.spec().nchannels + c]);
  return o;
}

Image filled(int w, int h, float r, float g, float b, float a) {
  Image im{w, h, {}};
  for (int i = 0; i < w * h; ++i) im.rgba.insert(im.rgba.end(), {r, g, b, a});
  return im;
}

// A case whose colour has alpha 0.25: the PNG holds the colour itself, not colour / alpha.
TEST(CaseImages, AlphaQuarterPixelMatchesTheFloatBuffer) {
  const fs::path d = temp_dir("alpha");
  Outputs ref, act;
  ref.image = filled(2, 2, 0.5f, 0.25f, 0.0f, 0.25f);
  act.image = ref.image;
  CaseResult c;
  write_case_images(ref, act, d.string(), "alpha", c);
  // 0.5 * 255 = 127.5 -> 128; 0.25 * 255 = 63.75 -> 64. Un-premultiplied it was (255, 255, 0, 64).
  EXPECT_EQ(png_pixel(c.refImagePath, 0, 0, 4), (std::vector<int>{128, 64, 0, 64}));
  EXPECT_EQ(png_pixel(c.actualImagePath, 1, 1, 4), (std::vector<int>{128, 64, 0, 64}));
}

TEST(CaseImages, HeatmapAgainstTheBoundAndExcessMask) {
  const fs::path d = temp_dir("heat");
  Outputs ref, act;
  ref.image = filled(4, 1, 0, 0, 0, 1);
  act.image = ref.image;
  CaseResult c;
  c.bounds.pixelColor = 1.0 / 64;  // a bound float and double hold exactly
  c.cmp.diff = filled(4, 1, 0, 0, 0, 0);
  c.cmp.diff.at(1, 0)[0] = 1.5e-5f / 255;  // far below the bound: black, not the top colour
  c.cmp.diff.at(2, 0)[1] = 1.0f / 64;      // exactly the bound: the middle of the palette, within
  c.cmp.diff.at(3, 0)[2] = 3.0f / 64;      // beyond 2 x bound: the top colour, and over the bound
  write_case_images(ref, act, (d / "mutant:spot").string(), "h", c);
  EXPECT_EQ(c.diffImagePath.find(':'), std::string::npos) << c.diffImagePath;
  EXPECT_NEAR(c.diffScale, 255.0 / 64, 1e-12);
  auto magma = [](float t) {  // OpenImageIO's own palette at t, as 8-bit
    OIIO::ImageBuf g(OIIO::ImageSpec(1, 1, 1, OIIO::TypeDesc::FLOAT));
    g.setpixel(0, 0, &t, 1);
    OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::color_map(g, 0, "magma");
    float p[3];
    rgb.getpixel(0, 0, p, 3);
    return std::vector<int>{int(std::lround(p[0] * 255)), int(std::lround(p[1] * 255)), int(std::lround(p[2] * 255))};
  };
  EXPECT_EQ(png_pixel(c.diffImagePath, 0, 0, 3), magma(0));
  EXPECT_EQ(png_pixel(c.diffImagePath, 1, 0, 3),
            magma(0));  // 1.5e-5/255 of a 4/255 bound: t = 2e-6, magma's first entry
  EXPECT_EQ(png_pixel(c.diffImagePath, 2, 0, 3), magma(0.5f));
  EXPECT_EQ(png_pixel(c.diffImagePath, 3, 0, 3), magma(1));
  EXPECT_EQ(png_pixel(c.excessImagePath, 0, 0, 3), (std::vector<int>{0, 0, 0}));        // equal
  EXPECT_EQ(png_pixel(c.excessImagePath, 2, 0, 3), (std::vector<int>{64, 64, 64}));     // at the bound: within
  EXPECT_EQ(png_pixel(c.excessImagePath, 3, 0, 3), (std::vector<int>{255, 255, 255}));  // beyond
}

}  // namespace
}  // namespace ff
