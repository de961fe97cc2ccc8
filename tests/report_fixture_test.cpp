// A small run with every kind of result the report must show (PASS, FAIL, KNOWN-DEVIATION, CRASH,
// TIMEOUT), built through the real comparators and image writers, written as a run directory:
// results.json, images/*.png, cases/**/*.case, report.html. tests/report_browser_test.sh runs this
// with FF_REPORT_FIXTURE_DIR set and opens the report in Chromium; without the variable it writes
// to a temporary folder and checks the files. The data is synthetic (the images are drawn here,
// not by a rasterizer) and the page's title says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "harness/judge/compare.h"
#include "harness/judge/image_stats.h"
#include "harness/report/report.h"
#include "harness/report/results.h"

namespace ff {
namespace {

namespace fs = std::filesystem;

Image blank(int w, int h) { return Image{w, h, std::vector<float>(static_cast<size_t>(w) * h * 4, 0.0f)}; }

void put(Image& im, int x, int y, float r, float g, float b) {
  float* p = im.at(x, y);
  p[0] = r, p[1] = g, p[2] = b, p[3] = 1;
}

OutVertex vertex(double x, double y, double r, double g, double b) {
  OutVertex v;
  v.x = x, v.y = y, v.z = 0.5;
  v.color[0] = r, v.color[1] = g, v.color[2] = b, v.color[3] = 1;
  return v;
}

// A line drawn as one pixel per column from x0 to x1, colour interpolated red -> blue; the
// endpoint pixels are MAY, the others MUST (the shape of a diamond-exit set, drawn by hand).
Outputs line_reference(int w, int h, int x0, int x1, double y0, double slope) {
  Outputs o;
  o.image = blank(w, h);
  o.coverage.assign(static_cast<size_t>(w) * h, Coverage::MustNot);
  for (int x = x0; x <= x1; ++x) {
    const int y = static_cast<int>(std::floor(y0 + slope * (x - x0) + 0.5));
    const float t = static_cast<float>(x - x0) / static_cast<float>(x1 - x0);
    put(o.image, x, y, 1 - t, 0.25f, t);
    o.coverage[static_cast<size_t>(y) * w + x] = (x == x0 || x == x1) ? Coverage::May : Coverage::Must;
  }
  o.primitives.push_back(
      {PrimKind::Line,
       {vertex(x0 + 0.5, y0 + 0.5, 1, 0.25, 0), vertex(x1 + 0.5, y0 + slope * (x1 - x0) + 0.5, 0, 0.25, 1)},
       0});
  return o;
}

// GL's side of the failing line: pixel (15, .) missing, pixel (22, .) one row too high, the last
// quarter 3/255 too red, and the end vertex 0.19 px off in x.
Outputs line_actual(const Outputs& ref, int x0, int x1, double y0, double slope) {
  Outputs a;
  a.image = ref.image;
  auto row = [&](int x) { return static_cast<int>(std::floor(y0 + slope * (x - x0) + 0.5)); };
  const float zero[4] = {0, 0, 0, 0};
  for (int x = x1 - (x1 - x0) / 4; x <= x1; ++x) a.image.at(x, row(x))[0] += 3.0f / 255;
  std::copy(zero, zero + 4, a.image.at(15, row(15)));
  std::copy(a.image.at(22, row(22)), a.image.at(22, row(22)) + 4, a.image.at(22, row(22) + 1));
  std::copy(zero, zero + 4, a.image.at(22, row(22)));
  a.primitives = ref.primitives;
  a.primitives[0].v[1].x += 0.19;
  a.primitives[0].v[1].color[0] += 2.0 / 255;
  return a;
}

// A single lit point: the reference lights it white; `lit` = false is GL leaving it black.
Outputs point_outputs(int w, int h, int px, int py, bool lit) {
  Outputs o;
  o.image = blank(w, h);
  const float c = lit ? 1.0f : 0.0f;
  put(o.image, px, py, c, c, c);
  o.coverage.assign(static_cast<size_t>(w) * h, Coverage::MustNot);
  o.coverage[static_cast<size_t>(py) * w + px] = Coverage::Must;
  o.primitives.push_back({PrimKind::Point, {vertex(px + 0.5, py + 0.5, c, c, c)}, 0});
  return o;
}

CompareBounds bounds() {
  return {1.0 / 255, 1.0 / 16, 1e-6, 1.5 / 255,
          "colour: 1/2 LSB conversion + 2e-7 lighting; position: 1/16 px (SUBPIXEL_BITS 4)"};
}

void compare(const Outputs& ref, const Outputs& act, CaseResult& c) {
  const float clear[4] = {0, 0, 0, 0};
  compare_vertices(ref, act, c.bounds, c.cmp);
  compare_coverage(ref, act.image, clear, c.cmp);
  compare_pixel_colors(ref, act.image, clear, c.bounds, c.cmp);
  const ImageStats s = image_stats(ref.image, act.image, c.bounds.pixelColor);
  c.cmp.maxError = s.maxError, c.cmp.meanError = s.meanError, c.cmp.rmsError = s.rmsError, c.cmp.psnr = s.psnr;
  c.cmp.maxX = s.maxX, c.cmp.maxY = s.maxY, c.cmp.failingPixels = s.failingPixels;
  c.cmp.haveImageStats = true;
  c.cmp.diff = abs_diff(ref.image, act.image);
}

struct Fixture {
  fs::path dir;
  RunResults run;

