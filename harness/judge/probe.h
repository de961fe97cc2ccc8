// The @probe layer: values a case expects at a pixel or a feedback vertex, written down from outside
// the suite (a peer suite's test, a hand calculation). Both sides are checked against them: a
// reference that misses one is a reference failure, reported as such, so the reference is checked
// independently of itself; GL missing one fails the layer too.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "harness/case/scene.h"
#include "harness/judge/compare.h"
#include "ref/outputs.h"

namespace ff {

// The probed value on one side: a pixel's RGBA, or the N-th vertex's primary colour in feedback order
// (every vertex of every primitive, 0-based); nothing when the pixel or vertex does not exist.
std::optional<std::array<double, 4>> probed_value(const Probe& p, const Outputs& o);

// One side against one probe: empty when within tolerance, else what differs ("(0.5,0,0,1) vs
// expected (1,0,0,1), 0.5 beyond 0.01").
std::string probe_mismatch(const Probe& p, const Outputs& o);

// Fills out.probe: every probe on the reference and on GL.
void compare_probes(const Scene& scene, const Outputs& ref, const Outputs& actual, CompareResult& out);

}  // namespace ff
