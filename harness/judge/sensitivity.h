// Sensitivity mutants (ref/variant.h, kSensitivityMutants): the correct reference's outputs moved by a
// fixed small amount after the scene is played, so `ffconform mutants` shows which cases' bounds can
// see an error of that size. The amounts are the smallest errors a user of GL notices: 2/255 on a
// colour channel, a quarter pixel in x, 1e-4 of the depth range, one missing pixel.
#pragma once
#include <string>

#include "harness/case/scene.h"
#include "ref/outputs.h"
#include "ref/variant.h"

namespace ff {

inline constexpr double kSenseColor = 2.0 / 255.0;
inline constexpr double kSenseWindowXY = 0.25;  // pixels
inline constexpr double kSenseWindowZ = 1e-4;   // window z, depth range [0, 1]

bool is_sensitivity_mutant(ref::Mutant m);

// Applies mutant `m` to `out` (the reference's own outputs for scene `s`, coverage classes and
// writer counts included). Returns what was changed ("draw 0 vertex 0 r 0.5 -> 0.508"), or an empty
// string when the outputs hold nothing it can change (no vertex, no pixel of that kind).
std::string apply_sensitivity(ref::Mutant m, const Scene& s, Outputs& out);

// The layer whose compared quantity mutant `m` moves: "vertices", "color" or "coverage".
const char* sensitivity_layer(ref::Mutant m);

}  // namespace ff
