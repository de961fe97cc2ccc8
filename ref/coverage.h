// Coverage classes (ref/outputs.h Coverage): what a spec-legal rasterizer MUST, MAY and MUST NOT
// cover, for points (§3.3.1), lines (§3.4.1's diamond exit and its allowed deviations: NEAR) and
// triangles (§3.5.1), with the implementation's snapping error as the ambiguity band. The
// decisions are exact: the reference snaps to a grid 4× finer than the implementation's and widens
// every band by its own snapping error too.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ref/diamond.h"
#include "ref/outputs.h"
#include "ref/raster_line.h"
#include "ref/raster_point.h"
#include "ref/raster_polygon.h"

namespace ff::ref {

struct CoverageMap {
  int width = 0, height = 0;
  std::vector<Coverage> cls;          // width*height, row 0 at the bottom, initially MustNot
  std::vector<std::uint8_t> writers;  // Outputs::writers
  CoverageMap() = default;
  CoverageMap(int w, int h)
      : width(w),
        height(h),
        cls(size_t(w) * h, Coverage::MustNot),
        writers(size_t(w) * h, 0),
        last_(size_t(w) * h, -1),
        lastMerged_(size_t(w) * h, 0) {}
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Coverage at(int x, int y) const { return inside(x, y) ? cls[static_cast<size_t>(y) * width + x] : Coverage::MustNot; }

  // The raises that follow belong to a new primitive (a point, a line segment, a whole polygon).
  // rule4WithPrevious: this segment and the previous one share an endpoint and run in the same
  // major direction, so §3.4.1 rule 4 forbids a fragment of both: a pixel both may write holds at
  // most one of their fragments.
  void begin_primitive(bool rule4WithPrevious = false) { ++prim_, rule4_ = rule4WithPrevious; }

  // §4.1.2: while the scissor test is on, a fragment outside the box is discarded, so no primitive
  // of the draw writes there: its pixels stay MUST-NOT (their classes are raised by nothing).
  void set_scissor(bool on, int x, int y, int w, int h) {
    scissorOn_ = on, sx0_ = x, sy0_ = y, sx1_ = long(x) + w, sy1_ = long(y) + h;
  }

  // Max-combine (MustNot < May < Near < Must) and count the primitive once per pixel; out-of-bounds
  // and scissored pixels are ignored.
  void raise(int x, int y, Coverage c) {
    if (!inside(x, y) || (scissorOn_ && (x < sx0_ || x >= sx1_ || y < sy0_ || y >= sy1_))) return;
    const size_t i = static_cast<size_t>(y) * width + x;
    if (holding_) {  // a depth-tested primitive: its class per pixel, decided at commit
      auto [it, fresh] = held_.emplace(i, c);
      if (!fresh && c > it->second) it->second = c;
      return;
    }
    if (c > cls[i]) cls[i] = c;
    if (c == Coverage::MustNot || last_[i] == prim_) return;  // MUST-NOT: this primitive never writes here
    // Merge only with the directly previous segment, and only once: in a chain A, B, C the pair
    // (A, B) holds one fragment and C may add another (rule 4 says nothing about A and C).
    const bool merge = rule4_ && last_[i] == prim_ - 1 && !lastMerged_[i];
    if (!merge && writers[i] < 255) ++writers[i];
    last_[i] = prim_;
    lastMerged_[i] = merge;
  }

  // Holds the raises that follow (one primitive's) until commit(cap): cap(x, y, class) returns the
  // class the depth test leaves (ref/depth_stage.h) and whether the fragment surely replaces the
  // pixel's earlier writers (then it is the only one left).
  void hold() { holding_ = true; }
  template <class F>
  void commit(F&& cap) {
    holding_ = false;
    for (const auto& [i, c] : held_) {
      const int x = static_cast<int>(i % width), y = static_cast<int>(i / width);
      const auto r = cap(x, y, c);
      raise(x, y, r.cls);
      if (r.sole) writers[i] = 1;
    }
    held_.clear();
  }

