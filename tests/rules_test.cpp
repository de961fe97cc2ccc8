// Deviations as rules and the precision verdict, on real scenes.
//  - A new scene, named in no list, that meets a known Mesa behaviour is KNOWN-DEVIATION through the
//    rule (feedback colours not flat-shaded, GL 2.1 §2.14.7 / §5.3: the behaviour the catalogue's three
//    flat cases document in golden/deviations/*-llvmpipe.txt).
//  - A line with clip coordinates around 1e6 whose clipped vertex is 0.2 px off is QUALITY-WARNING (the
//    loose bound of ref/precision_bound.h, hand-evaluated below); the far-line case whose line vanishes
//    entirely stays FAIL.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/case/parser.h"
#include "harness/judge/deviation_rules.h"
#include "harness/judge/verdict.h"
#include "harness/play/ref_context.h"
#include "harness/run/runner.h"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace ff {
namespace {

const std::string kSrc = FF_SOURCE_DIR;

// A flat-shaded triangle with three vertex colours, clipped by the left plane (x = -8.25 is outside
// Ortho 0..32): a peer's scene, in no deviation list.
constexpr const char* kPeerCase = R"(# peer: flat-shaded triangle through the left clip plane
@title flat-shaded clipped triangle (peer scene)
@size 32 32
MatrixMode PROJECTION
Ortho 0 32 0 32 -1 1
MatrixMode MODELVIEW
ShadeModel FLAT
Begin TRIANGLES
  Color 1 0 0
  Vertex -8.25 4.25 0
  Color 0 1 0
  Vertex 28.25 4.25 0
  Color 0 0 1
  Vertex 16.25 28.25 0
End
)";

TEST(Rules, NewFlatShadedSceneIsAKnownDeviationThroughTheRule) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  const fs::path root = fs::temp_directory_path() / ("ff_rules_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "cases" / "peer");
  fs::create_directories(root / "golden");
  fs::copy(kSrc + "/golden/deviations", root / "golden" / "deviations");
  std::ofstream(root / "cases/peer/flat_clipped_triangle.case") << kPeerCase;
  const std::string cmd = std::string(FF_BINARY_DIR) + "/tools/ffconform run --live-reference --quiet --no-report " +
                          "--backend osmesa,egl --out " + (root / "out").string() + " " +
                          (root / "cases/peer/flat_clipped_triangle.case").string() + " > " +
                          (root / "log.txt").string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  std::stringstream log;
  log << std::ifstream(root / "log.txt").rdbuf();
  EXPECT_EQ(WEXITSTATUS(st), 0) << log.str();
  std::stringstream text;
  text << std::ifstream(root / "out/results.json").rdbuf();
  const json r = json::parse(text.str());
  ASSERT_EQ(r["cases"].size(), 2u);
  for (const json& c : r["cases"]) {
    EXPECT_EQ(c["verdict"], "KNOWN-DEVIATION") << c["backend"] << ": " << c["message"];
    EXPECT_EQ(c["deviation"]["rule"], "feedback-not-flat") << c.dump();
  }
  fs::remove_all(root);
}

// The same rule does not excuse more than it names: a flat scene whose image is also wrong is FAIL, and
// the message says which part the rule explains.
TEST(Rules, RuleExplainsOnlyItsPartAndTheRestStaysFail) {
  Scene s = parse_case_text(kPeerCase, "cases/peer/flat_clipped_triangle.case");
  const RefRun ref = run_reference(s, RefOptions{});
  Outputs gl = ref.out;
  ASSERT_FALSE(gl.primitives.empty());
  gl.primitives[0].v[0].color[1] += 0.5;  // a vertex colour off: what the rule explains
  for (float& f : gl.image.rgba) f = 0;   // and nothing drawn: what it does not
  CompareBounds b;
  b.color = ref.bounds.color, b.position = ref.bounds.position, b.depth = ref.bounds.depth;
  b.pixelColor = ref.bounds.color + 1.5 * ref.bounds.gradient;
  const CompareResult cmp = compare_outputs(s, ref.out, gl, b);
  const DeviationList rules = load_deviations(kSrc + "/golden/deviations/osmesa-llvmpipe.txt");
  JudgeContext jc;
  jc.ref = &ref.out;
  jc.rules = &rules;
  const Judgement j = judge(s, WorkerOutcome{WorkerStatus::Ok, "", &gl}, &cmp, jc);
  EXPECT_EQ(j.verdict, Verdict::Fail) << j.message;
  EXPECT_NE(j.message.find("rule feedback-not-flat explains the vertex colours, not the coverage"), std::string::npos)
      << j.message;
  gl.image = ref.out.image;  // only the colours wrong: the rule explains all of it
  const CompareResult colours = compare_outputs(s, ref.out, gl, b);
  EXPECT_EQ(judge(s, WorkerOutcome{WorkerStatus::Ok, "", &gl}, &colours, jc).verdict, Verdict::KnownDeviation);
}

