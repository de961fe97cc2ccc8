// Image statistics and PNG output through OpenImageIO. Images are ff::Image (RGBA float, row 0 at
// the bottom); statistics keep that row order, PNGs are written top row first as viewers expect.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ref/outputs.h"

namespace ff {

// ImageBufAlgo::compare of reference against actual over all four channels, rescaled so that
// maxError, meanError and rmsError are in units of 1/255 (one 8-bit step); psnr in dB against a
// peak of 1.0 (OIIO's definition). failingPixels: pixels with some channel |ref-actual| > failThresh
// (failThresh in colour units, not 1/255). maxX/maxY: where maxError was found (row 0 = bottom).
struct ImageStats {
  double maxError = 0, meanError = 0, rmsError = 0, psnr = 0;
  int maxX = -1, maxY = -1;
  long failingPixels = 0;
};

bool same_size(const Image& a, const Image& b);
bool has_pixels(const Image& a);

// Precondition: same_size(ref, actual) and has_pixels(ref); throws std::invalid_argument otherwise.
ImageStats image_stats(const Image& ref, const Image& actual, double failThresh);

// |ref - actual| per channel; a NaN on either side gives NaN there (so a heatmap shows it).
Image abs_diff(const Image& ref, const Image& actual);

// Pixels with a NaN in any channel.
long nan_pixels(const Image& img);

// RGBA clamped to [0,1], quantised to 8 bits (round to nearest; NaN written as 0). Atomic.
void write_png(const Image& img, const std::string& path);

// Heatmap of max-over-channels of `diff`, magma palette, value/scale clamped to [0,1] (NaN shows
// as the top colour). scale <= 0 picks the image's own maximum (1/255 when all is zero). The scale
// is stored in the PNG's ImageDescription ("magma 0..S", S in 1/255 units) and returned. Atomic.
double write_diff_heatmap(const Image& diff, const std::string& path, double scale = 0);

// Coverage error mask (values as CompareResult::coverageMask): 0 ok-empty black, 1 ok-covered
// green, 2 extra red, 3 missing purple, 4 MAY yellow, 5 moved by one unit blue. Atomic.
void write_coverage_mask(const std::vector<std::uint8_t>& mask, int width, int height,
                         const std::string& path);

}  // namespace ff
