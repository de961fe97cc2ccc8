// Every precision tier against the MPFR oracle, on every case of cases/ and on tie scenes.
//
// Expected values: the oracle is the MPFR tier at 200 bits (its own error, ~2^-200 relative, is far
// below any bound here), read from the case's golden when the golden is fresh, else run live.
// Per-tier bound (docs/error-model.md §5): the error model's operation-count bound for the case
// (ref/error_model.h, lighting_bounds + position_bounds, derived from the case's state) with §2.1.1's
// per-operation 1e-5 replaced by kTierEpsMultiple · ε_tier and without the ½-LSB conversion and
// subpixel snapping terms (tier_bounds). Decisions (which primitives survive clipping, which pixels
// are covered) come from exact predicates and must be identical in every tier on tie scenes; on the
// catalogue the tiers from double up must match the oracle's coverage exactly.
//
// float is not held to its bound on cases/extreme/ here: its failures there (overflowed n·n, far
// clipped endpoints, DDA drift) are SHOWN by `ffconform bench` (docs/bench.md), not hidden.
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include <gtest/gtest.h>

#include "harness/golden/golden.h"
#include "harness/case/parser.h"
#include "harness/play/ref_context.h"

namespace ff {
namespace {
namespace fs = std::filesystem;

double tier_epsilon(Tier t) {
  switch (t) {
    case Tier::Float: return std::ldexp(1.0, -23);
    case Tier::SimdFloat: return std::ldexp(1.0, -23);  // docs/error-model.md §7: the float tier's budget holds
    case Tier::Double: return std::ldexp(1.0, -52);
    case Tier::LongDouble: return std::ldexp(1.0, -63);
    case Tier::Float128: return std::ldexp(1.0, -112);
    case Tier::Mpfr: return std::ldexp(1.0, -200);
  }
  return 1;
}

std::vector<std::string> catalogue() {
  std::vector<std::string> v;
  const fs::path root = fs::path(FF_SOURCE_DIR) / "cases";
  if (!fs::exists(root)) return v;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".case") v.push_back(e.path().string());
  std::sort(v.begin(), v.end());
  return v;
}

struct Oracle {
  Outputs out;
  ref::ErrorBounds bounds;
};

// The oracle for a scene: its fresh golden, else a live MPFR run. Cached across the tier tests.
const Oracle& oracle_for(const Scene& s) {
  static std::map<std::string, Oracle> cache;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  auto it = cache.find(s.name + "\n" + s.text);
  if (it != cache.end()) return it->second;
  Oracle o;
  std::optional<Golden> g;
  try {
    g = load_golden(FF_SOURCE_DIR, s);
  } catch (const std::exception&) {
    g.reset();
  }
  if (g && !golden_is_stale(*g, s) && g->tier == "mpfr") {
    o.out = std::move(g->out);
    o.bounds = g->bounds;
  } else {
    RefOptions opt;
    opt.tier = Tier::Mpfr;
    RefRun r = run_reference(s, opt);
    o.out = std::move(r.out);
    o.bounds = r.bounds;
  }
  return cache.emplace(s.name + "\n" + s.text, std::move(o)).first->second;
}

// Absolute difference that treats two NaNs as equal and one NaN as infinitely far.
double diff(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : INFINITY;
  if (a == b) return 0;  // equal infinities
  return std::fabs(a - b);
}

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

struct Mismatch {
  std::vector<std::string> lines;
  void add(const std::string& s) {
    if (lines.size() < 40) lines.push_back(s);
  }
};

// Compares one tier's outputs with the oracle's within `b`; `exactCoverage` also requires identical
// coverage classes and identical sets of written pixels.
void compare(const Scene& s, const Outputs& got, const Oracle& o, const ref::ErrorBounds& b, double opEps,
             bool exactCoverage, Mismatch& mm) {
  const std::string at = s.name + ": ";
  if (got.primitives.size() != o.out.primitives.size()) {
    mm.add(at + "primitive count " + std::to_string(got.primitives.size()) + " vs oracle " +
           std::to_string(o.out.primitives.size()));
    return;
  }
  for (size_t i = 0; i < got.primitives.size(); ++i) {
    const OutPrimitive &p = got.primitives[i], &q = o.out.primitives[i];
    if (p.kind != q.kind || p.v.size() != q.v.size() || p.drawIndex != q.drawIndex) {
      mm.add(at + "primitive " + std::to_string(i) + " differs in kind/vertex count/draw");
      return;
    }
    for (size_t j = 0; j < p.v.size(); ++j) {
      const OutVertex &u = p.v[j], &w = q.v[j];
      const double dp = std::max(diff(u.x, w.x), diff(u.y, w.y)), dz = diff(u.z, w.z);
      double dc = 0;
      for (int k = 0; k < 4; ++k)
        dc = std::max({dc, diff(u.color[k], w.color[k]), diff(u.secondary[k], w.secondary[k])});
      auto where = at + "primitive " + std::to_string(i) + " vertex " + std::to_string(j) + ": ";
      if (!(dp <= b.position)) mm.add(where + "window x/y off by " + g3(dp) + " > " + g3(b.position));
      if (!(dz <= b.depth)) mm.add(where + "depth off by " + g3(dz) + " > " + g3(b.depth));
      if (!(dc <= b.color)) mm.add(where + "colour off by " + g3(dc) + " > " + g3(b.color));
    }
  }
  if (got.glErrors != o.out.glErrors) mm.add(at + "GL errors differ");
  if (exactCoverage) {
    if (got.coverage != o.out.coverage) {
      size_t n = 0;
      for (size_t i = 0; i < std::min(got.coverage.size(), o.out.coverage.size()); ++i)
        n += got.coverage[i] != o.out.coverage[i];
      mm.add(at + "coverage differs in " + std::to_string(n) + " pixels");
    }
  }
  // Pixels: the colour bound, the tier's interpolation parameter (16 operations on a colour range
  // of at most 1) and the conversion of both sides to float (2 · 2^-24).
  const double pixTol = b.color + 16 * opEps + std::ldexp(1.0, -23);
  if (got.image.rgba.size() != o.out.image.rgba.size()) {
    mm.add(at + "image size differs");
    return;
  }
  long bad = 0, setDiff = 0;
  double worst = 0;
  for (size_t i = 0; i < got.image.rgba.size(); i += 4) {
    bool gz = true, oz = true;
    for (int k = 0; k < 4; ++k) {
      gz = gz && got.image.rgba[i + k] == 0;
      oz = oz && o.out.image.rgba[i + k] == 0;
    }
    if (gz != oz) {
      ++setDiff;
      continue;
    }
    for (int k = 0; k < 4; ++k) {
      const double d = diff(got.image.rgba[i + k], o.out.image.rgba[i + k]);
      worst = std::max(worst, d);
      if (!(d <= pixTol)) {
        ++bad;
        break;
      }
    }
  }
  if (exactCoverage && setDiff) mm.add(at + std::to_string(setDiff) + " pixels written on one side only");
  if (bad) mm.add(at + std::to_string(bad) + " pixels off by up to " + g3(worst) + " > " + g3(pixTol));
}

class TierVsOracle : public ::testing::TestWithParam<Tier> {};

TEST_P(TierVsOracle, EveryCaseWithinItsOwnBound) {
  const Tier tier = GetParam();
  const auto files = catalogue();
  if (files.empty()) GTEST_SKIP() << "no cases under " FF_SOURCE_DIR "/cases";
  const double opEps = ref::kTierEpsMultiple * tier_epsilon(tier);
  Mismatch mm;
  int checked = 0, skipped = 0;
  for (const auto& f : files) {
    // float at the extremes: reported by the bench (docs/bench.md), not asserted here.
    const bool float32 = tier == Tier::Float || tier == Tier::SimdFloat;
    if (float32 && f.find("/cases/extreme/") != std::string::npos) {
      ++skipped;
      continue;
    }
    Scene s;
    try {
      s = parse_case_file(f);
    } catch (const std::exception& e) {
      mm.add(f + ": does not parse: " + e.what());
      continue;
    }
    const Oracle& o = oracle_for(s);
    RefOptions opt;
    opt.tier = tier;
    RefRun r = run_reference(s, opt);
    const ref::ErrorBounds b = ref::tier_bounds(o.bounds, opEps, opt.variants.subpixelBits);
    compare(s, r.out, o, b, opEps, !float32, mm);
    ++checked;
  }
  std::string all;
  for (const auto& l : mm.lines) all += "  " + l + "\n";
  EXPECT_TRUE(mm.lines.empty()) << tier_name(tier) << ": " << mm.lines.size() << " mismatches (first 40):\n" << all;
  RecordProperty("cases_checked", checked);
  RecordProperty("cases_skipped", skipped);
}

INSTANTIATE_TEST_SUITE_P(Tiers, TierVsOracle,
                         ::testing::Values(Tier::Float, Tier::SimdFloat, Tier::Double, Tier::LongDouble,
                                           Tier::Float128),
                         [](const auto& info) {
                           std::string n(tier_name(info.param));
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

// ---- tie scenes: exact predicates decide the same in every tier ----

constexpr Tier kAllTiers[] = {Tier::Float, Tier::Double, Tier::LongDouble, Tier::Float128, Tier::Mpfr};

std::vector<RefRun> run_all_tiers(const std::string& text, const std::string& name) {
  Scene s = parse_case_text(text, "tiers_test/" + name + ".case");
  std::vector<RefRun> runs;
  for (Tier t : kAllTiers) {
    RefOptions opt;
    opt.tier = t;
    runs.push_back(run_reference(s, opt));
  }
  return runs;
}

std::vector<bool> written(const Image& img) {
  std::vector<bool> w;
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    w.push_back(img.rgba[i] != 0 || img.rgba[i + 1] != 0 || img.rgba[i + 2] != 0 || img.rgba[i + 3] != 0);
  return w;
}

void expect_same_decisions(const std::vector<RefRun>& runs) {
  const RefRun& o = runs.back();  // MPFR
  for (size_t t = 0; t + 1 < runs.size(); ++t) {
    SCOPED_TRACE(std::string(tier_name(kAllTiers[t])));
    ASSERT_EQ(runs[t].out.primitives.size(), o.out.primitives.size());
    for (size_t i = 0; i < o.out.primitives.size(); ++i)
      EXPECT_EQ(runs[t].out.primitives[i].kind, o.out.primitives[i].kind);
    EXPECT_EQ(runs[t].out.coverage, o.out.coverage);
    EXPECT_EQ(written(runs[t].out.image), written(o.out.image));
  }
}

const char* kOrthoUnit = "MatrixMode PROJECTION\nOrtho -1 1 -1 1 -1 1\nMatrixMode MODELVIEW\n";

TEST(TierTies, PointsExactlyOnClipPlanesAreKeptInEveryTier) {
  // §2.12: the volume is closed (-w <= x <= w) and a user plane keeps p·e >= 0. x = 1 = w lies on the
  // right plane; x = 0x1.000002p+0 (one float ULP beyond) is outside; (0.5, 0) lies on the user plane
  // x = 0.5 (p = (-1, 0, 0, 0.5)). Hand count: 3 points, 2 kept, in every tier.
  std::string t = std::string("@size 16 16\n") + kOrthoUnit +
                  "ClipPlane CLIP_PLANE0 -1 0 0 0.5\nEnable CLIP_PLANE0\n"
                  "Begin POINTS\nVertex 0.5 0\nVertex -1 0.5\nVertex 0x1.000002p+0 0\nEnd\n";
  auto runs = run_all_tiers(t, "point_on_plane");
  expect_same_decisions(runs);
  EXPECT_EQ(runs.back().out.primitives.size(), 2u);
}

TEST(TierTies, VertexExactlyOnSpotConeIsLitInEveryTier) {
  // §2.14.1: spot is (P̂V·ŝ)^e when P̂V·ŝ >= cos(cutoff), inclusive. Cutoff 90 with the vertex at 90°
  // from the axis: the dot is exactly 0 = cos 90° (exact in every tier, cos_deg(90) = 0), exponent 0,
  // so spot = 0^0 = 1 and the colour is the light's ambient 1 (hand calc; other terms are 0). Cutoff 0
  // with the vertex on the axis: dot exactly 1 >= cos 0 = 1, lit too.
  std::string t = std::string("@size 16 16\n") + kOrthoUnit +
                  "Enable LIGHTING\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\n"
                  "Material FRONT AMBIENT 1 1 1 1\nMaterial FRONT DIFFUSE 0 0 0 1\n"
                  "Enable LIGHT0\nLight LIGHT0 POSITION 0 0 0 1\nLight LIGHT0 SPOT_DIRECTION 1 0 0\n"
                  "Light LIGHT0 SPOT_CUTOFF 90\nLight LIGHT0 AMBIENT 1 1 1 1\nLight LIGHT0 DIFFUSE 0 0 0 1\n"
                  "Light LIGHT0 SPECULAR 0 0 0 1\n"
                  "Begin POINTS\nVertex 0 0.5 0\nEnd\n"
                  "Light LIGHT0 SPOT_CUTOFF 0\nBegin POINTS\nVertex 0.5 0 0\nEnd\n";
  auto runs = run_all_tiers(t, "spot_edge");
  expect_same_decisions(runs);
  for (size_t k = 0; k < runs.size(); ++k) {
    SCOPED_TRACE(std::string(tier_name(kAllTiers[k])));
    ASSERT_EQ(runs[k].out.primitives.size(), 2u);
    for (const auto& p : runs[k].out.primitives) EXPECT_EQ(p.v[0].color[0], 1.0);
  }
}

TEST(TierTies, LineEndpointsOnDiamondEdgesAndSnapTiesDecideAlikeInEveryTier) {
  // Window = object coordinates (Ortho 0 16 0 16 on a 16x16 viewport: scale 2/16, offset -1, both
  // exact). Endpoints on diamond corners (1, 2.5) and edges (2.25, 3.25): |dx|+|dy| = 1/2 exactly;
  // endpoints at odd multiples of 1/512: ties of the 8-bit subpixel snap (round half to even).
  std::string t =
      "@size 16 16\nMatrixMode PROJECTION\nOrtho 0 16 0 16 -1 1\nMatrixMode MODELVIEW\n"
      "Begin LINES\n"
      "Vertex 1 2.5\nVertex 9 2.5\n"
      "Vertex 2.25 3.25\nVertex 10.75 6\n"
      "Vertex 0x1.802p+1 0x1.406p+3\nVertex 0x1.c01p+3 0x1.803p+2\n"
      "Vertex 12.5 1\nVertex 12.5 13\n"
      "End\n";
  auto runs = run_all_tiers(t, "diamond_edges");
  expect_same_decisions(runs);
  EXPECT_EQ(runs.back().out.primitives.size(), 4u);
}

TEST(TierTies, CatalogueTieCasesDecideAlikeInEveryTier) {
  // The catalogue's own tie cases, where present (names from cases/extreme/).
  int found = 0;
  for (const char* name :
       {"extreme/point_on_left_plane", "extreme/spot_cutoff90_on_edge", "extreme/line_endpoints_k512",
        "extreme/line_on_pixel_boundary", "extreme/line_pixel_centre_endpoints", "extreme/point_at_integer_coordinates",
        "extreme/spot_cutoff0_aligned"}) {
    const fs::path p = fs::path(FF_SOURCE_DIR) / "cases" / (std::string(name) + ".case");
    if (!fs::exists(p)) continue;
    ++found;
    SCOPED_TRACE(name);
    Scene s = parse_case_file(p.string());
    std::vector<RefRun> runs;
    for (Tier t : kAllTiers) {
      RefOptions opt;
      opt.tier = t;
      runs.push_back(run_reference(s, opt));
    }
    expect_same_decisions(runs);
  }
  if (!found) GTEST_SKIP() << "no catalogue tie cases present";
}

}  // namespace
}  // namespace ff
