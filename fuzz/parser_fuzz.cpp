// libFuzzer target: arbitrary bytes -> parse_case_text -> the reference context (double tier).
// A UserError is the parser's defined answer to bad text and is not a finding; anything else that
// escapes (another exception, a crash, a sanitizer report, a hang) is. Work per input is bounded:
// scenes with more than kMaxVertices Vertex calls or a window side above kMaxSide are only parsed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/case/parser.h"
#include "harness/play/ref_context.h"

namespace {

constexpr long kMaxVertices = 4096;  // larger scenes are only parsed: keeps ~10^3–10^4 execs/s
constexpr int kMaxSide = 64;         // @size above 64: parse only (the catalogue uses 32 and 64)

bool bounded(const ff::Scene& s) {
  if (s.width > kMaxSide || s.height > kMaxSide || s.width < 0 || s.height < 0) return false;
  long vertices = 0;
  for (const ff::Call& c : s.calls)
    if (c.op == ff::Op::Vertex && ++vertices > kMaxVertices) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ff::Scene scene;
  // Meshes too big to be rendered here (kMaxVertices) are refused by the parser before they are
  // built: a UserError like any other, and no time spent generating calls that are only parsed.
  ff::ParseLimits limits;
  limits.maxMeshTriangles = kMaxVertices / 3;
  limits.maxImplicitCells = 16 * 16 * 16;
  try {
    scene = ff::parse_case_text(text, "fuzz/input.case", limits);
  } catch (const ff::UserError&) {
    return 0;  // a diagnosed mistake in the case text: the parser's defined verdict
  }
  if (!bounded(scene)) return 0;
  ff::RefRun r = ff::run_reference(scene, ff::RefOptions{});
  // Touch the outputs so their construction cannot be optimised away.
  volatile std::size_t sink = r.out.primitives.size() + r.out.image.rgba.size() + r.out.glErrors.size();
  (void)sink;
  return 0;
}