  void case_file(const std::string& rel, const std::string& text) {
    fs::create_directories((dir / rel).parent_path());
    std::ofstream(dir / rel) << text;
  }

  // Images written under dir/images, their paths recorded relative to dir.
  void images(const Outputs& ref, const Outputs& act, const std::string& stem, CaseResult& c) {
    write_case_images(ref, act, (dir / "images").string(), stem, c);
    for (std::string* p : {&c.refImagePath, &c.actualImagePath, &c.diffImagePath, &c.maskImagePath})
      if (!p->empty()) *p = fs::relative(*p, dir).string();
  }

  CaseResult base(const std::string& name, const std::string& backend, const std::string& title,
                  std::vector<std::string> tags) {
    CaseResult c;
    c.caseName = name, c.backend = backend, c.title = title, c.tags = std::move(tags);
    c.file = "cases/" + name + ".case";
    c.bounds = bounds();
    c.seconds = 0.05;
    c.info = backend == "osmesa"
                 ? std::map<std::string, std::string>{{"GL_RENDERER", "llvmpipe (LLVM 15.0.6, 256 bits)"},
                                                      {"GL_VERSION", "2.1 Mesa 22.3.6"},
                                                      {"GL_SUBPIXEL_BITS", "8"}}
                 : std::map<std::string, std::string>{{"GL_RENDERER", "llvmpipe (LLVM 15.0.6, 256 bits)"},
                                                      {"GL_VERSION", "4.5 (Compatibility Profile) Mesa 22.3.6"},
                                                      {"GL_SUBPIXEL_BITS", "8"}};
    return c;
  }

  void failing_line() {
    case_file("cases/raster/line_diamond_exit.case",
              "# A shallow line: GL 2.1 §3.4.1 diamond-exit rule, one fragment per column.\n"
              "@title   shallow line, diamond exit\n@tags    raster line\n@size    32 32\n"
              "MatrixMode PROJECTION\nOrtho 0 32 0 32 -1 1\nMatrixMode MODELVIEW\nBegin LINES\n"
              "  Color 1 0.25 0\n  Vertex 3.5 4.5 0\n  Color 0 0.25 1\n  Vertex 28.5 20.75 0\nEnd\n"
              "@expect vertices\n@expect coverage\n@expect colors\n");
    CaseResult c = base("raster/line_diamond_exit", "osmesa", "shallow line, diamond exit", {"raster", "line"});
    const Outputs ref = line_reference(32, 32, 3, 28, 4.0, 0.65);
    const Outputs act = line_actual(ref, 3, 28, 4.0, 0.65);
    compare(ref, act, c);
    c.verdict = Verdict::Fail;
    c.message = "coverage: 1 extra, 2 missing; colour: 5 covered pixels 3/255 too red; end vertex 0.19 px off in x";
    images(ref, act, "raster_line_diamond_exit.osmesa", c);
    run.cases.push_back(c);
  }

