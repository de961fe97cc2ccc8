// Hostile scenes: every one finishes, quickly, with a defined answer from the reference (and, for
// a few, a defined worker status on OSMesa). Expected values are the spec's (GL 2.1 section named at
// each test) or hand calculation; "defined" means: no crash, no sanitizer report, no hang, and
// outputs of the right shape. Also replays every input kept under fuzz/regressions/.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "harness/case/testing.h"
#include "harness/case/error.h"
#include "harness/case/parser.h"
#include "harness/play/ref_context.h"
#include "harness/judge/deviations.h"
#include "harness/report/json_input.h"
#include "harness/report/results.h"
#include "harness/worker/worker.h"

namespace ff {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Ortho 0..w, 0..h: object x, y are window x, y (hand calculation, §2.11.1 with the default viewport).
Scene ortho_scene(int w, int h) {
  Scene s;
  s.name = "hostile/scene";
  s.width = w;
  s.height = h;
  s.calls = {op(Op::MatrixMode, {gl::PROJECTION}), op(Op::Ortho, {}, {0, float(w), 0, float(h), -1, 1}),
             op(Op::MatrixMode, {gl::MODELVIEW})};
  return s;
}

void add_prim(Scene& s, gl::Enum mode, const std::vector<std::array<float, 2>>& xy) {
  s.calls.push_back(op(Op::Begin, {mode}));
  for (auto [x, y] : xy) s.calls.push_back(op(Op::Vertex, {}, {x, y}));
  s.calls.push_back(op(Op::End));
}

// Plays `s` through the reference at `tier`; checks the outputs' shape and returns them.
Outputs run_ok(const Scene& s, Tier tier = Tier::Double) {
  RefOptions o;
  o.tier = tier;
  RefRun r = run_reference(s, o);
  EXPECT_EQ(r.out.image.rgba.size(), size_t(s.width) * s.height * 4);
  EXPECT_EQ(r.out.coverage.size(), size_t(s.width) * s.height);
  return std::move(r.out);
}

long covered(const Outputs& o) {
  long n = 0;
  for (size_t i = 0; i < o.image.rgba.size(); i += 4) n += o.image.rgba[i] != 0.0f;
  return n;
}

// One call of every op with every numeric argument NaN (then +inf, -inf), each followed by a
// triangle, a line and a point: the reference must finish at float and double. Defined verdict:
// no crash/UB (the sanitizer lane runs this), outputs of the right size, every image value finite
// or NaN only where a NaN colour reached a fragment (§2.14.6 clamps keep NaN: it is not < 0 or > 1).
TEST(Hostile, NanAndInfInEveryNumericArgument) {
  const int counts[] = {0,  0,  4, 4, 4, 0, 0, 0, 0, 0, 3, 4, 3, 4, 0, 0, 0, 0,
                        16, 16, 3, 4, 3, 6, 6, 9, 0, 0, 4, 4, 2, 4, 1, 1, 4, 0};
  const Op ops[] = {
      Op::Enable,         Op::Disable,    Op::Light,      Op::LightModel, Op::Material,     Op::ColorMaterial,
      Op::FrontFace,      Op::CullFace,   Op::ShadeModel, Op::Begin,      Op::Normal,       Op::Color,
      Op::SecondaryColor, Op::Vertex,     Op::End,        Op::MatrixMode, Op::LoadIdentity, Op::PushMatrix,
      Op::LoadMatrix,     Op::MultMatrix, Op::Translate,  Op::Rotate,     Op::Scale,        Op::Ortho,
      Op::Frustum,        Op::LookAt,     Op::PopMatrix,  Op::Clear,      Op::Viewport,     Op::Scissor,
      Op::DepthRange,     Op::ClipPlane,  Op::PointSize,  Op::LineWidth,  Op::ClearColor,   Op::ClearColor};
  static_assert(std::size(ops) == std::size(counts));
  for (float bad : {kNaN, kInf, -kInf}) {
    Scene s = ortho_scene(16, 16);
    s.calls.push_back(op(Op::Enable, {gl::LIGHTING}));
    s.calls.push_back(op(Op::Enable, {gl::LIGHT0}));
    s.calls.push_back(op(Op::Enable, {gl::SCISSOR_TEST}));
    s.calls.push_back(op(Op::Enable, {gl::CLIP_PLANE0}));
    for (size_t k = 0; k < std::size(ops); ++k) {
      if (counts[k] == 0) continue;
      Call c = op(ops[k], {}, std::vector<float>(counts[k], bad));
      if (ops[k] == Op::Light) c.e = {gl::LIGHT0, gl::POSITION};
      if (ops[k] == Op::LightModel) c.e = {gl::LIGHT_MODEL_AMBIENT};
      if (ops[k] == Op::Material) c.e = {gl::FRONT_AND_BACK, gl::DIFFUSE};
      if (ops[k] == Op::ClipPlane) c.e = {gl::CLIP_PLANE0};
      const bool vertex = ops[k] == Op::Vertex;
      if (vertex) s.calls.push_back(op(Op::Begin, {gl::TRIANGLES}));
      s.calls.push_back(c);
      if (vertex) {
        s.calls.push_back(op(Op::Vertex, {}, {1, 1}));
        s.calls.push_back(op(Op::Vertex, {}, {8, 1}));
        s.calls.push_back(op(Op::End));
      }
      add_prim(s, gl::TRIANGLES, {{{1, 1}}, {{12, 2}}, {{4, 12}}});
      add_prim(s, gl::LINES, {{{1, 1}}, {{12, 9}}});
      add_prim(s, gl::POINTS, {{{5, 5}}});
    }
    for (Tier t : {Tier::Float, Tier::Double}) run_ok(s, t);
  }
}

// Parsed form under @robustness: nan/inf tokens reach every float argument of a parsed case.
TEST(Hostile, RobustnessCaseWithNanAndInfParsesAndRuns) {
  const std::string text =
      "@robustness\n@size 16 16\nColor nan inf -inf 1\nNormal nan 0 1\nTranslate inf 0 0\n"
      "Begin TRIANGLES\nVertex nan 0 0\nVertex 0.5 inf\nVertex -inf 0.5\nEnd\nPointSize nan\nLineWidth inf\n"
      "Begin LINES\nVertex 0 0\nVertex 0.5 0.5\nEnd\nBegin POINTS\nVertex 0 0\nEnd\n";
  const Scene s = parse_case_text(text, "hostile/robust.case");
  run_ok(s);
}

// 1e38 coordinates: clipping (§2.12) removes or cuts them; what is left lies in the window.
TEST(Hostile, Coordinates1e38ClipToTheWindow) {
  Scene s = ortho_scene(16, 16);
  add_prim(s, gl::TRIANGLES, {{{-1e38f, -1e38f}}, {{1e38f, -1e38f}}, {{0, 1e38f}}});
  add_prim(s, gl::LINES, {{{-1e38f, 8}}, {{1e38f, 8.5f}}});
  add_prim(s, gl::POINTS, {{{1e38f, 1e38f}}});
  const Outputs o = run_ok(s);
  for (const auto& p : o.primitives)
    for (const auto& v : p.v) {
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y)) << v.x << " " << v.y;
      EXPECT_LE(std::fabs(v.x), 1e6);
    }
  // The 1e38 point is outside the view volume: no point primitive (§2.12, points clipped by centre).
  for (const auto& p : o.primitives) EXPECT_NE(p.kind, PrimKind::Point);
}