// Judges `gl` against the reference of a catalogue case with its bounds, the loose bound and no rules.
Judgement judge_against_reference(const Outputs& gl, const RefRun& ref, const Scene& s) {
  CompareBounds b;
  b.color = ref.bounds.color, b.position = ref.bounds.position, b.depth = ref.bounds.depth;
  b.pixelColor = ref.bounds.color + 1.5 * ref.bounds.gradient;
  const CompareResult cmp = compare_outputs(s, ref.out, gl, b);
  JudgeContext jc;
  jc.ref = &ref.out;
  jc.bounds = &b;
  jc.loose = ref::loose_bounds(ref.bounds, ref.magnitudes);
  jc.clipMagnitude = ref.magnitudes.clip;
  return judge(s, WorkerOutcome{WorkerStatus::Ok, "", &gl}, &cmp, jc);
}

TEST(Precision, ClippedVertexFromAMillionWOffByAFifthOfAPixelIsAQualityWarning) {
  // cases/clip/line_far_endpoint_1e6: Ortho -1..1 keeps clip = object coordinates, so the far endpoint's
  // |x|/w is 1e6 and the viewport's half extent is 16 px. Loose bound (hand evaluation of
  // ref/precision_bound.h): (48 + 3 + 6) ops · 1e-5 · 16 · (1 + 1e6) + 2^-8 = 9120.0 px; tight bound 0.0202 px.
  const Scene s = parse_case_file(kSrc + "/cases/clip/line_far_endpoint_1e6.case");
  const RefRun ref = run_reference(s, RefOptions{});
  EXPECT_DOUBLE_EQ(ref.magnitudes.clip, 1e6);
  EXPECT_DOUBLE_EQ(ref.magnitudes.extent, 16);
  EXPECT_NEAR(ref::loose_bounds(ref.bounds, ref.magnitudes).position, 57e-5 * 16 * (1 + 1e6) + 1.0 / 256, 1e-6);
  Outputs gl = ref.out;
  ASSERT_EQ(gl.primitives.size(), 1u);
  gl.primitives[0].v[1].y += 0.2;  // the clipped vertex, 0.2 px off
  const Judgement j = judge_against_reference(gl, ref, s);
  EXPECT_EQ(j.verdict, Verdict::QualityWarning) << j.message;
  EXPECT_NE(j.message.find("loose bound"), std::string::npos) << j.message;
  // Without the magnitudes (an unclipped line near the origin would have them ~1), the same shift is FAIL.
  ref::Magnitudes small = ref.magnitudes;
  small.clip = 1;
  RefRun near = ref;
  near.magnitudes = small;
  EXPECT_EQ(judge_against_reference(gl, near, s).verdict, Verdict::Fail);
}

TEST(Precision, FarLineThatVanishesEntirelyStaysFail) {
  // cases/extreme/far_endpoint_2p32: llvmpipe discards the whole line (golden/deviations, rule
  // far-clip-discard). However loose the position bound at 2^32 w, a missing primitive and its missing
  // pixels are not a precision shortfall.
  const Scene s = parse_case_file(kSrc + "/cases/extreme/far_endpoint_2p32.case");
  const RefRun ref = run_reference(s, RefOptions{});
  Outputs gl = ref.out;
  gl.primitives.clear();
  for (float& f : gl.image.rgba) f = 0;
  EXPECT_EQ(judge_against_reference(gl, ref, s).verdict, Verdict::Fail);
}

}  // namespace
}  // namespace ff
