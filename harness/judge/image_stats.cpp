#include "harness/judge/image_stats.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "harness/base/atomic_file.h"

namespace ff {
namespace {

namespace oiio = OIIO;

oiio::ImageBuf to_imagebuf(const Image& img) {
  oiio::ImageSpec spec(img.width, img.height, 4, oiio::TypeDesc::FLOAT);
  oiio::ImageBuf buf(spec);
  buf.set_pixels(oiio::ROI::All(), oiio::TypeDesc::FLOAT, img.rgba.data());
  return buf;
}

// One 8-bit sample of a colour in [0,1]: round to nearest (§2.14.9's conversion), NaN as 0.
unsigned char to_unorm8(float c) {
  if (std::isnan(c)) return 0;
  float k = std::clamp(c, 0.0f, 1.0f) * 255.0f;
  return static_cast<unsigned char>(std::lround(k));
}

// Writes an 8-bit buffer given top row first, through a temporary renamed into place.
// The bytes are stored as given: "oiio:UnassociatedAlpha" tells OpenImageIO's PNG writer that the
// buffer is not premultiplied, so it does not divide by alpha (PNG's alpha is unassociated, W3C
// PNG §12.8, and so is GL's framebuffer: colour and alpha are stored side by side, §4.1.8).
void write_rgb8(const std::vector<unsigned char>& px, int width, int height, int channels, const std::string& path,
                const std::string& description) {
  oiio::ImageSpec spec(width, height, channels, oiio::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!description.empty()) spec.attribute("ImageDescription", description);
  oiio::ImageBuf buf(spec);
  buf.set_pixels(oiio::ROI::All(), oiio::TypeDesc::UINT8, px.data());
  replace_file_atomic(path, ".png", [&](const std::string& tmp) {
    if (!buf.write(tmp)) throw std::runtime_error("cannot write " + path + ": " + buf.geterror());
  });
}

// Max over channels of one pixel of a difference image; NaN wins (it is the worst difference).
float max_channel(const float* p) {
  float m = 0;
  for (int c = 0; c < 4; ++c) {
    if (std::isnan(p[c])) return NAN;
    m = std::max(m, p[c]);
  }
  return m;
}

}  // namespace

bool same_size(const Image& a, const Image& b) { return a.width == b.width && a.height == b.height; }

bool has_pixels(const Image& a) {
  return a.width > 0 && a.height > 0 &&
         a.rgba.size() == static_cast<size_t>(a.width) * static_cast<size_t>(a.height) * 4;
}

ImageStats image_stats(const Image& ref, const Image& actual, double failThresh) {
  if (!same_size(ref, actual) || !has_pixels(ref) || !has_pixels(actual))
    throw std::invalid_argument("image_stats: images must have the same, non-zero size");
  oiio::ImageBuf a = to_imagebuf(ref), b = to_imagebuf(actual);
  // warnthresh = failthresh: we report only failures.
  oiio::ImageBufAlgo::CompareResults r =
      oiio::ImageBufAlgo::compare(a, b, static_cast<float>(failThresh), static_cast<float>(failThresh));
  ImageStats s;
  s.maxError = r.maxerror * 255.0;
  s.meanError = r.meanerror * 255.0;
  s.rmsError = r.rms_error * 255.0;
  s.psnr = r.PSNR;
  s.maxX = r.maxx;
  s.maxY = r.maxy;
  s.failingPixels = static_cast<long>(r.nfail);
  return s;
}

Image abs_diff(const Image& ref, const Image& actual) {
  Image d;
  if (!same_size(ref, actual) || !has_pixels(ref) || !has_pixels(actual)) return d;
  d.width = ref.width;
  d.height = ref.height;
  d.rgba.resize(ref.rgba.size());
  for (size_t i = 0; i < ref.rgba.size(); ++i) d.rgba[i] = std::fabs(ref.rgba[i] - actual.rgba[i]);
  return d;
}

long nan_pixels(const Image& img) {
  long n = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4)
    n += std::isnan(img.rgba[i]) || std::isnan(img.rgba[i + 1]) || std::isnan(img.rgba[i + 2]) ||
         std::isnan(img.rgba[i + 3]);
  return n;
}

void write_png(const Image& img, const std::string& path) {
  if (!has_pixels(img)) throw std::invalid_argument("write_png: empty image for " + path);
  std::vector<unsigned char> px(img.rgba.size());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 4; ++c)
        px[(static_cast<size_t>(img.height - 1 - y) * img.width + x) * 4 + c] = to_unorm8(img.at(x, y)[c]);
  write_rgb8(px, img.width, img.height, 4, path, "");
}