 private:
  bool scissorOn_ = false;
  long sx0_ = 0, sy0_ = 0, sx1_ = 0, sy1_ = 0;  // the box, half-open (long: x + w cannot overflow)
  std::vector<std::int32_t> last_;              // the last primitive that raised each pixel
  std::vector<std::uint8_t> lastMerged_;
  std::int32_t prim_ = 0;
  bool rule4_ = false;
  bool holding_ = false;
  std::map<size_t, Coverage> held_;
};

// Extra bits of the reference's grid over the implementation's, and the resulting margins in
// reference grid units: the implementation snaps each coordinate by up to half its unit (2 fine
// units), the reference by half of its own (1/2): 2.5 per coordinate, so 5 in the L1 metric of the
// diamond, and 5/2 per coordinate (times |dx|+|dy|, see triangle_margin2) for an edge.
inline constexpr int kFineExtraBits = 2;
inline constexpr std::int64_t kLineMarginL1 = 5;

// ---- lines ----

// Sparse classes of one line, before they are raised into a map.
using SparseCoverage = std::map<Pixel, Coverage>;
inline void raise_sparse(SparseCoverage& m, std::int64_t x, std::int64_t y, Coverage c) {
  auto [it, fresh] = m.emplace(Pixel{int(x), int(y)}, c);
  if (!fresh && c > it->second) it->second = c;
}

// One line of width 1 on the fine grid (bits = fine bits), in one major-axis frame (xm):
// NEAR = robust diamond-exit fragments except the first and last; MAY = the 3×3 neighbourhood of
// every (possible) diamond-exit fragment, the diamond the segment ends in included. §3.4.1 allows
// other algorithms whose fragments are "no more than one unit in either x or y" from a corresponding
// diamond-exit fragment (rule 1), with the count within ±1 (rule 2) because "the initial and final
// conditions ... may be difficult to implement": so an interior diamond-exit fragment needs a
// fragment of its own within one unit, not in its own pixel (match_near; dEQP's single-sample line
// verifier reads it the same way), and the first and last need none.
inline void classify_line_unit(GridPoint a, GridPoint b, int bits, bool xm, int width, SparseCoverage& out) {
  const std::int64_t H = (std::int64_t(1) << bits) / 2, m = kLineMarginL1;
  std::vector<Pixel> ideal, robust, possible;
  for_each_line_candidate(a, b, bits, m, [&](std::int64_t i, std::int64_t j) {
    const GridPoint c = pixel_centre(i, j, bits);
    const Pixel p{int(i), int(j)};
    if (diamond_exit_produces(a, b, c, H)) ideal.push_back(p);
    if (H > m && !ends_in_diamond(b, c, H + m) && segment_hits_diamond(a, b, c, H - m)) robust.push_back(p);
    if (segment_hits_diamond(a, b, c, H + m)) possible.push_back(p);  // includes the end diamond
  });
  auto column = [&](const Pixel& p, Coverage c, int below, int above) {  // the width-replicated column
    for (int k = -below; k < width + above; ++k) raise_sparse(out, xm ? p.x : p.x + k, xm ? p.y + k : p.y, c);
  };
  auto neighbourhood = [&](const Pixel& p) {  // rule 1: one unit in x and in y, around each replica
    for (int d = -1; d <= 1; ++d) column(xm ? Pixel{p.x + d, p.y} : Pixel{p.x, p.y + d}, Coverage::May, 1, 1);
  };
  for (const Pixel& p : possible) neighbourhood(p);
  for (const Pixel& p : ideal) neighbourhood(p);
  for (const Pixel& p : robust) {
    if (p == ideal.front() || p == ideal.back()) continue;
    column(p, Coverage::Near, 0, 0);
  }
}

// Snaps a window vertex to the reference's fine grid (implementation bits + kFineExtraBits).
template <class S>
bool snap_fine(const WindowVertex<S>& v, int subpixelBits, int& fineBits, GridPoint& g) {
  fineBits = std::clamp(subpixelBits, 1, kMaxSubpixelBits) + kFineExtraBits;
  return snap_point(v.win, fineBits, g);
}

// Classes of a line into a sparse map. §3.4.2 wide lines: the segment shifted by -(width-1)/2 in the
// minor direction, each fragment replicated `width` times. When the implementation's snapping could
// flip the major axis (|Δx| and |Δy| within its error), both frames are classified: NEAR where both
// say NEAR, MAY where either allows.
template <class S>
SparseCoverage classify_line_sparse(const WindowVertex<S>& a, const WindowVertex<S>& b, int width, int subpixelBits) {
  SparseCoverage out;
  int bits = 0;
  GridPoint ga{}, gb{};
  if (!snap_fine(a, subpixelBits, bits, ga) || !snap_fine(b, subpixelBits, bits, gb)) return out;
  if (width < 1) width = 1;
  const std::int64_t U = std::int64_t(1) << bits;
  const i128 adx = ga.x > gb.x ? i128(ga.x) - gb.x : i128(gb.x) - ga.x,
             ady = ga.y > gb.y ? i128(ga.y) - gb.y : i128(gb.y) - ga.y;
  if (std::max(adx, ady) > i128(kMaxLinePixels) * U) return out;
  const bool xm = adx >= ady;
  const bool ambiguousAxis = width > 1 && (adx - ady <= 2 * kLineMarginL1 && ady - adx <= 2 * kLineMarginL1);
  auto frame = [&](bool major) {
    SparseCoverage f;
    GridPoint sa = ga, sb = gb;
    const std::int64_t shift = std::int64_t(width - 1) * (U / 2);
    if (major) {
      sa.y -= shift;
      sb.y -= shift;
    } else {
      sa.x -= shift;
      sb.x -= shift;
    }
    classify_line_unit(sa, sb, bits, major, width, f);
    return f;
  };
  out = frame(xm);
  if (!ambiguousAxis) return out;
  SparseCoverage other = frame(!xm);
  for (auto& [p, c] : out) {
    auto it = other.find(p);
    if (c == Coverage::Near && (it == other.end() || it->second != Coverage::Near)) c = Coverage::May;
  }
  for (auto& [p, c] : other) raise_sparse(out, p.x, p.y, Coverage::May);
  return out;
}

template <class S>
void classify_line(const WindowVertex<S>& a, const WindowVertex<S>& b, int width, int subpixelBits, CoverageMap& m) {
  for (const auto& [p, c] : classify_line_sparse(a, b, width, subpixelBits)) m.raise(p.x, p.y, c);
}

// The per-line rules of §3.4.1 that are not per pixel, for an implementation's fragments of one line:
// count within ±width of the diamond-exit count (times width), at most `width` per major-axis column.
struct LineRuleReport {
  bool ok = true;
  int reference = 0;  // diamond-exit fragments on the implementation's grid, times width
  int produced = 0;
  int maxPerColumn = 0;  // most fragments in one major-axis column (row, y-major)
  std::string why;       // empty when ok
};

template <class S>
LineRuleReport check_line_rules(const WindowVertex<S>& a, const WindowVertex<S>& b, int width, int subpixelBits,
                                const std::vector<Pixel>& produced) {
  LineRuleReport r;
  if (width < 1) width = 1;
  r.reference = static_cast<int>(rasterize_line(a, b, width, subpixelBits, LineAlgo::DiamondExit).size());
  r.produced = static_cast<int>(produced.size());
  if (r.produced > r.reference + width || r.produced < r.reference - width) {
    r.ok = false;
    r.why = "fragment count " + std::to_string(r.produced) + " not within ±" + std::to_string(width) + " of " +
            std::to_string(r.reference);
  }
  // Major axis from the implementation's grid; near the diagonal either reading is accepted.
  auto worst = [&](bool xm) {
    std::map<int, int> n;
    int w = 0;
    for (const Pixel& p : produced) w = std::max(w, ++n[xm ? p.x : p.y]);
    return w;
  };
  const bool xm = grid_is_x_major(a, b), ambiguousAxis = major_axis_ambiguous(a, b, subpixelBits);
  r.maxPerColumn = ambiguousAxis ? std::min(worst(xm), worst(!xm)) : worst(xm);
  if (r.maxPerColumn > width) {
    r.ok = false;
    if (!r.why.empty()) r.why += "; ";
    r.why +=
        std::to_string(r.maxPerColumn) + " fragments in one major-axis column (at most " + std::to_string(width) + ")";
  }
  return r;
}

// Per-pixel judgement of an implementation's fragments against a map.
struct CoverageCheck {
  std::vector<Pixel> extra;    // produced where MUST-NOT
  std::vector<Pixel> missing;  // MUST but not produced, or NEAR without a fragment of its own within one unit
  std::vector<Pixel> moved;    // NEAR, not produced, with its own fragment one unit away (§3.4.1 rule 1)
  bool ok() const { return extra.empty() && missing.empty(); }
};

// What became of each NEAR pixel's requirement.
enum class NearOutcome : std::uint8_t { NotNear, Written, Moved, Missing };

// §3.4.1 rule 1 read as a correspondence: every NEAR pixel (an interior diamond-exit fragment) needs
// a fragment of its own within one unit in x and y, and one written pixel serves at most as many
// NEAR pixels as fragments may land on it (writers, 1 where unknown). That is a maximum bipartite
// matching of NEAR pixels to written pixels in their 3×3 neighbourhoods (Kuhn's augmenting paths,
// iterative). A NEAR pixel with a neighbour outside the window is forgiven: its fragment may have
// moved out, where it is discarded unseen (dEQP forgives border fragments the same way). Rule 2's
// ±1 is taken up by the first and last fragments, which are MAY, not NEAR: the spec gives "the
// initial and final conditions" as the reason for the relaxation.
template <class Written>
std::vector<NearOutcome> match_near(int width, int height, const std::vector<Coverage>& cls,
                                    const std::vector<std::uint8_t>& writers, const Written& written) {
  const size_t n = cls.size();
  std::vector<NearOutcome> out(n, NearOutcome::NotNear);
  constexpr size_t kNone = static_cast<size_t>(-1);
  std::vector<size_t> lefts;              // pixel index of each NEAR pixel to match
  std::vector<std::vector<size_t>> cand;  // its written pixels within one unit, itself first
  for (int pass = 0; pass < 2; ++pass)    // written NEAR pixels first: each takes itself
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const size_t i = static_cast<size_t>(y) * width + x;
        if (cls[i] != Coverage::Near || written(x, y) != (pass == 0)) continue;
        std::vector<size_t> c;
        bool border = false;
        if (pass == 0) c.push_back(i);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= width || v >= height)
              border = true;
            else if ((dx || dy) && written(u, v))
              c.push_back(static_cast<size_t>(v) * width + u);
          }
        out[i] = pass == 0 ? NearOutcome::Written : NearOutcome::Moved;
        if (border) continue;  // forgiven: needs no fragment of its own
        lefts.push_back(i);
        cand.push_back(std::move(c));
      }
  auto capacity = [&](size_t j) { return writers.size() == n ? std::max<int>(1, writers[j]) : 1; };
  std::map<size_t, std::vector<size_t>> holders;  // written pixel -> the lefts (indices) it serves
  std::vector<size_t> match(lefts.size(), kNone);
  std::vector<std::uint32_t> seen(lefts.size(), 0);
  std::uint32_t stamp = 0;
  struct Frame {
    size_t left, c, h, cur;
  };
  for (size_t root = 0; root < lefts.size(); ++root) {
    ++stamp;
    seen[root] = stamp;
    std::vector<Frame> st{{root, 0, 0, kNone}};
    bool done = false;
    while (!st.empty() && !done) {
      Frame& f = st.back();
      bool pushed = false;
      while (!pushed && !done && f.c < cand[f.left].size()) {  // f dangles once a child is pushed
        const size_t j = cand[f.left][f.c];
        std::vector<size_t>& hs = holders[j];
        if (j == match[f.left]) {
          ++f.c, f.h = 0;
          continue;
        }  // a displaced left must move elsewhere
        if (f.h == 0 && static_cast<int>(hs.size()) < capacity(j)) {
          f.cur = j;
          done = true;
          break;
        }
        while (f.h < hs.size()) {
          const size_t h = hs[f.h++];
          if (seen[h] == stamp) continue;
          seen[h] = stamp;
          f.cur = j;
          st.push_back({h, 0, 0, kNone});
          pushed = true;
          break;
        }
        if (!pushed) ++f.c, f.h = 0;
      }
      if (!pushed && !done) st.pop_back();
    }
    if (!done) {
      out[lefts[root]] = NearOutcome::Missing;
      continue;
    }
    for (size_t k = st.size(); k-- > 0;) {  // deepest first: each left moves into the slot its child left
      const size_t l = st[k].left, to = st[k].cur;
      if (match[l] != kNone) {
        auto& old = holders[match[l]];
        old.erase(std::find(old.begin(), old.end(), l));
      }
      holders[to].push_back(l);
      match[l] = to;
    }
  }
  return out;
}

