// The scene model: a case file parsed into GL-shaped calls plus suite directives.
// Every numeric argument is a binary32 value (what the GL entry points receive); the parser
// rounds decimals to nearest and takes hex floats exactly.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/case/commands.h"
#include "ref/glenum.h"

namespace ff {

struct SourceLoc {
  std::string file;
  int line = 0, column = 0;
  std::string str() const { return file + ":" + std::to_string(line) + ":" + std::to_string(column); }
};

// One call. `e` holds enum arguments in order, `v` the numeric ones in order, complete (every
// optional value filled in by complete_call, harness/case/commands.h).
// Examples: Light LIGHT0 POSITION 0 0 1 0 -> e={LIGHT0, POSITION}, v={0,0,1,0}
//           Vertex 1 2 -> v={1,2,0,1}
struct Call {
  Op op{};
  std::vector<gl::Enum> e;
  std::vector<float> v;
  int line = 0, column = 0;  // where it came from in the case file (0 for generated calls)
  // The @array block a pointer or DrawElements call reads (client memory, §2.8), shared by every
  // call that names it; null for all other calls. Byte offsets into it are in v.
  std::shared_ptr<const std::vector<std::uint8_t>> data{};
};

// WPT-style fuzzy budget: max per-channel difference in [lo,hi] (units of 1/255) and
// number of differing pixels in [lo,hi].
struct FuzzyBudget {
  double maxDiffLo = 0, maxDiffHi = 0;
  long pixelsLo = 0, pixelsHi = 0;
};

struct Expectations {
  bool vertices = false;             // @expect vertices
  bool coverage = false;             // @expect coverage
  bool color = false;                // @expect color   (colour of covered pixels)
  std::optional<FuzzyBudget> image;  // @expect image fuzzy maxDifference=a-b totalPixels=c-d
  bool noCrash = false;              // @expect defined  (robustness: a defined verdict only)
  bool rasterPos = false;            // @expect rasterpos  (the raster position after each RasterPos, §2.13)
  gl::Enum feedbackType = 0;         // @expect feedback TYPE  (a feedback pass of that type, §5.3); 0: none
};

// @tolerance NAME VALUE reason...   (NAME: color, position, depth; in the unit documented)
struct ToleranceOverride {
  std::string name;
  double value = 0;
  std::string reason;
  int line = 0;
};

// @probe x y r g b a TOLERANCE REASON, or @probe vertex N r g b a TOLERANCE REASON: a value the case
// itself expects (from a peer suite or a hand calculation), checked on the reference and on GL alike.
struct Probe {
  bool vertex = false;      // a feedback vertex's primary colour instead of a pixel
  int x = 0, y = 0;         // the pixel (row 0 at the bottom); for a vertex probe x is its index
  float rgba[4] = {0, 0, 0, 0};
  double tolerance = 0;     // per channel, absolute
  std::string reason;       // where the expectation comes from, one word
  int line = 0;
};

struct Scene {
  std::string file;  // path as given (relative to the repo when run from it)
  std::string name;  // readable id: folder/stem
  std::string title;
  std::vector<std::string> tags;
  int width = 64, height = 64;
  std::vector<Call> calls;
  Expectations expect;
  std::vector<ToleranceOverride> tolerances;
  std::vector<Probe> probes;
  std::vector<std::string> requires_;  // "GL 2.1", "GL_ARB_xxx"
  bool expectFail = false;             // *.expect_fail.case: must FAIL against the reference
  std::string text;                    // the file's text, for reports
};

}  // namespace ff
