// The raster-position layer (@expect rasterpos): after each RasterPos, GL's CURRENT_RASTER_POSITION_VALID,
// _POSITION, _COLOR, _SECONDARY_COLOR and _DISTANCE against the reference's (GL 2.1 §2.13). The raster
// position is a vertex, so it takes the error model's vertex bounds: window x/y the position bound, z the
// depth bound, colours the colour bound; w and the distance carry their own first-order bounds
// (ref/raster_pos.h).
#include <cmath>

#include "harness/judge/compare.h"

namespace ff {

namespace {

// The calls' lines, for the summary ("RasterPos at line 12").
std::vector<int> raster_lines(const Scene& s) {
  std::vector<int> lines;
  for (const Call& c : s.calls)
    if (c.op == Op::RasterPos) lines.push_back(c.line);
  return lines;
}

}  // namespace

void compare_raster_pos(const Scene& scene, const Outputs& ref, const Outputs& actual, const CompareBounds& b,
                        CompareResult& out) {
  LayerResult& L = out.rasterPos;
  L = LayerResult{};
  L.ran = true;
  const std::vector<int> lines = raster_lines(scene);
  std::string problems;
  long structural = 0;
  if (ref.rasterPos.size() != actual.rasterPos.size()) {
    problems = "reference has " + std::to_string(ref.rasterPos.size()) + " raster positions, GL " +
               std::to_string(actual.rasterPos.size()) + "; ";
    ++structural;
  }
  const std::size_t n = std::min(ref.rasterPos.size(), actual.rasterPos.size());
  long compared = 0, failing = 0;
  std::string firstBad;
  for (std::size_t i = 0; i < n; ++i) {
    const RasterPosRecord& r = ref.rasterPos[i];
    const RasterPosRecord& a = actual.rasterPos[i];
    const int k = static_cast<int>(i);
    std::vector<VertexRow> rows;
    rows.push_back(bounded_row(k, 0, "raster.valid", r.valid ? 1 : 0, a.valid ? 1 : 0, 0));
    // §2.13: with the valid bit reset, the position and its associated data are indeterminate.
    if (r.valid && a.valid) {
      static const char* kPos[4] = {"raster.x", "raster.y", "raster.z", "raster.w"};
      const double posBound[4] = {b.position, b.position, b.depth, r.wBound};
      for (int c = 0; c < 4; ++c) rows.push_back(bounded_row(k, 0, kPos[c], r.pos[c], a.pos[c], posBound[c]));
      static const char* kColor[4] = {"raster.r", "raster.g", "raster.b", "raster.a"};
      for (int c = 0; c < 4; ++c) rows.push_back(bounded_row(k, 0, kColor[c], r.color[c], a.color[c], b.color));
      // Secondary RGB only: §2.14.1 gives the secondary colour no alpha of its own.
      static const char* kSec[3] = {"raster.sr", "raster.sg", "raster.sb"};
      for (int c = 0; c < 3; ++c) rows.push_back(bounded_row(k, 0, kSec[c], r.secondary[c], a.secondary[c], b.color));
      // §2.13 lets the distance be approximated as §3.10 allows (|z_e|): the nearer of the two is GL's choice.
      const double exact = std::fabs(a.distance - r.distance), approx = std::fabs(a.distance - r.zDistance);
      const double target = approx < exact ? r.zDistance : r.distance;
      rows.push_back(bounded_row(k, 0, "raster.distance", target, a.distance, r.distanceBound));
    }
    for (VertexRow& row : rows) {
      ++compared;
      L.worstMargin = std::min(L.worstMargin, row.margin);
      if (!row.pass) {
        ++failing;
        if (firstBad.empty())
          firstBad = "first failing: RasterPos " + std::to_string(i) +
                     (i < lines.size() ? " (line " + std::to_string(lines[i]) + ")" : "") + " " + row.field;
      }
      out.rows.push_back(std::move(row));
    }
  }
  L.failures = failing + structural;
  L.pass = L.failures == 0;
  L.summary = problems + std::to_string(compared - failing) + " of " + std::to_string(compared) +
              " raster values within bounds" + (firstBad.empty() ? "" : "; " + firstBad);
}

}  // namespace ff