inline CoverageCheck check_coverage(const CoverageMap& m, const std::vector<Pixel>& produced) {
  CoverageCheck r;
  std::vector<char> hit(m.cls.size(), 0);
  for (const Pixel& p : produced) {
    if (!m.inside(p.x, p.y)) continue;  // outside the window: not judged here
    hit[static_cast<size_t>(p.y) * m.width + p.x] = 1;
    if (m.at(p.x, p.y) == Coverage::MustNot) r.extra.push_back(p);
  }
  auto written = [&](int x, int y) { return hit[static_cast<size_t>(y) * m.width + x] != 0; };
  const std::vector<NearOutcome> near = match_near(m.width, m.height, m.cls, m.writers, written);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const size_t i = static_cast<size_t>(y) * m.width + x;
      if (near[i] == NearOutcome::Moved) r.moved.push_back({x, y});
      if (near[i] == NearOutcome::Missing || (m.cls[i] == Coverage::Must && !written(x, y)))
        r.missing.push_back({x, y});
    }
  return r;
}

// ---- points ----

// §3.3.1 with the implementation's snap: the centre may move by half a grid unit (2^-(bits+1)) in
// x and y, and a size ending in exactly .5 may round either way. MUST = pixels every such point
// covers, MAY = pixels some cover.
template <class S>
void classify_point(const Vec3<S>& win, S size, int subpixelBits, CoverageMap& m) {
  const S d = S(std::ldexp(1.0, -(std::clamp(subpixelBits, 1, kMaxSubpixelBits) + 1)));
  std::vector<int> sizes{rounded_point_size(size)};
  if (Traits<S>::isfinite(size) && size - tier_floor(size) == S(0.5))
    sizes.push_back(rounded_point_size(S(size - S(0.5))));
  // Each variant's square, clamped to the map: MAY on the union, MUST on the intersection (a pixel
  // every variant covers). A variant with no pixel in the map empties the intersection.
  const PixelBox box{0, 0, m.width, m.height};
  PixelBox all{0, 0, m.width, m.height};
  bool any = false;
  for (int s : sizes)
    for (S dx : {S(-d), S(0), d})
      for (S dy : {S(-d), S(0), d}) {
        PixelBox sq;
        if (!point_square(Vec3<S>(S(win.x + dx), S(win.y + dy), win.z), s, PointRule::GL, box, sq)) {
          all = {0, 0, 0, 0};
          continue;
        }
        any = true;
        all = {std::max(all.x0, sq.x0), std::max(all.y0, sq.y0), std::min(all.x1, sq.x1), std::min(all.y1, sq.y1)};
        for (std::int64_t j = sq.y0; j < sq.y1; ++j)
          for (std::int64_t i = sq.x0; i < sq.x1; ++i) m.raise(int(i), int(j), Coverage::May);
      }
  if (!any) return;
  for (std::int64_t j = all.y0; j < all.y1; ++j)
    for (std::int64_t i = all.x0; i < all.x1; ++i) m.raise(int(i), int(j), Coverage::Must);
}