  void known_deviation() {
    case_file("cases/lighting/spot_cone_edge_90.case",
              "# Spot light with its 90° cone edge exactly through a vertex: GL lights it (PV·s >= cos 90°, 0^0 = 1).\n"
              "@title   spot cone edge at 90 degrees\n@tags    lighting spot edge\n@size    16 16\n"
              "MatrixMode PROJECTION\nOrtho -1 1 -1 1 -10 10\nMatrixMode MODELVIEW\nEnable LIGHTING\nEnable LIGHT0\n"
              "LightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nLight LIGHT0 POSITION 0 0 0 1\n"
              "Light LIGHT0 SPOT_DIRECTION 1 0 0\nLight LIGHT0 SPOT_CUTOFF 90\nLight LIGHT0 AMBIENT 1 1 1 1\n"
              "Material FRONT AMBIENT 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 0 0.5 0\nEnd\n"
              "@expect vertices\n@expect image fuzzy maxDifference=0-1 totalPixels=0-0\n");
    CaseResult c =
        base("lighting/spot_cone_edge_90", "osmesa", "spot cone edge at 90 degrees", {"lighting", "spot", "edge"});
    const Outputs ref = point_outputs(16, 16, 8, 12, true), act = point_outputs(16, 16, 8, 12, false);
    compare(ref, act, c);
    c.verdict = Verdict::KnownDeviation;
    c.message = "vertex colour 0 where the spec lights it: 1 (strict spot test)";
    c.deviation = Deviation{"lighting/spot_cone_edge_90", "2.14.1",
                            "llvmpipe tests the spot cone strictly (s > cos c; the spec says >=), and on the cone "
                            "edge computes pow(0, 0) = 0 where the spec defines 0^0 = 1",
                            3};
    images(ref, act, "lighting_spot_cone_edge_90.osmesa", c);
    run.cases.push_back(c);
  }

  void crash() {
    case_file("cases/clip/huge_w_line.case",
              "# A line with clip w near FLT_MAX: clipping must not divide by zero or hang (§2.12).\n"
              "@title   line with huge clip w\n@tags    clip robustness\n@size    32 32\n"
              "Begin LINES\n  Vertex4 1 1 0 0x1.fffffep+127\n  Vertex4 -1 -1 0 1\nEnd\n@expect nocrash\n");
    CaseResult c = base("clip/huge_w_line", "egl", "line with huge clip w", {"clip", "robustness"});
    c.verdict = Verdict::Crash;
    c.signal = 11;
    c.message = "worker died with signal 11 (SIGSEGV) after 0.21 s";
    c.stderrTail =
        "worker: case clip/huge_w_line backend egl (GALLIUM_DRIVER=llvmpipe)\n"
        "worker: eglInitialize ok, EGL_MESA_platform_surfaceless\n"
        "worker: draw 0: Begin LINES, 2 vertices\n"
        "worker: fatal signal 11 (Segmentation fault) at 0x0000000000000018";
    run.cases.push_back(c);
  }

