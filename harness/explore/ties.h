// Exact ties built by construction: a light and a normal whose dot products GL computes exactly 0 in
// binary32, whatever the evaluation order (fused multiply-add included). Random numbers land on such a
// tie almost never; the implementations differ exactly there (a strict or non-strict comparison, 0^0).
#pragma once
#include <array>

#include "harness/explore/rng.h"

namespace ff::explore {

using Vec3d = std::array<double, 3>;

// A directional light and a normal with n·ĥ = 0 exactly and n·VP̂ != 0 (GL 2.1 §2.14.1, infinite viewer:
// ĥ = normalize(VP̂ + (0,0,1))). The light lies along ±x or ±y with a power-of-two length, so VP̂ is an
// axis and ĥ = (±c, 0, c) or (0, ±c, c) with both c the same binary32; the normal's components on
// ĥ's two axes are opposite powers of two, so each product n_i·c is exact and the sum is exactly 0 in
// any order (a fused multiply-add adds the rounding error of n_i·c, which is 0). Its third component
// is free: ĥ has 0 there. `towardLight`: n·VP̂ > 0, else n·VP̂ < 0 (for a back face, which lights
// with −n). Holds for the normal as given; a modelview whose inverse transpose is a signed permutation
// times a power of two (identity, LookAt along −z, Scale by ±2^k) keeps it.
Vec3d half_tie_light(Rng& r);
Vec3d half_tie_normal(const Vec3d& light, bool towardLight, Rng& r);

// A normal with n·VP̂ = 0 exactly for the directional light `l`: l × a for an axis a. Exact in any
// order when l's nonzero components share one magnitude (axes and diagonals): VP̂'s components are then
// one binary32 c with signs, n's are ±|l_i|, and the products cancel pairwise.
Vec3d light_tie_normal(const Vec3d& l, Rng& r);

}  // namespace ff::explore