// The contract's form: GL's minimum SUBPIXEL_BITS (4), the largest snapping error a conformant
// implementation may have.
template <class S>
void classify_point(const Vec3<S>& win, S size, CoverageMap& m) {
  classify_point(win, size, 4, m);
}

// ---- triangles ----

// 2·(edge function) against 5·(|dx| + |dy|): the edge line moves by at most 2.5 fine units in x and y
// when its ends do, which changes E = (q - p) × (X - p) by at most 2.5·(|dx| + |dy|).
inline int edge_class(GridPoint p, GridPoint q, GridPoint X) {  // +1 robustly inside, -1 robustly outside, 0 band
  const i128 e2 = 2 * orient2(p, q, X);
  const i128 dx = i128(q.x) - p.x, dy = i128(q.y) - p.y;
  const i128 band = kLineMarginL1 * ((dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy));
  return e2 > band ? 1 : (e2 < -band ? -1 : 0);
}

// MUST where the pixel centre is robustly inside all three edges, MUST-NOT where robustly outside
// one, MAY in the snapping band of an edge (whatever the tie rule). A triangle that snaps to zero
// area on the fine grid gets MAY wherever it is not robustly outside in either orientation.
template <class S>
void classify_triangle(const WindowVertex<S>& a, const WindowVertex<S>& b, const WindowVertex<S>& c, int subpixelBits,
                       CoverageMap& m) {
  int bits = 0;
  std::array<GridPoint, 3> g{};
  if (!snap_fine(a, subpixelBits, bits, g[0]) || !snap_fine(b, subpixelBits, bits, g[1]) ||
      !snap_fine(c, subpixelBits, bits, g[2]))
    return;
  const i128 o = orient2(g[0], g[1], g[2]);
  if (o < 0) std::swap(g[1], g[2]);
  const std::int64_t U = std::int64_t(1) << bits;
  const i128 x0 = floor_div(std::min({g[0].x, g[1].x, g[2].x}), U) - 1,
             x1 = floor_div(std::max({g[0].x, g[1].x, g[2].x}), U) + 1;
  const i128 y0 = floor_div(std::min({g[0].y, g[1].y, g[2].y}), U) - 1,
             y1 = floor_div(std::max({g[0].y, g[1].y, g[2].y}), U) + 1;
  // Only the part inside the map matters.
  const i128 cx0 = std::max<i128>(x0, 0), cx1 = std::min<i128>(x1, m.width - 1);
  const i128 cy0 = std::max<i128>(y0, 0), cy1 = std::min<i128>(y1, m.height - 1);
  for (i128 j = cy0; j <= cy1; ++j)
    for (i128 i = cx0; i <= cx1; ++i) {
      const GridPoint X = pixel_centre(static_cast<std::int64_t>(i), static_cast<std::int64_t>(j), bits);
      auto classOf = [&](const std::array<GridPoint, 3>& t) {
        int worst = 1;
        for (int e = 0; e < 3; ++e) worst = std::min(worst, edge_class(t[e], t[(e + 1) % 3], X));
        return worst;
      };
      int k = classOf(g);
      if (o == 0) k = std::max(classOf(g), classOf({g[0], g[2], g[1]})) >= 0 ? 0 : -1;
      if (k > 0)
        m.raise(int(i), int(j), Coverage::Must);
      else if (k == 0)
        m.raise(int(i), int(j), Coverage::May);
    }
}

}  // namespace ff::ref
