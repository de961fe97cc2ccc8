// Named variants of the reference: the lecture slides' algorithms (kept beside the GL rule) and
// deliberately wrong mutants (to prove the catalogue can tell right from wrong). The default
// Variants{} is the GL 2.1 specification.
#pragma once
#include <cstdint>
#include <string_view>

namespace ff::ref {

enum class LineAlgo : std::uint8_t { DiamondExit, Bresenham, Midpoint, DDA };  // GL rule: DiamondExit (§3.4.1)
enum class PointRule : std::uint8_t { GL, Round };                            // GL: floor (§3.3.1); slide: ROUND(x)
enum class HalfVector : std::uint8_t { Spec, SlideAverage };                  // spec: normalize(VP+VPe); slide: (l+v)/2

// Deliberately wrong references. Each must be killed by at least one case of the catalogue.
enum class Mutant : std::uint8_t {
  None,
  SlideHalfVector,        // h = (l+v)/2 used as if it were GL's rule
  SpecularWithoutFi,      // specular term not zeroed when n·VP <= 0
  AttenuateDirectional,   // attenuation applied to lights with w = 0
  SpotStrictEdge,         // '>' instead of '>=' at the spot cone edge
  NoNormalize,            // NORMALIZE ignored
  BresenhamTruncated,     // Bresenham from (int)-truncated endpoints used as the GL line rule
  LastPixelDrawn,         // line segments not half-open: the last fragment is drawn
  ClipFromFarEndpoint,    // clipped vertex interpolated with t measured from the outside endpoint
  NoClampBeforeInterp,    // colours interpolated before clamping to [0,1]
  FrontColorForBack,      // back-facing polygons get the front colour under two-sided lighting
};
inline constexpr Mutant kAllMutants[] = {
    Mutant::SlideHalfVector,   Mutant::SpecularWithoutFi,  Mutant::AttenuateDirectional,
    Mutant::SpotStrictEdge,    Mutant::NoNormalize,        Mutant::BresenhamTruncated,
    Mutant::LastPixelDrawn,    Mutant::ClipFromFarEndpoint, Mutant::NoClampBeforeInterp,
    Mutant::FrontColorForBack};

constexpr std::string_view mutant_name(Mutant m) {
  switch (m) {
    case Mutant::None: return "none";
    case Mutant::SlideHalfVector: return "slide-half-vector";
    case Mutant::SpecularWithoutFi: return "specular-without-fi";
    case Mutant::AttenuateDirectional: return "attenuate-directional";
    case Mutant::SpotStrictEdge: return "spot-strict-edge";
    case Mutant::NoNormalize: return "no-normalize";
    case Mutant::BresenhamTruncated: return "bresenham-truncated";
    case Mutant::LastPixelDrawn: return "last-pixel-drawn";
    case Mutant::ClipFromFarEndpoint: return "clip-from-far-endpoint";
    case Mutant::NoClampBeforeInterp: return "no-clamp-before-interp";
    case Mutant::FrontColorForBack: return "front-color-for-back";
  }
  return "?";
}

struct Variants {
  LineAlgo line = LineAlgo::DiamondExit;
  PointRule point = PointRule::GL;
  HalfVector half = HalfVector::Spec;
  Mutant mutant = Mutant::None;
  int subpixelBits = 8;  // the grid diamond-exit decisions are made on (a GL backend reports GL_SUBPIXEL_BITS)
};

}  // namespace ff::ref