// Zero-size viewport (§2.11.1: w = h = 0 is legal): every vertex maps to (x, y) of the viewport; the
// triangle has zero area (no fragments); a point there still rasterizes its one pixel (hand: (0,0)).
TEST(Hostile, ZeroSizeViewport) {
  Scene s = ortho_scene(8, 8);
  s.calls.push_back(op(Op::Viewport, {}, {0, 0, 0, 0}));
  add_prim(s, gl::TRIANGLES, {{{1, 1}}, {{6, 1}}, {{3, 6}}});
  add_prim(s, gl::POINTS, {{{4, 4}}});
  const Outputs o = run_ok(s);
  EXPECT_TRUE(o.glErrors.empty());
  for (const auto& p : o.primitives)
    for (const auto& v : p.v) EXPECT_EQ(v.x, 0.0);
  EXPECT_EQ(covered(o), 1);  // the point's pixel; the zero-area triangle adds none (§3.5.1)
}

// Negative viewport/scissor sizes and NaN/1e38 GLint arguments (built directly, the parser rejects them):
// §2.11.1/§4.1.2 INVALID_VALUE, state unchanged; NaN/huge converted without undefined behaviour.
TEST(Hostile, NegativeAndNonFiniteViewport) {
  Scene s = ortho_scene(8, 8);
  s.calls.push_back(op(Op::Viewport, {}, {0, 0, -1, 8}));
  s.calls.push_back(op(Op::Scissor, {}, {0, 0, 8, -3}));
  s.calls.push_back(op(Op::Viewport, {}, {kNaN, 1e38f, -1e38f, kInf}));
  add_prim(s, gl::POINTS, {{{4, 4}}});
  const Outputs o = run_ok(s);
  ASSERT_GE(o.glErrors.size(), 2u);
  EXPECT_EQ(o.glErrors[0], gl::INVALID_VALUE);
  EXPECT_EQ(o.glErrors[1], gl::INVALID_VALUE);
}

