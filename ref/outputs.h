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
};

enum class PrimKind : std::uint8_t { Point, Line, LineReset, Polygon };

struct OutPrimitive {
  PrimKind kind = PrimKind::Point;
  std::vector<OutVertex> v;  // 1 for points, 2 for lines, n for polygons
  int drawIndex = 0;         // which Begin/End produced it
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
  std::vector<std::uint32_t> glErrors;                    // GL errors in call order (glGetError after each call)
  std::vector<std::pair<std::string, std::string>> info;  // GL_RENDERER, GL_VERSION, ...
};

}  // namespace ff
