// The real-GL side end to end: a hand-built scene through run_in_worker on each backend.
// Expected values are hand-calculated from the GL 2.1 rules named next to them.
#include "harness/case/testing.h"
#include "harness/play/gl/gl_context.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "harness/worker/worker.h"

#ifdef FFCONFORM_WITH_GL
namespace ff {
namespace {

// Ortho 0..64 on a 64x64 viewport maps object x,y straight to window x,y (§2.11.1 with §2.12:
// x_w = (x_ndc + 1) * 32, x_ndc = x / 32 - 1, exact in binary32); z = 0 maps to z_w = 0.5.
// Coordinates sit off pixel centres and off diamond edges so no rasteriser tie rule matters.
Scene tiny_scene() {
  Scene s;
  s.name = "gl_context_test/tiny";
  s.width = s.height = 64;
  s.calls = {
      op(Op::MatrixMode, {gl::PROJECTION}),
      op(Op::LoadIdentity),
      op(Op::Ortho, {}, {0, 64, 0, 64, -1, 1}),
      op(Op::MatrixMode, {gl::MODELVIEW}),
      op(Op::LoadIdentity),
      op(Op::Begin, {gl::POINTS}),
      op(Op::Color, {}, {1, 0, 0, 1}),
      op(Op::Vertex, {}, {10.25f, 20.75f}),
      op(Op::End),
      op(Op::Begin, {gl::LINES}),
      op(Op::Color, {}, {0, 1, 0}),
      op(Op::Vertex, {}, {4.25f, 40.3f}),
      op(Op::Vertex, {}, {30.25f, 40.3f}),
      op(Op::End),
      op(Op::Begin, {gl::TRIANGLES}),
      op(Op::Color, {}, {0, 0, 1}),
      op(Op::Vertex, {}, {40, 4}),
      op(Op::Vertex, {}, {60, 4}),
      op(Op::Vertex, {}, {50, 24}),
      op(Op::End),
  };
  return s;
}

std::string info_of(const Outputs& o, const std::string& key) {
  for (const auto& [k, v] : o.info)
    if (k == key) return v;
  return "<missing>";
}

void print_info(const std::string& label, const WorkerResult& r) {
  std::cout << "[" << label << "] " << to_string(r.status) << " in " << r.seconds * 1e3
            << " ms; GL_RENDERER=" << info_of(r.out, "GL_RENDERER") << "; GL_VERSION=" << info_of(r.out, "GL_VERSION")
            << "; GL_SUBPIXEL_BITS=" << info_of(r.out, "GL_SUBPIXEL_BITS")
            << "; RGBA bits=" << info_of(r.out, "GL_RED_BITS") << "/" << info_of(r.out, "GL_GREEN_BITS") << "/"
            << info_of(r.out, "GL_BLUE_BITS") << "/" << info_of(r.out, "GL_ALPHA_BITS") << "\n";
  if (r.status != WorkerStatus::Ok) std::cout << "  message: " << r.message << "\n  stderr: " << r.stderrTail << "\n";
}

void expect_vertex(const OutVertex& v, double x, double y, const double (&rgba)[4]) {
  // Window x,y exact in binary32 for this scene (see tiny_scene); allow 1e-4 px for the feedback
  // path's Y flip on window-system buffers (Mesa computes Height - y, one rounding).
  EXPECT_NEAR(v.x, x, 1e-4);
  EXPECT_NEAR(v.y, y, 1e-4);
  EXPECT_NEAR(v.z, 0.5, 1e-6);  // §2.11.1: z_w = (f - n)/2 * z_ndc + (n + f)/2 with z_ndc = 0
  EXPECT_DOUBLE_EQ(v.w, 1.0);   // orthographic: clip w = object w = 1
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(v.color[i], rgba[i]) << "channel " << i;
}

void expect_pixel(const Image& img, int x, int y, const float (&rgba)[4]) {
  ASSERT_TRUE(x >= 0 && y >= 0 && x < img.width && y < img.height);
  const float* p = img.at(x, y);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(p[i], rgba[i]) << "pixel " << x << "," << y << " channel " << i;
}

// The checks every backend must pass on tiny_scene().
void check_tiny(const WorkerResult& r) {
  ASSERT_EQ(r.status, WorkerStatus::Ok) << r.message << "\n" << r.stderrTail;
  const Outputs& o = r.out;
  ASSERT_EQ(o.primitives.size(), 3u);
  EXPECT_EQ(o.primitives[0].kind, PrimKind::Point);
  EXPECT_EQ(o.primitives[0].drawIndex, 0);
  ASSERT_EQ(o.primitives[0].v.size(), 1u);
  expect_vertex(o.primitives[0].v[0], 10.25, 20.75, {1, 0, 0, 1});
  // §5.3: LINE_RESET_TOKEN marks a segment at which the stipple counter is reset, which §3.4.2 does
  // before every independent segment of LINES, so either token is legal for this segment.
  const PrimKind lk = o.primitives[1].kind;
  EXPECT_TRUE(lk == PrimKind::Line || lk == PrimKind::LineReset);
  EXPECT_EQ(o.primitives[1].drawIndex, 1);
  ASSERT_EQ(o.primitives[1].v.size(), 2u);
  expect_vertex(o.primitives[1].v[0], 4.25, 40.3f, {0, 1, 0, 1});  // Color 0 1 0 -> alpha 1 (§2.7)
  expect_vertex(o.primitives[1].v[1], 30.25, 40.3f, {0, 1, 0, 1});
  EXPECT_EQ(o.primitives[2].kind, PrimKind::Polygon);
  EXPECT_EQ(o.primitives[2].drawIndex, 2);
  ASSERT_EQ(o.primitives[2].v.size(), 3u);
  expect_vertex(o.primitives[2].v[0], 40, 4, {0, 0, 1, 1});
  expect_vertex(o.primitives[2].v[1], 60, 4, {0, 0, 1, 1});
  expect_vertex(o.primitives[2].v[2], 50, 24, {0, 0, 1, 1});
  EXPECT_TRUE(o.glErrors.empty());

  ASSERT_EQ(o.image.width, 64);
  ASSERT_EQ(o.image.height, 64);
  expect_pixel(o.image, 10, 20, {1, 0, 0, 1});       // §3.3: a size-1 point lights (floor x, floor y)
  expect_pixel(o.image, 10, 63 - 20, {0, 0, 0, 0});  // the mirrored row is background: row 0 is the bottom
  expect_pixel(o.image, 17, 40, {0, 1, 0, 1});       // interior of the x-major line, row floor(40.3)
  expect_pixel(o.image, 17, 63 - 40, {0, 0, 0, 0});
  expect_pixel(o.image, 50, 10, {0, 0, 1, 1});  // inside the triangle (centre 50.5,10.5)
  expect_pixel(o.image, 50, 63 - 10, {0, 0, 0, 0});
  expect_pixel(o.image, 0, 63, {0, 0, 0, 0});  // cleared to (0,0,0,0)
  EXPECT_NE(info_of(o, "GL_RENDERER"), "<missing>");
}

int differing_pixels(const Image& a, const Image& b) {
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 4; ++c)
        if (a.at(x, y)[c] != b.at(x, y)[c]) {
          ++n;
          break;
        }
  return n;
}

TEST(GLContext, OSMesaLlvmpipeTinyScene) {
  const WorkerResult r = run_in_worker(tiny_scene(), parse_backend("osmesa"), 30);
  print_info("osmesa-llvmpipe", r);
  check_tiny(r);
  EXPECT_EQ(info_of(r.out, "osmesa.y_up"), "1");
  EXPECT_EQ(info_of(r.out, "env.GALLIUM_DRIVER"), "llvmpipe");
}

TEST(GLContext, EglLlvmpipeTinyScene) {
  const WorkerResult r = run_in_worker(tiny_scene(), parse_backend("egl"), 30);
  print_info("egl-llvmpipe", r);
  check_tiny(r);
  EXPECT_EQ(info_of(r.out, "GL_RED_BITS"), "32");  // the RGBA32F renderbuffer
  EXPECT_EQ(info_of(r.out, "env.EGL_PLATFORM"), "surfaceless");
}

TEST(GLContext, OSMesaAndEglAgreeOnTinyScene) {
  const WorkerResult a = run_in_worker(tiny_scene(), parse_backend("osmesa"), 30);
  const WorkerResult b = run_in_worker(tiny_scene(), parse_backend("egl"), 30);
  ASSERT_EQ(a.status, WorkerStatus::Ok) << a.message;
  ASSERT_EQ(b.status, WorkerStatus::Ok) << b.message;
  ASSERT_EQ(a.out.primitives.size(), b.out.primitives.size());
  for (std::size_t i = 0; i < a.out.primitives.size(); ++i) {
    ASSERT_EQ(a.out.primitives[i].v.size(), b.out.primitives[i].v.size());
    for (std::size_t k = 0; k < a.out.primitives[i].v.size(); ++k) {
      EXPECT_NEAR(a.out.primitives[i].v[k].x, b.out.primitives[i].v[k].x, 1e-4);
      EXPECT_NEAR(a.out.primitives[i].v[k].y, b.out.primitives[i].v[k].y, 1e-4);
    }
  }
  // No sample of this scene sits on an edge, so the two buffers' different tie rules
  // (Mesa's bottom-edge rule for window-system buffers) cannot apply: every pixel must agree.
  EXPECT_EQ(differing_pixels(a.out.image, b.out.image), 0);
}

// softpipe crashes in some modes on Debian 12: the suite only needs a defined status and to go on.
TEST(GLContext, EglSoftpipeGivesDefinedStatus) {
  const WorkerResult r = run_in_worker(tiny_scene(), parse_backend("egl:softpipe"), 30);
  print_info("egl-softpipe", r);
  if (r.status == WorkerStatus::Ok) {
    check_tiny(r);
    EXPECT_EQ(info_of(r.out, "env.GALLIUM_DRIVER"), "softpipe");
  } else {
    EXPECT_TRUE(r.status == WorkerStatus::Crash || r.status == WorkerStatus::Unsupported ||
                r.status == WorkerStatus::Timeout)
        << to_string(r.status) << ": " << r.message;
    EXPECT_FALSE(r.message.empty());
  }
  check_tiny(run_in_worker(tiny_scene(), parse_backend("osmesa"), 30));  // the parent goes on
}

// Measured on Debian 12 (Mesa 22.3.6, LLVM 15): with LIGHTING and LIGHT0 on, softpipe's feedback pass
// dies with SIGSEGV inside LLVM's SROA pass while the draw module JITs the vertex program; with
// DRAW_USE_LLVM=0 the draw module interprets it instead and the scene runs. The suite must report
// the first as a Crash and go on, and the second must give the hand-calculated point.
TEST(GLContext, EglSoftpipeLitSceneCrashesOrRunsAndDrawUseLlvm0Runs) {
  Scene s = tiny_scene();
  s.calls.resize(9);  // projection + the point only
  s.calls.insert(s.calls.begin() + 5, {op(Op::Enable, {gl::LIGHTING}), op(Op::Enable, {gl::LIGHT0})});
  const WorkerResult lit = run_in_worker(s, parse_backend("egl:softpipe"), 30);
  std::cout << "[egl-softpipe lit] " << to_string(lit.status) << ": " << lit.message << "\n";
  EXPECT_TRUE(lit.status == WorkerStatus::Ok || lit.status == WorkerStatus::Crash) << lit.message;
  setenv("DRAW_USE_LLVM", "0", 1);
  const WorkerResult interp = run_in_worker(s, parse_backend("egl:softpipe"), 30);
  unsetenv("DRAW_USE_LLVM");
  ASSERT_EQ(interp.status, WorkerStatus::Ok) << interp.message << "\n" << interp.stderrTail;
  ASSERT_EQ(interp.out.primitives.size(), 1u);
  EXPECT_NEAR(interp.out.primitives[0].v[0].x, 10.25, 1e-4);
  EXPECT_EQ(info_of(interp.out, "env.DRAW_USE_LLVM"), "0");
  // §2.14.1 with every other value at its default (Table 2.11/2.12): scene colour = emission 0 +
  // light-model ambient 0.2 * material ambient 0.2 = 0.04; LIGHT0 ambient 0, diffuse 1 times material
  // diffuse 0.8 times n.L = 1 (n = (0,0,1), L = (0,0,1)); specular material 0. Red = 0.84; alpha =
  // material diffuse alpha = 1.
  EXPECT_NEAR(interp.out.primitives[0].v[0].color[0], 0.84, 1e-6);
  EXPECT_NEAR(interp.out.primitives[0].v[0].color[3], 1.0, 1e-6);
}

TEST(GLContext, OSMesaSoftpipeGivesDefinedStatus) {
  const WorkerResult r = run_in_worker(tiny_scene(), parse_backend("osmesa:softpipe"), 30);
  print_info("osmesa-softpipe", r);
  if (r.status == WorkerStatus::Ok)
    check_tiny(r);
  else
    EXPECT_FALSE(r.message.empty());
}

TEST(GLContext, RecordsGlErrorsInCallOrder) {
  Scene s = tiny_scene();
  s.calls.push_back(op(Op::PopMatrix));                                    // §2.11.2: empty stack -> STACK_UNDERFLOW
  s.calls.push_back(op(Op::Material, {gl::FRONT, gl::SHININESS}, {200}));  // > 128 -> INVALID_VALUE
  const WorkerResult r = run_in_worker(s, parse_backend("osmesa"), 30);
  ASSERT_EQ(r.status, WorkerStatus::Ok) << r.message;
  ASSERT_EQ(r.out.glErrors.size(), 2u);
  EXPECT_EQ(r.out.glErrors[0], gl::STACK_UNDERFLOW);
  EXPECT_EQ(r.out.glErrors[1], gl::INVALID_VALUE);
  EXPECT_NE(info_of(r.out, "glError.0").find("call 20"), std::string::npos) << info_of(r.out, "glError.0");
}

TEST(GLContext, BlendFuncIsForwarded) {
  // Point (10.25,20.75) drawn twice into pixel (10,20): first (0.25,0.5,0.75,1) unblended, then
  // (0.5,0.25,0.125,0.25) with BLEND and SRC_ALPHA, ONE_MINUS_SRC_ALPHA (§4.1.8, FUNC_ADD), As = 0.25:
  // r 0.125+0.1875, g 0.0625+0.375, b 0.03125+0.5625, a 0.0625+0.75 (hand calc, exact in binary).
  Scene s = tiny_scene();
  s.calls.resize(5);  // projection and modelview only
  auto point = [&](std::vector<float> rgba) {
    s.calls.push_back(op(Op::Begin, {gl::POINTS}));
    s.calls.push_back(op(Op::Color, {}, std::move(rgba)));
    s.calls.push_back(op(Op::Vertex, {}, {10.25f, 20.75f}));
    s.calls.push_back(op(Op::End));
  };
  point({0.25f, 0.5f, 0.75f, 1});
  s.calls.push_back(op(Op::Enable, {gl::BLEND}));
  s.calls.push_back(op(Op::BlendFunc, {gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA}));
  point({0.5f, 0.25f, 0.125f, 0.25f});
  for (const char* backend : {"osmesa", "egl"}) {
    const WorkerResult r = run_in_worker(s, parse_backend(backend), 30);
    ASSERT_EQ(r.status, WorkerStatus::Ok) << backend << ": " << r.message;
    EXPECT_TRUE(r.out.glErrors.empty()) << backend;
    expect_pixel(r.out.image, 10, 20, {0.3125f, 0.4375f, 0.59375f, 0.8125f});
  }
}

TEST(GLContext, FeedbackOverflowGrowsTheBuffer) {
  // 70000 points x 13 floats (token + 12) > the first buffer (4096 + 8 per call): grow and replay.
  Scene s = tiny_scene();
  s.calls.resize(5);
  s.calls.push_back(op(Op::Begin, {gl::POINTS}));
  for (int i = 0; i < 70000; ++i)
    s.calls.push_back(op(Op::Vertex, {}, {0.5f + float(i % 64), 0.5f + float(i / 64 % 64)}));
  s.calls.push_back(op(Op::End));
  const WorkerResult r = run_in_worker(s, parse_backend("osmesa"), 60);
  ASSERT_EQ(r.status, WorkerStatus::Ok) << r.message;
  EXPECT_EQ(r.out.primitives.size(), 70000u);
}

TEST(ParseFeedback, TokensByHand) {
  // PASS_THROUGH 4, POINT v, POLYGON 3 v v v, LINE_RESET v v, with v = (1,2,3,4, .1,.2,.3,.4, s,t,r,q).
  std::vector<float> b = {float(gl::PASS_THROUGH_TOKEN), 4, float(gl::POINT_TOKEN)};
  auto vert = [&] {
    for (float f : {1.f, 2.f, 3.f, 4.f, .1f, .2f, .3f, .4f, 9.f, 9.f, 9.f, 9.f}) b.push_back(f);
  };
  vert();
  b.push_back(float(gl::POLYGON_TOKEN));
  b.push_back(3);
  vert();
  vert();
  vert();
  b.push_back(float(gl::LINE_RESET_TOKEN));
  vert();
  vert();
  const auto p = parse_feedback(b.data(), b.size());
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].kind, PrimKind::Point);
  EXPECT_EQ(p[0].drawIndex, 4);
  EXPECT_EQ(p[1].kind, PrimKind::Polygon);
  EXPECT_EQ(p[1].v.size(), 3u);
  EXPECT_EQ(p[2].kind, PrimKind::LineReset);
  EXPECT_DOUBLE_EQ(p[2].v[1].w, 4);
  EXPECT_DOUBLE_EQ(p[2].v[1].color[3], .4f);
  EXPECT_DOUBLE_EQ(p[2].v[1].secondary[0], 0);  // not fed back
  b.pop_back();
  EXPECT_THROW(parse_feedback(b.data(), b.size()), std::runtime_error);  // cut short
  const float junk[] = {12345.f};
  EXPECT_THROW(parse_feedback(junk, 1), std::runtime_error);
}

TEST(LookAt, RotationByHand) {
  // Eye (0,0,5) looking at the origin with up +y: f = (0,0,-1), s = f x up = (1,0,0), u = (0,1,0);
  // rows s, u, -f give the identity rotation.
  auto m = look_at_rotation({0, 0, 5, 0, 0, 0, 0, 1, 0});
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_FLOAT_EQ(m[c * 4 + r], c == r ? 1.f : 0.f) << c << "," << r;
  // Eye on +x looking at the origin, up +z: f = (-1,0,0), s = f x z = (0,1,0), u = s x f = (0,0,1).
  m = look_at_rotation({3, 0, 0, 0, 0, 0, 0, 0, 2});
  EXPECT_FLOAT_EQ(m[1 * 4 + 0], 1);  // row 0 (s) = (0,1,0)
  EXPECT_FLOAT_EQ(m[2 * 4 + 1], 1);  // row 1 (u) = (0,0,1)
  EXPECT_FLOAT_EQ(m[0 * 4 + 2], 1);  // row 2 (-f) = (1,0,0)
}

}  // namespace
}  // namespace ff
#else
TEST(GLContext, NeedsGL) { GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF"; }
#endif