// §3.3: PointSize 0 is INVALID_VALUE, size stays 1 (hand: one pixel). 1e6: clamped (kMaxPointSize),
// fragments only inside the window: an 8x8 window is covered completely, in well under a second.
TEST(Hostile, PointSizeZeroAndHuge) {
  Scene s = ortho_scene(8, 8);
  s.calls.push_back(op(Op::PointSize, {}, {0}));
  add_prim(s, gl::POINTS, {{{2.5f, 2.5f}}});
  Outputs o = run_ok(s);
  ASSERT_EQ(o.glErrors.size(), 1u);
  EXPECT_EQ(o.glErrors[0], gl::INVALID_VALUE);
  EXPECT_EQ(covered(o), 1);
  EXPECT_NE(o.image.at(2, 2)[0] + o.image.at(2, 2)[3], 0.0f);

  Scene h = ortho_scene(8, 8);
  h.calls.push_back(op(Op::PointSize, {}, {1e6f}));
  for (int k = 0; k < 50; ++k) add_prim(h, gl::POINTS, {{{4, 4}}});
  const auto t0 = std::chrono::steady_clock::now();
  o = run_ok(h);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_TRUE(o.glErrors.empty());
  EXPECT_EQ(covered(o), 64);
  for (Coverage c : o.coverage) EXPECT_EQ(c, Coverage::Must);  // every variant's square holds the window
}

// §3.4.2: LineWidth 0 is INVALID_VALUE (width stays 1); 1e6 is clamped and bounded.
TEST(Hostile, LineWidthZeroAndHuge) {
  Scene s = ortho_scene(8, 8);
  s.calls.push_back(op(Op::LineWidth, {}, {0}));
  add_prim(s, gl::LINES, {{{0.5f, 3.5f}}, {{7.5f, 3.5f}}});
  Outputs o = run_ok(s);
  ASSERT_EQ(o.glErrors.size(), 1u);
  EXPECT_EQ(o.glErrors[0], gl::INVALID_VALUE);
  EXPECT_EQ(covered(o), 7);  // hand: x-major, half-open diamond exit: columns 0..6 of row 3

  Scene h = ortho_scene(8, 8);
  h.calls.push_back(op(Op::LineWidth, {}, {1e6f}));
  add_prim(h, gl::LINES, {{{0.5f, 3.5f}}, {{7.5f, 3.5f}}});
  const auto t0 = std::chrono::steady_clock::now();
  o = run_ok(h);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  EXPECT_EQ(covered(o), 7 * 8);  // the 2048-wide line covers every row of columns 0..6
}

// 10^6 vertices in one LINE_STRIP and one POINTS primitive: the reference finishes in seconds.
// A hang detector's limit: about 10 s in a release build; the asan preset (Debug, ASan+UBSan) took
// 144 s on a loaded 2-core machine, so sanitized builds get 600 s.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kMillionVertexSeconds = 600.0;
#else
constexpr double kMillionVertexSeconds = 60.0;
#endif

