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
// GL lights vertices and interpolates their colours (§2.14, §3.5.1); the slides' third level, Phong
// shading, interpolates eye position and normal and lights every fragment (ref/phong.h). Not GL.
enum class Shading : std::uint8_t { Gouraud, Phong };

// Deliberately wrong references (each must be killed by at least one case of the catalogue), and
// legal controls: alternatives the spec allows, which no case may fail (a FAIL would be the suite
// rejecting what GL permits).
enum class Mutant : std::uint8_t {
  None,
  SlideHalfVector,        // h = (l+v)/2 used as if it were GL's rule
  SpecularWithoutFi,      // specular term not zeroed when n·VP <= 0
  AttenuateDirectional,   // attenuation applied to lights with w = 0
  SpotStrictEdge,         // '>' instead of '>=' at the spot cone edge
  NoNormalize,            // NORMALIZE ignored
  BresenhamTruncated,     // control: Bresenham from (int)(c - 1/2) endpoints, the line moved by up to a pixel
                          // in x and y, which §3.4.1 rule 1 allows ("no more than one unit in either x or y")
  LastPixelDrawn,         // line segments not half-open: the last fragment is drawn
  ClipFromFarEndpoint,    // clipped vertex interpolated with t measured from the outside endpoint
  NoClampBeforeInterp,    // colours interpolated before clamping to [0,1]
  FrontColorForBack,      // back-facing polygons get the front colour under two-sided lighting
  BresenhamXOnly,         // the slide's Bresenham (|m| <= 1) on every line, steep ones too: x steps only
  // Sensitivity mutants: the correct reference whose output is then moved by a fixed small amount
  // (harness/sensitivity.cpp), to show that each case's bounds can see an error of that size.
  SenseVertexColor,       // one channel of one feedback vertex's colour by 2/255
  SenseWindowXY,          // one feedback vertex's window x by 0.25 px
  SenseWindowZ,           // one feedback vertex's window z by 1e-4
  SensePixelColor,        // one channel of one pixel the colour layer compares by 2/255
  SensePixelRemoved,      // one covered pixel the coverage layer requires set to the clear colour
};
inline constexpr Mutant kAllMutants[] = {
    Mutant::SlideHalfVector,   Mutant::SpecularWithoutFi,  Mutant::AttenuateDirectional,
    Mutant::SpotStrictEdge,    Mutant::NoNormalize,        Mutant::BresenhamXOnly,
    Mutant::LastPixelDrawn,    Mutant::ClipFromFarEndpoint, Mutant::NoClampBeforeInterp,
    Mutant::FrontColorForBack};
inline constexpr Mutant kLegalControls[] = {Mutant::BresenhamTruncated};
inline constexpr Mutant kSensitivityMutants[] = {Mutant::SenseVertexColor, Mutant::SenseWindowXY, Mutant::SenseWindowZ,
                                                 Mutant::SensePixelColor, Mutant::SensePixelRemoved};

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
    case Mutant::BresenhamXOnly: return "bresenham-x-only";
    case Mutant::SenseVertexColor: return "sense-vertex-color";
    case Mutant::SenseWindowXY: return "sense-window-xy";
    case Mutant::SenseWindowZ: return "sense-window-z";
    case Mutant::SensePixelColor: return "sense-pixel-color";
    case Mutant::SensePixelRemoved: return "sense-pixel-removed";
  }
  return "?";
}

struct Variants {
  LineAlgo line = LineAlgo::DiamondExit;
  PointRule point = PointRule::GL;
  HalfVector half = HalfVector::Spec;
  Mutant mutant = Mutant::None;
  int subpixelBits = 8;  // the grid diamond-exit decisions are made on (a GL backend reports GL_SUBPIXEL_BITS)
  Shading shading = Shading::Gouraud;   // smooth-shaded lit polygons only; flat ones keep the provoking colour
};

}  // namespace ff::ref