  void timeout() {
    case_file("cases/extreme/denormal_attenuation.case",
              "# Attenuation with subnormal coefficients (§2.14.1; §2.1.1: must not hang).\n"
              "@title   subnormal attenuation\n@tags    lighting robustness\n@size    16 16\n"
              "Enable LIGHTING\nEnable LIGHT0\nLight LIGHT0 POSITION 0 0 1 1\n"
              "Light LIGHT0 QUADRATIC_ATTENUATION 0x1p-149\nBegin POINTS\n  Vertex 0 0 0\nEnd\n@expect nocrash\n");
    CaseResult c = base("extreme/denormal_attenuation", "egl", "subnormal attenuation", {"lighting", "robustness"});
    c.verdict = Verdict::Timeout;
    c.message = "no answer from the worker within 10 s";
    c.stderrTail = "worker: case extreme/denormal_attenuation backend egl\nworker: draw 0: Begin POINTS, 1 vertex";
    c.seconds = 10.0;
    run.cases.push_back(c);
  }

  void passing(const std::string& name, const std::string& backend, const std::string& title,
               std::vector<std::string> tags, bool deleteDiff) {
    case_file("cases/" + name + ".case",
              "@title   " + title + "\nBegin POINTS\n  Vertex 0 0 0\nEnd\n@expect vertices\n");
    CaseResult c = base(name, backend, title, std::move(tags));
    const Outputs ref = point_outputs(16, 16, 5, 9, true);
    compare(ref, ref, c);
    c.verdict = Verdict::Pass;
    std::string stem = name + "." + backend;
    std::replace(stem.begin(), stem.end(), '/', '_');
    images(ref, ref, stem, c);
    if (deleteDiff) fs::remove(dir / c.diffImagePath);  // the report must say "image missing"
    run.cases.push_back(c);
  }

  void build() {
    run.command = "ffconform run cases --backend osmesa,egl (fixture data)";
    run.seconds = 12.5;
    run.environment = {{"GALLIUM_DRIVER", "llvmpipe"},
                       {"LP_NUM_THREADS", "1"},
                       {"MESA_VERSION", "22.3.6"},
                       {"LLVM_VERSION", "15.0.6"},
                       {"host", "x86_64, 2 cores, Debian 12"},
                       {"ffconform", "0.1 (fixture)"}};
    passing("lighting/diffuse_basic", "osmesa", "diffuse, one directional light", {"lighting", "diffuse"}, false);
    passing("lighting/diffuse_basic", "egl", "diffuse, one directional light", {"lighting", "diffuse"}, true);
    passing("clip/near_plane_points", "osmesa", "points on the near plane", {"clip", "point"}, false);
    failing_line();
    known_deviation();
    crash();
    timeout();
  }
};

fs::path output_dir() {
  if (const char* d = std::getenv("FF_REPORT_FIXTURE_DIR"); d && *d) return d;
  return fs::temp_directory_path() /
         ("ff_report_fixture_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
}

TEST(ReportFixture, WritesRunDirectoryWithReport) {
  Fixture f{output_dir(), {}};
  fs::create_directories(f.dir);
  f.build();
  write_results_json(f.run, (f.dir / "results.json").string());
  // The page is made from results.json read back, as `ffconform report` would.
  const RunResults back = read_results_json((f.dir / "results.json").string());
  ReportOptions opt;
  opt.title = "ffconform report — example run (fixture data)";
  write_report_html(back, (f.dir / "report.html").string(), opt);

  ASSERT_EQ(back.cases.size(), 7u);
  EXPECT_TRUE(fs::exists(f.dir / "report.html"));
  // Hand count of the failing line's construction: pixel 15 removed (missing), pixel 22 moved up
  // a row (one missing, one extra).
  const CaseResult& line = back.cases[3];
  ASSERT_EQ(line.caseName, "raster/line_diamond_exit");
  EXPECT_EQ(line.cmp.coverage.failures, 3);
  EXPECT_FALSE(line.cmp.vertices.pass);  // 0.19 px > 1/16 px
  for (const std::string& p : {line.refImagePath, line.actualImagePath, line.diffImagePath, line.maskImagePath})
    EXPECT_TRUE(fs::exists(f.dir / p)) << p;
  EXPECT_FALSE(fs::exists(f.dir / back.cases[1].diffImagePath));  // deleted on purpose
}

}  // namespace
}  // namespace ff