TEST(Hostile, MillionVertexPrimitives) {
  for (gl::Enum mode : {gl::POINTS, gl::LINE_STRIP}) {
    Scene s = ortho_scene(32, 32);
    s.calls.push_back(op(Op::Begin, {mode}));
    for (int i = 0; i < 1000000; ++i)
      s.calls.push_back(op(Op::Vertex, {}, {float(i % 31) + 0.5f, float(i % 29) + 0.5f}));
    s.calls.push_back(op(Op::End));
    const auto t0 = std::chrono::steady_clock::now();
    const Outputs o = run_ok(s, Tier::Float);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(sec, kMillionVertexSeconds) << "mode " << mode;  // a hang detector, not a benchmark
    EXPECT_EQ(o.primitives.size(), mode == gl::POINTS ? 1000000u : 999999u);
  }
}

// §2.11.2 and §6.2's implementation-dependent values: the modelview stack holds at most 32 matrices
// (MAX_MODELVIEW_STACK_DEPTH, the minimum 32; the projection stack 2), and the initial matrix counts. §2.5: an
// erroneous command is ignored and only sets the error. Hand count: 40 pushes from depth 1 give 31 successes (depth 32)
// and 9 STACK_OVERFLOW; 40 pops give 31 successes and 9 STACK_UNDERFLOW; on the projection stack 3 pushes give 1
// success and 2 STACK_OVERFLOW, 3 pops 1 success and 2 STACK_UNDERFLOW. (The first version of this test expected 8
// overflows, which would leave 33 matrices on a 32-deep stack.)
TEST(Hostile, DeepAndUnbalancedPushPop) {
  Scene s = ortho_scene(8, 8);
  s.calls.push_back(op(Op::MatrixMode, {gl::MODELVIEW}));
  for (int i = 0; i < 40; ++i) s.calls.push_back(op(Op::PushMatrix));
  for (int i = 0; i < 40; ++i) s.calls.push_back(op(Op::PopMatrix));
  s.calls.push_back(op(Op::MatrixMode, {gl::PROJECTION}));
  for (int i = 0; i < 3; ++i) s.calls.push_back(op(Op::PushMatrix));
  for (int i = 0; i < 3; ++i) s.calls.push_back(op(Op::PopMatrix));
  const Outputs o = run_ok(s);
  std::vector<std::uint32_t> want(9, gl::STACK_OVERFLOW);
  want.insert(want.end(), 9, gl::STACK_UNDERFLOW);
  want.insert(want.end(), 2, gl::STACK_OVERFLOW);
  want.insert(want.end(), 2, gl::STACK_UNDERFLOW);
  EXPECT_EQ(o.glErrors, want);
}

// The parsed form: outside @robustness an overflow is a UserError; inside, the calls reach the machine.
TEST(Hostile, PushPopParsed) {
  std::string text = "@size 8 8\n";
  for (int i = 0; i < 33; ++i) text += "PushMatrix\n";
  EXPECT_THROW(parse_case_text(text, "hostile/push.case"), UserError);
  const Scene s = parse_case_text("@robustness\n" + text + "PopMatrix\nPopMatrix\n", "hostile/push.case");
  const Outputs o = run_ok(s);
  ASSERT_EQ(o.glErrors.size(), 2u);  // pushes 32 and 33 overflow (depth 32, §2.11.2 Table 6.6)
  EXPECT_EQ(o.glErrors[0], gl::STACK_OVERFLOW);
}

// Empty Begin/End of every mode: no primitive, no fragment, no error (§2.6.1: incomplete primitives
// are ignored).
TEST(Hostile, EmptyBeginEnd) {
  Scene s = ortho_scene(8, 8);
  for (gl::Enum m : {gl::POINTS, gl::LINES, gl::LINE_STRIP, gl::LINE_LOOP, gl::TRIANGLES, gl::TRIANGLE_STRIP,
                     gl::TRIANGLE_FAN, gl::QUADS, gl::QUAD_STRIP, gl::POLYGON})
    add_prim(s, m, {});
  const Outputs o = run_ok(s);
  EXPECT_TRUE(o.primitives.empty());
  EXPECT_TRUE(o.glErrors.empty());
  EXPECT_EQ(covered(o), 0);
}

