// The scene case format (docs/case-format.md is its one description): text -> Scene.
// Every mistake is a UserError naming file:line:column, the offending token and a hint.
#pragma once
#include <string>

#include "harness/case/error.h"
#include "harness/case/scene.h"

namespace ff {

// How much geometry one `@mesh` may generate. Each triangle becomes six calls (Normal, Vertex x3), and
// a run holds the calls, two sets of outputs and one comparison row per value: at 2^15 triangles that
// is about 170 MB over a small case's in the run's process (measured, docs/hardening.md), so the
// defaults keep a case under ~200 MB; the catalogue's largest mesh has 256 triangles. Over a limit is
// a UserError at the @mesh line that says which key to lower.
struct ParseLimits {
  long maxMeshTriangles = 1L << 15;          // sphere/ellipsoid/torus: counted before tessellating;
                                             // implicit: the polygonized result
  long maxImplicitCells = 128L * 128 * 128;  // implicit: grid^3 lattice cells (grid <= 128)
};

// Parses a case's text; `file` names it in errors and decides Scene::name and expectFail.
Scene parse_case_text(const std::string& text, const std::string& file, const ParseLimits& limits = {});

// Reads and parses a case file; an unreadable file is a UserError too (line 0).
Scene parse_case_file(const std::string& path);

// "lighting/spot_edge" for ".../cases/lighting/spot_edge.case": the path after its last `cases/`
// component, without ".case". Outside a cases/ folder: parent folder name + "/" + stem, or the stem.
std::string scene_name_for(const std::string& path);

}  // namespace ff
