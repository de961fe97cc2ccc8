// Primitive assembly (GL 2.1 §2.6.1) with the provoking vertex of each primitive: GL 2.1's rule
// (Table 2.2's flat-shading column: the last vertex of a point, line or triangle, of a strip's or fan's
// primitive, of a quad; the first of a POLYGON) is GL 3.2's LAST_VERTEX_CONVENTION (§2.19, Table 2.12,
// EXT_provoking_vertex); FIRST_VERTEX_CONVENTION takes Table 2.12's other column.
#pragma once
#include <cstddef>
#include <vector>

#include "ref/glenum.h"

namespace ff::ref {

enum class Provoking : unsigned char { Last, First };
inline Provoking provoking_of(gl::Enum convention) {
  return convention == gl::FIRST_VERTEX_CONVENTION ? Provoking::First : Provoking::Last;
}

// Table 2.12 footnote: under FIRST_VERTEX_CONVENTION the quads' provoking vertex follows the
// convention only where QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is TRUE (implementation-dependent);
// otherwise they keep LAST. The reference models an implementation whose query answers FALSE; the GL
// player records the driver's answer (info GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION) and a driver
// answering TRUE is UNSUPPORTED for a flat quad under FIRST (harness/judge/verdict.cpp).
inline constexpr bool kQuadsFollowProvokingConvention = false;

// One line segment: vertices a, b, the provoking one, and whether the stipple counter is reset
// before it (§3.4.2: at each independent LINES segment; Begin resets it for every mode).
struct AssembledLine {
  std::size_t a, b, provoking;
  bool resetStipple;
};
// One polygon: its vertices in order, the provoking one (an index into v), and whether the edge
// flags (§2.6.2) apply: only to POLYGON, TRIANGLES and QUADS; the edges of strips and fans are all
// boundary edges.
struct AssembledPolygon {
  std::vector<std::size_t> v;
  std::size_t provoking;
  bool edgeFlags;
};

// Calls point(i), line(AssembledLine) or polygon(AssembledPolygon) for each primitive of n vertices
// in `mode`, in order. Incomplete trailing primitives are ignored (§2.6.1).
template <class Point, class Line, class Poly>
void assemble(gl::Enum mode, std::size_t n, Provoking pv, Point&& point, Line&& line, Poly&& polygon) {
  const bool first = pv == Provoking::First;
  const bool quadsFirst = first && kQuadsFollowProvokingConvention;
  switch (mode) {
    case gl::POINTS:
      for (std::size_t i = 0; i < n; ++i) point(i);
      break;
    case gl::LINES:  // Table 2.12: 2i-1 / 2i (1-based)
      for (std::size_t i = 0; i + 1 < n; i += 2) line(AssembledLine{i, i + 1, first ? i : i + 1, true});
      break;
    case gl::LINE_STRIP:  // i / i+1
      for (std::size_t i = 0; i + 1 < n; ++i) line(AssembledLine{i, i + 1, first ? i : i + 1, i == 0});
      break;
    case gl::LINE_LOOP:  // i / i+1, the closing segment n / 1
      for (std::size_t i = 0; i + 1 < n; ++i) line(AssembledLine{i, i + 1, first ? i : i + 1, i == 0});
      if (n >= 2) line(AssembledLine{n - 1, 0, first ? n - 1 : 0, false});
      break;
    case gl::TRIANGLES:  // 3i-2 / 3i
      for (std::size_t i = 0; i + 2 < n; i += 3) polygon(AssembledPolygon{{i, i + 1, i + 2}, first ? 0u : 2u, true});
      break;
    case gl::TRIANGLE_STRIP:  // i / i+2; odd triangles reversed to keep the strip's orientation
      for (std::size_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          polygon(AssembledPolygon{{i, i + 1, i + 2}, first ? 0u : 2u, false});
        else
          polygon(AssembledPolygon{{i + 1, i, i + 2}, first ? 1u : 2u, false});
      }
      break;
    case gl::TRIANGLE_FAN:  // i+1 / i+2: the fan's centre is never provoking
      for (std::size_t i = 1; i + 1 < n; ++i) polygon(AssembledPolygon{{0, i, i + 1}, first ? 1u : 2u, false});
      break;
    case gl::QUADS:  // 4i-3 / 4i
      for (std::size_t i = 0; i + 3 < n; i += 4)
        polygon(AssembledPolygon{{i, i + 1, i + 2, i + 3}, quadsFirst ? 0u : 3u, true});
      break;
    case gl::QUAD_STRIP:  // 2i-1 / 2i+2; the quad is v[2i-1] v[2i] v[2i+2] v[2i+1]
      for (std::size_t i = 0; i + 3 < n; i += 2)
        polygon(AssembledPolygon{{i, i + 1, i + 3, i + 2}, quadsFirst ? 0u : 2u, false});
      break;
    case gl::POLYGON: {  // 1 / 1: a polygon's provoking vertex is its first under both conventions
      if (n < 3) break;
      AssembledPolygon p{{}, 0, true};
      for (std::size_t i = 0; i < n; ++i) p.v.push_back(i);
      polygon(std::move(p));
      break;
    }
    default: break;
  }
}

}  // namespace ff::ref