double write_diff_heatmap(const Image& diff, const std::string& path, double bound) {
  if (!has_pixels(diff)) throw std::invalid_argument("write_diff_heatmap: empty image for " + path);
  // Fixed against the bound, never against the image's own maximum: the same colour means the
  // same fraction of the tolerance in every case. bound <= 0 or NaN: one 8-bit step.
  if (!(bound > 0)) bound = 1.0 / 255.0;
  const double top = kHeatmapRange * bound;
  oiio::ImageBuf grey(oiio::ImageSpec(diff.width, diff.height, 1, oiio::TypeDesc::FLOAT));
  for (int y = 0; y < diff.height; ++y)
    for (int x = 0; x < diff.width; ++x) {
      float v = max_channel(diff.at(x, y));
      float t = std::isnan(v) ? 1.0f : std::clamp(static_cast<float>(v / top), 0.0f, 1.0f);
      grey.setpixel(x, diff.height - 1 - y, &t, 1);
    }
  oiio::ImageBuf rgb = oiio::ImageBufAlgo::color_map(grey, 0, "magma");
  if (rgb.has_error()) throw std::runtime_error("color_map: " + rgb.geterror());
  std::vector<float> f(static_cast<size_t>(diff.width) * diff.height * 3);
  rgb.get_pixels(oiio::ROI::All(), oiio::TypeDesc::FLOAT, f.data());
  std::vector<unsigned char> px(f.size());
  for (size_t i = 0; i < f.size(); ++i) px[i] = to_unorm8(f[i]);
  write_rgb8(px, diff.width, diff.height, 3, path,
             "magma 0.." + std::to_string(top * 255.0) + " (1/255 units, max over RGBA; bound " +
                 std::to_string(bound * 255.0) + " at the middle)");
  return bound;
}

long write_excess_mask(const Image& diff, double bound, const std::string& path) {
  if (!has_pixels(diff)) throw std::invalid_argument("write_excess_mask: empty image for " + path);
  if (!(bound >= 0)) bound = 0;
  std::vector<unsigned char> px(static_cast<size_t>(diff.width) * diff.height * 3, 0);
  long over = 0;
  for (int y = 0; y < diff.height; ++y)
    for (int x = 0; x < diff.width; ++x) {
      const float v = max_channel(diff.at(x, y));
      unsigned char* o = &px[(static_cast<size_t>(diff.height - 1 - y) * diff.width + x) * 3];
      // Strict: a difference equal to the bound is within it (margin 0 passes, compare.h).
      if (std::isnan(v))
        o[0] = 255, o[1] = 0, o[2] = 255, ++over;  // NaN: magenta
      else if (v > bound)
        o[0] = 255, o[1] = 255, o[2] = 255, ++over;  // beyond the bound: white
      else if (v > 0)
        o[0] = o[1] = o[2] = 64;  // within, not exact: grey
    }
  write_rgb8(px, diff.width, diff.height, 3, path,
             "excess over " + std::to_string(bound * 255.0) +
                 "/255: white beyond, grey within, black exact, "
                 "magenta NaN");
  return over;
}

void write_coverage_mask(const std::vector<std::uint8_t>& mask, int width, int height, const std::string& path) {
  static const unsigned char kPalette[6][3] = {{0, 0, 0},       // ok-empty
                                               {0, 170, 0},     // ok-covered: green
                                               {230, 0, 0},     // extra: red
                                               {150, 0, 200},   // missing: purple
                                               {240, 220, 0},   // MAY: yellow
                                               {0, 150, 230}};  // moved by one unit (a line, §3.4.1 rule 1): blue
  if (width <= 0 || height <= 0 || mask.size() != static_cast<size_t>(width) * height)
    throw std::invalid_argument("write_coverage_mask: mask size does not match for " + path);
  std::vector<unsigned char> px(mask.size() * 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      unsigned v = std::min<unsigned>(mask[static_cast<size_t>(y) * width + x], 5);
      unsigned char* o = &px[(static_cast<size_t>(height - 1 - y) * width + x) * 3];
      for (int c = 0; c < 3; ++c) o[c] = kPalette[v][c];
    }
  write_rgb8(px, width, height, 3, path,
             "coverage: black ok-empty, green ok-covered, red extra, "
             "purple missing, yellow MAY, blue moved by one unit");
}

}  // namespace ff
