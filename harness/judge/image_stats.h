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

// RGBA clamped to [0,1], quantised to 8 bits (round to nearest; NaN written as 0), stored
// unassociated: a float (0.5, 0.25, 0, 0.25) is the PNG pixel (128, 64, 0, 64). Atomic.
void write_png(const Image& img, const std::string& path);

// Heatmap of max-over-channels of `diff`, magma palette, scaled against the case's bound (colour
// units): 0 is black, the bound sits at the middle of the palette, kHeatmapRange × bound and
// beyond (and NaN) are the top colour. bound <= 0 (or NaN) means one 8-bit step. The range is
// stored in the PNG's ImageDescription; the bound used is returned. Atomic.
inline constexpr double kHeatmapRange = 2.0;
double write_diff_heatmap(const Image& diff, const std::string& path, double bound);

// Thresholded error mask of `diff` against `bound`: white where some channel differs by more than
// the bound (strictly), magenta for NaN, grey where it differs within the bound, black where equal.
// Returns the number of pixels beyond the bound. Atomic.
long write_excess_mask(const Image& diff, double bound, const std::string& path);

// Coverage error mask (values as CompareResult::coverageMask): 0 ok-empty black, 1 ok-covered
// green, 2 extra red, 3 missing purple, 4 MAY yellow, 5 moved by one unit blue. Atomic.
void write_coverage_mask(const std::vector<std::uint8_t>& mask, int width, int height, const std::string& path);

}  // namespace ff