// A few hostile scenes through a real OSMesa worker: a defined status within the timeout. (Was disabled:
// it expected 8 STACK_OVERFLOW where §2.11.2 gives 9, as in DeepAndUnbalancedPushPop; llvmpipe agrees.)
TEST(Hostile, WorkerGivesDefinedStatus) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  const BackendSpec osmesa{"osmesa", "llvmpipe", ""};
  std::vector<Scene> scenes;
  Scene big = ortho_scene(16, 16);
  big.calls.push_back(op(Op::PointSize, {}, {1e6f}));
  big.calls.push_back(op(Op::LineWidth, {}, {1e6f}));
  add_prim(big, gl::POINTS, {{{8, 8}}});
  add_prim(big, gl::LINES, {{{1, 1}}, {{15, 9}}});
  scenes.push_back(big);
  Scene huge = ortho_scene(16, 16);
  add_prim(huge, gl::TRIANGLES, {{{-1e38f, -1e38f}}, {{1e38f, -1e38f}}, {{0, 1e38f}}});
  add_prim(huge, gl::TRIANGLES, {{{kNaN, 0}}, {{kInf, 1}}, {{0, -kInf}}});
  scenes.push_back(huge);
  Scene stack = ortho_scene(8, 8);
  for (int i = 0; i < 40; ++i) stack.calls.push_back(op(Op::PushMatrix));
  for (int i = 0; i < 45; ++i) stack.calls.push_back(op(Op::PopMatrix));
  add_prim(stack, gl::TRIANGLES, {});
  scenes.push_back(stack);
  for (size_t k = 0; k < scenes.size(); ++k) {
    scenes[k].name = "hostile/worker" + std::to_string(k);
    const auto t0 = std::chrono::steady_clock::now();
    const WorkerResult r = run_in_worker(scenes[k], osmesa, 30);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 35.0);
    EXPECT_TRUE(r.status == WorkerStatus::Ok || r.status == WorkerStatus::Crash || r.status == WorkerStatus::Timeout ||
                r.status == WorkerStatus::BadOutput || r.status == WorkerStatus::Unsupported);
    // GL reports the same errors as the reference. Hand count (§2.11.2, depth 32 with the initial matrix):
    // 40 pushes -> 31 successes + 9 STACK_OVERFLOW; 45 pops -> 31 successes + 14 STACK_UNDERFLOW.
    if (k == 2 && r.status == WorkerStatus::Ok) {
      std::vector<std::uint32_t> want(9, gl::STACK_OVERFLOW);
      want.insert(want.end(), 14, gl::STACK_UNDERFLOW);
      EXPECT_EQ(r.out.glErrors, want);
    }
  }
}

// A worker that writes half its answer: that case is BAD-OUTPUT, the other two are judged as usual, and
// results.json, junit.xml and report.html are complete (the runner survives a hostile worker).
// (Was disabled: it looked for `"verdict": "` in results.json, which is compact since 7257b86.)
// Runs three cases through OSMesa with `hook` on clip/point_left_plane only: that case gets
// `verdict`, the other two are judged, and results.json, junit.xml and report.html are complete.
void expect_hooked_case_alone_fails(const std::string& hook, const std::string& verdict) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("ffconform_hostile_" + std::to_string(::getpid()) + "_" + hook);
  const std::string src = FF_SOURCE_DIR;
  const std::string cmd = "FFCONFORM_WORKER_HOOK=" + hook + " FFCONFORM_WORKER_HOOK_CASE=clip/point_left_plane " +
                          std::string(FF_BINARY_DIR) + "/tools/ffconform run --quiet --backend osmesa -j 1 --out " +
                          out.string() + " " + src + "/cases/clip/line_in_to_out.case " + src +
                          "/cases/clip/point_left_plane.case " + src +
                          "/cases/clip/line_near_clip.case > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, 0);  // a BAD-OUTPUT or CRASH result makes the run fail
  for (const char* f : {"results.json", "junit.xml", "report.html"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "results.json");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string json = buf.str();
  // Three results; the hooked one has `verdict`, the others are judged (PASS here). results.json is
  // compact (one case per line, no blank after ':' since 7257b86): match the key with either spacing.
  const auto value_after = [&](const std::string& key, size_t from, size_t& at) {
    for (const std::string& k : {"\"" + key + "\":\"", "\"" + key + "\": \""}) {
      at = json.find(k, from);
      if (at != std::string::npos) {
        at += k.size();
        return json.substr(at, json.find('"', at) - at);
      }
    }
    at = std::string::npos;
    return std::string();
  };
  std::vector<std::string> verdicts;
  for (size_t from = 0, at = 0;; from = at) {
    std::string verdict = value_after("verdict", from, at);
    if (at == std::string::npos) break;
    verdicts.push_back(verdict);
  }
  ASSERT_EQ(verdicts.size(), 3u) << json.substr(0, 2000);
  size_t hooked = 0;  // the hooked case's entry (results are sorted by case name, not given order)
  while (value_after("case", hooked, hooked) != "clip/point_left_plane") ASSERT_NE(hooked, std::string::npos);
  int bad = 0;
  for (const auto& v : verdicts) bad += v == verdict;
  EXPECT_EQ(bad, 1);
  EXPECT_EQ(std::count(verdicts.begin(), verdicts.end(), "PASS"), 2);
  size_t v = 0;
  EXPECT_EQ(value_after("verdict", hooked, v), verdict);
  fs::remove_all(out);
}

