// What a pipeline run produces, on either side (reference or real GL): plain data in double.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ff {

// One post-clip vertex as feedback mode reports it (§5.3): window x, y, z; clip w; colours.
struct OutVertex {
  double x = 0, y = 0, z = 0, w = 1;   // window coordinates; w is clip w
  double color[4] = {0, 0, 0, 1};      // primary (front or back, as chosen), clamped (§2.14.6)
  double secondary[4] = {0, 0, 0, 0};  // secondary colour (SEPARATE_SPECULAR_COLOR); GL feedback lacks it
  // Texture coordinates s t r q: the case format has no TexCoord, so the reference's are always §2.7's
  // initial (0,0,0,1) under the identity texture matrix; only a typed feedback pass (§5.3) reports them.
  double tex[4] = {0, 0, 0, 1};
};

enum class PrimKind : std::uint8_t { Point, Line, LineReset, Polygon };

struct OutPrimitive {
  PrimKind kind = PrimKind::Point;
  std::vector<OutVertex> v;  // 1 for points, 2 for lines, n for polygons
  int drawIndex = 0;         // which Begin/End produced it
};

// The raster state after one RasterPos (§2.13), as CURRENT_RASTER_POSITION, _POSITION_VALID, _COLOR,
// _SECONDARY_COLOR and _DISTANCE report it. With `valid` false the rest is indeterminate (§2.13).
struct RasterPosRecord {
  bool valid = true;
  double pos[4] = {0, 0, 0, 1};        // window x, y, z; clip w
  double color[4] = {1, 1, 1, 1};      // front primary colour, clamped (§2.14.6)
  double secondary[4] = {0, 0, 0, 0};  // front secondary colour, clamped
  double distance = 0;                 // eye distance of the point (x_e, y_e, z_e)/w_e
  // Reference only: §3.10's approximation |z_e/w_e| of the distance, which §2.13 allows too, and the
  // bounds of w and of the distance from the operands' magnitudes (ref/raster_pos.h).
  double zDistance = 0, wBound = 0, distanceBound = 0;
};

// RGBA float image, row 0 at the bottom (GL window convention).
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;  // width*height*4
  float* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const float* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Coverage classes (reference only): what a spec-legal rasterizer must, may, must not cover.
// Near is a line's diamond-exit fragment (§3.4.1): the pixel itself may stay empty, but a fragment
// must lie in its 3×3 neighbourhood, since rule 1 lets any fragment move by one unit in x and y.
// Ordered for max-combining: a pixel that a triangle or point MUST cover stays Must.
enum class Coverage : std::uint8_t { MustNot = 0, May = 1, Near = 2, Must = 3 };

struct Outputs {
  std::vector<OutPrimitive> primitives;  // feedback order
  Image image;
  std::vector<Coverage> coverage;  // width*height, reference only (empty from GL)
  // width*height, reference only: the most fragments a legal rasterizer may write at each pixel,
  // i.e. the primitives whose classes are not MUST-NOT there, a §3.4.1 rule-4 pair counted once
  // (saturating at 255). Where it is 1 the pixel's colour is determined by one primitive.
  std::vector<std::uint8_t> writers;
  std::vector<RasterPosRecord> rasterPos;  // one per RasterPos call, in call order
  // GL only, for @expect feedback TYPE: the raw buffer of a feedback pass of that type (§5.3), with a
  // PASS_THROUGH_TOKEN k before the k-th draw; the reference's side is `primitives`.
  std::uint32_t feedbackType = 0;
  std::vector<float> feedback;
  std::vector<std::uint32_t> glErrors;                    // GL errors in call order (glGetError after each call)
  std::vector<std::pair<std::string, std::string>> info;  // GL_RENDERER, GL_VERSION, ...
};

}  // namespace ff