TEST(Hostile, TruncatingWorkerGivesBadOutputAndACompleteRun) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  expect_hooked_case_alone_fails("truncate", "BAD-OUTPUT");
}

// The "a worker killed mid-write": half its answer is on the pipe when SIGKILL comes.
TEST(Hostile, WorkerKilledMidWriteGivesCrashAndACompleteRun) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  expect_hooked_case_alone_fails("kill-mid-write", "CRASH");
}

// The files the fuzzer kept for one target (fuzz/regressions/TARGET/), as (name, bytes).
std::vector<std::pair<std::string, std::string>> fuzz_regressions(const char* target) {
  const std::filesystem::path dir = std::filesystem::path(FF_SOURCE_DIR) / "fuzz" / "regressions" / target;
  std::vector<std::pair<std::string, std::string>> out;
  if (!std::filesystem::is_directory(dir)) return out;  // no input has ever been kept for it
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream buf;
    buf << in.rdbuf();
    out.emplace_back(e.path().string(), buf.str());
  }
  return out;
}

// Every case text the parser fuzzer kept parses to a UserError or runs through the reference.
TEST(Hostile, FuzzRegressionsReplayParser) {
  int n = 0;
  for (const auto& [name, text] : fuzz_regressions("parser")) {
    SCOPED_TRACE(name);
    ++n;
    try {
      const Scene s = parse_case_text(text, "fuzz/input.case");
      if (s.width <= 256 && s.height <= 256) run_reference(s, RefOptions{});
    } catch (const UserError&) {
      // a diagnosed mistake: the parser's defined verdict
    }
  }
  RecordProperty("replayed", n);
}

// Every deviation list the fuzzer kept parses or is a DeviationFileError, never anything else.
TEST(Hostile, FuzzRegressionsReplayDeviations) {
  int n = 0;
  for (const auto& [name, text] : fuzz_regressions("deviations")) {
    SCOPED_TRACE(name);
    ++n;
    try {
      (void)parse_deviations(text, "fuzz/deviations.txt");
    } catch (const DeviationFileError&) {
    }
  }
  RecordProperty("replayed", n);
}

// Every results file the fuzzer kept reads as results or is an InputFileError, and what reads writes
// back to itself.
TEST(Hostile, FuzzRegressionsReplayResults) {
  int n = 0;
  for (const auto& [name, text] : fuzz_regressions("results")) {
    SCOPED_TRACE(name);
    ++n;
    try {
      const RunResults r = results_from_json(text, "fuzz/results.json");
      const std::string once = results_to_json(r);
      EXPECT_EQ(results_to_json(results_from_json(once, "fuzz/round-trip.json")), once);
    } catch (const InputFileError&) {
    }
  }
  RecordProperty("replayed", n);
}

}  // namespace
}  // namespace ff
