// Goldens: exact round trip (hex floats, EXR float images), staleness detection, malformed files,
// and freshness of the committed golden tree. Expected values are the inputs themselves (a round
// trip must reproduce them bit for bit) or hand-made edits (a changed case text must be stale).
#include "harness/golden/golden.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "harness/case/parser.h"

namespace ff {
namespace {
namespace fs = std::filesystem;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const Outputs& a, const Outputs& b) {
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (size_t i = 0; i < a.primitives.size(); ++i) {
    const auto &p = a.primitives[i], &q = b.primitives[i];
    EXPECT_EQ(p.kind, q.kind);
    EXPECT_EQ(p.drawIndex, q.drawIndex);
    ASSERT_EQ(p.v.size(), q.v.size());
    for (size_t j = 0; j < p.v.size(); ++j) {
      const double* u[] = {&p.v[j].x, &p.v[j].y, &p.v[j].z, &p.v[j].w};
      const double* w[] = {&q.v[j].x, &q.v[j].y, &q.v[j].z, &q.v[j].w};
      for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(*u[k], *w[k])) << *u[k] << " vs " << *w[k];
      for (int k = 0; k < 4; ++k) {
        EXPECT_TRUE(same_bits(p.v[j].color[k], q.v[j].color[k]));
        EXPECT_TRUE(same_bits(p.v[j].secondary[k], q.v[j].secondary[k]));
      }
    }
  }
  EXPECT_EQ(a.coverage, b.coverage);
  EXPECT_EQ(a.writers, b.writers);
  EXPECT_EQ(a.glErrors, b.glErrors);
  ASSERT_EQ(a.rasterPos.size(), b.rasterPos.size());
  for (size_t i = 0; i < a.rasterPos.size(); ++i) {
    const RasterPosRecord &p = a.rasterPos[i], &q = b.rasterPos[i];
    EXPECT_EQ(p.valid, q.valid);
    for (int k = 0; k < 4; ++k)
      EXPECT_TRUE(same_bits(p.pos[k], q.pos[k]) && same_bits(p.color[k], q.color[k]) &&
                  same_bits(p.secondary[k], q.secondary[k]));
    EXPECT_TRUE(same_bits(p.distance, q.distance) && same_bits(p.zDistance, q.zDistance) &&
                same_bits(p.wBound, q.wBound) && same_bits(p.distanceBound, q.distanceBound));
  }
  ASSERT_EQ(a.image.width, b.image.width);
  ASSERT_EQ(a.image.height, b.image.height);
  ASSERT_EQ(a.image.rgba.size(), b.image.rgba.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.image.rgba.size(); ++i) differing += !same_bits(a.image.rgba[i], b.image.rgba[i]);
  EXPECT_EQ(differing, 0u);
}

// Awkward doubles: subnormal, -0, 0.1 (inexact in binary), the extremes, infinities.
Outputs awkward_outputs(int w, int h, bool denseImage) {
  Outputs o;
  const double vals[] = {0.1,
                         -0.0,
                         std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::max(),
                         -std::numeric_limits<double>::min(),
                         1.0 / 3.0,
                         INFINITY,
                         -INFINITY,
                         1.0,
                         0.0,
                         255.5,
                         -1e-300};
  for (int p = 0; p < 3; ++p) {
    OutPrimitive prim;
    prim.kind = PrimKind(p);
    prim.drawIndex = p * 7;
    for (int k = 0; k <= p; ++k) {
      OutVertex v;
      v.x = vals[(p + k) % 12];
      v.y = vals[(p + k + 1) % 12];
      v.z = vals[(p + k + 2) % 12];
      v.w = vals[(p + k + 3) % 12];
      for (int c = 0; c < 4; ++c) {
        v.color[c] = vals[(c + k + 4) % 12];
        v.secondary[c] = vals[(c + k + 8) % 12];
      }
      prim.v.push_back(v);
    }
    o.primitives.push_back(prim);
  }
  o.glErrors = {0x0500, 0x0503};
  RasterPosRecord rp;
  rp.valid = false;
  rp.pos[0] = 1.0 / 3, rp.color[3] = -0.0, rp.distance = 1e300, rp.distanceBound = 0x1p-30;
  o.rasterPos = {rp, RasterPosRecord{}};
  o.image.width = w;
  o.image.height = h;
  o.image.rgba.assign(size_t(w) * h * 4, 0.0f);
  o.coverage.assign(size_t(w) * h, Coverage::MustNot);
  o.writers.assign(size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!denseImage && (x + 3 * y) % 17) continue;
      float* px = o.image.at(x, y);
      px[0] = float(x) / float(w) + 1e-7f;
      px[1] = 1.0f / float(y + 3);
      px[2] = std::nextafter(1.0f, 0.0f);
      px[3] = 1;
      o.coverage[size_t(y) * w + x] =
          (x + y) % 3 ? ((x + y) % 3 == 1 ? Coverage::Must : Coverage::Near) : Coverage::May;
      o.writers[size_t(y) * w + x] = std::uint8_t(1 + (x * 7 + y) % 255);
    }
  return o;
}

fs::path temp_root(const std::string& tag) {
  fs::path p = fs::temp_directory_path() / ("ffconform_golden_test_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p / "cases" / "demo");
  return p;
}

const char* kCase =
    "@title golden demo\n@size 24 16\nMatrixMode PROJECTION\nOrtho -1 1 -1 1 -1 1\nMatrixMode MODELVIEW\n"
    "Enable LIGHTING\nEnable LIGHT0\nBegin LINES\nNormal 0 0 1\nVertex -0.9 -0.3\nVertex 0.8 0.6\nEnd\n"
    "@expect vertices\n";

TEST(Golden, TextRoundTripIsBitExact) {
  Golden g;
  g.caseName = "demo/awkward";
  g.out = awkward_outputs(9, 5, false);
  g.bounds.color = 0.1;
  g.bounds.position = std::ldexp(1.0, -8) + 1e-9;
  g.bounds.depth = 3e-7;
  g.bounds.gradient = 1.0 / 7.0;
  g.bounds.derivation = "hand-made";
  g.refVersion = "7";
  g.inputHash = "fnv1a64:0123456789abcdef";
  g.tier = "mpfr";
  std::string imageRecord;
  // Hex records for every non-zero pixel, written by hand with %a as the writer does.
  size_t n = 0;
  std::string body;
  for (int y = 0; y < g.out.image.height; ++y)
    for (int x = 0; x < g.out.image.width; ++x) {
      const float* p = g.out.image.at(x, y);
      if (p[3] == 0) continue;
      ++n;
      char b[200];
      std::snprintf(b, sizeof b, "%d %d %a %a %a %a\n", x, y, double(p[0]), double(p[1]), double(p[2]), double(p[3]));
      body += b;
    }
  imageRecord = "image hex " + std::to_string(n) + "\n" + body;
  const std::string text = golden_text(g, imageRecord);
  Golden back = parse_golden_text(text, "mem");
  expect_identical(g.out, back.out);
  EXPECT_TRUE(same_bits(back.bounds.position, g.bounds.position));
  EXPECT_TRUE(same_bits(back.bounds.gradient, g.bounds.gradient));
  EXPECT_EQ(back.bounds.derivation, "hand-made");
  EXPECT_EQ(back.caseName, g.caseName);
  EXPECT_EQ(back.refVersion, "7");
  EXPECT_EQ(back.inputHash, g.inputHash);
  EXPECT_EQ(golden_text(back, imageRecord), text);  // and the text is canonical
}

TEST(Golden, WriteLoadRoundTripIsBitExactForSparseAndDenseImages) {
  const fs::path root = temp_root("rt");
  for (bool dense : {false, true}) {
    SCOPED_TRACE(dense ? "dense (EXR)" : "sparse (hex)");
    Scene s = parse_case_text(kCase, (root / "cases" / "demo" / (dense ? "dense.case" : "sparse.case")).string());
    RefRun run;
    run.out = awkward_outputs(24, 16, dense);
    run.bounds.color = 0.25;
    run.bounds.derivation = "x";
    write_golden(root.string(), s, run);
    const fs::path exr = root / "golden" / "cases" / "demo" / (dense ? "dense.exr" : "sparse.exr");
    EXPECT_EQ(fs::exists(exr), dense);
    auto g = load_golden(root.string(), s);
    ASSERT_TRUE(g.has_value());
    expect_identical(run.out, g->out);
    EXPECT_EQ(g->tier, "mpfr");
    EXPECT_FALSE(golden_is_stale(*g, s));
  }
  fs::remove_all(root);
}

// Re-blessing an unchanged case must not churn the repository: the same outputs give the same
// bytes, EXR included (OpenImageIO would stamp a DateTime into the header unless told not to).
TEST(Golden, RewritingTheSameOutputsGivesTheSameBytes) {
  const fs::path root = temp_root("bytes");
  Scene s = parse_case_text(kCase, (root / "cases" / "demo" / "dense.case").string());
  RefRun run;
  run.out = awkward_outputs(24, 16, true);
  const fs::path dir = root / "golden" / "cases" / "demo";
  auto bytes = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  write_golden(root.string(), s, run);
  const std::string text1 = bytes(dir / "dense.golden"), exr1 = bytes(dir / "dense.exr");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a second later: a timestamp would differ
  write_golden(root.string(), s, run);
  EXPECT_FALSE(exr1.empty());
  EXPECT_EQ(bytes(dir / "dense.golden"), text1);
  EXPECT_TRUE(bytes(dir / "dense.exr") == exr1) << "EXR bytes differ between two writes of the same image";
  fs::remove_all(root);
}

TEST(Golden, AbsentGoldenIsNullopt) {
  const fs::path root = temp_root("absent");
  Scene s = parse_case_text(kCase, (root / "cases" / "demo" / "none.case").string());
  EXPECT_FALSE(load_golden(root.string(), s).has_value());
  fs::remove_all(root);
}

TEST(Golden, EditedCaseTextMakesTheGoldenStale) {
  // Bless a real case in a temp copy (double tier: fast), then edit its text: the golden is stale.
  const fs::path root = temp_root("stale");
  const fs::path casePath = root / "cases" / "demo" / "lit_line.case";
  std::ofstream(casePath) << kCase;
  Scene s = parse_case_file(casePath.string());
  RefOptions opt;
  opt.tier = Tier::Double;
  write_golden(root.string(), s, run_reference(s, opt), Tier::Double);
  auto g = load_golden(root.string(), s);
  ASSERT_TRUE(g.has_value());
  EXPECT_FALSE(golden_is_stale(*g, s)) << golden_staleness(*g, s);
  EXPECT_EQ(g->tier, "double");
  EXPECT_EQ(g->out.primitives.size(), 1u);  // one line, wholly inside (hand check)
  // A one-character edit (a vertex moved) in the temp copy.
  std::string edited = kCase;
  edited.replace(edited.find("0.8 0.6"), 7, "0.8 0.7");
  std::ofstream(casePath, std::ios::trunc) << edited;
  Scene s2 = parse_case_file(casePath.string());
  EXPECT_TRUE(golden_is_stale(*g, s2));
  EXPECT_NE(golden_staleness(*g, s2).find("case text or its generated calls changed"), std::string::npos);
  // Same text, different generated calls (what a changed @mesh generator or a compiler that rounds
  // differently would give): stale too, so an oracle is never paired with another input.
  Scene s3 = s;
  s3.calls.back().v.push_back(0.5f);
  ASSERT_EQ(s3.text, s.text);
  EXPECT_TRUE(golden_is_stale(*g, s3));
  // A reference-version change alone is stale too.
  Golden old = *g;
  old.refVersion = "0";
  EXPECT_TRUE(golden_is_stale(old, s));
  EXPECT_NE(golden_staleness(old, s).find("reference version"), std::string::npos);
  fs::remove_all(root);
}

TEST(Golden, MalformedGoldenNamesFileAndLine) {
  Golden g;
  g.caseName = "demo/x";
  g.out = awkward_outputs(4, 4, false);
  g.refVersion = "1";
  g.inputHash = "fnv1a64:0";
  g.tier = "mpfr";
  std::string text = golden_text(g, "image none\n");
  std::string bad = text;
  bad.replace(bad.find("\nv ") + 3, 1, "zz");  // corrupt the first vertex's x
  try {
    parse_golden_text(bad, "demo/x.golden");
    FAIL() << "accepted a corrupt number";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("demo/x.golden:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_golden_text(text.substr(0, text.size() / 2), "half"), std::runtime_error);
}

// Issue 15 item 10: a golden is read as a regular file of bounded size with strict syntax; each
// refusal names the file (and the line, for syntax). Before, a FIFO hung the run, /dev/zero grew
// the process without bound, a folder read as an empty file, and the edits below were accepted.
std::string load_error(const fs::path& root, const Scene& s) {
  try {
    load_golden(root.string(), s);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<accepted>";
}

TEST(Golden, OnlyARegularFileOfBoundedSizeIsRead) {
  const fs::path root = temp_root("kinds");
  Scene s = parse_case_text(kCase, (root / "cases" / "demo" / "k.case").string());
  const fs::path g = golden_path(root.string(), s);
  fs::create_directories(g.parent_path());
  fs::create_symlink("/dev/zero", g);
  EXPECT_NE(load_error(root, s).find("not a regular file (a character device)"), std::string::npos);
  fs::remove(g);
  ASSERT_EQ(mkfifo(g.c_str(), 0600), 0);
  EXPECT_NE(load_error(root, s).find("not a regular file (a FIFO)"), std::string::npos);
  fs::remove(g);
  fs::create_directory(g);
  EXPECT_NE(load_error(root, s).find("not a regular file (a directory)"), std::string::npos);
  fs::remove(g);
  fs::create_symlink("nowhere.golden", g);
  EXPECT_NE(load_error(root, s).find("cannot open"), std::string::npos);  // dangling: not "absent"
  fs::remove(g);
  { std::ofstream(g) << "ffconform-golden 2\n"; }
  fs::resize_file(g, kMaxGoldenBytes + 1);  // sparse: refused by its size before any byte is read
  EXPECT_NE(load_error(root, s).find("over the limit of " + std::to_string(kMaxGoldenBytes)), std::string::npos);
  fs::remove_all(root);
}

TEST(Golden, StrictSyntaxNamesTheLine) {
  const fs::path root = temp_root("strict");
  Scene s = parse_case_text(kCase, (root / "cases" / "demo" / "lit_line.case").string());
  RefOptions opt;
  opt.tier = Tier::Double;
  write_golden(root.string(), s, run_reference(s, opt), Tier::Double);
  const fs::path g = golden_path(root.string(), s);
  std::string good;
  {
    std::ifstream f(g, std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(f), {});
  }
  ASSERT_EQ(load_error(root, s), "<accepted>");
  auto edited = [&](const std::string& text) {
    std::ofstream(g, std::ios::binary | std::ios::trunc) << text;
    return load_error(root, s);
  };
  auto crlf = good;
  for (std::size_t at = 0; (at = crlf.find('\n', at)) != std::string::npos; at += 2) crlf.insert(at, "\r");
  EXPECT_NE(edited(crlf).find(":1: carriage return"), std::string::npos) << edited(crlf);
  EXPECT_NE(edited("\xEF\xBB\xBF" + good).find(":1: byte-order mark"), std::string::npos);
  std::string nul = good;
  nul.insert(nul.find("\ncase") + 1, std::string(1, '\0'));
  EXPECT_NE(edited(nul).find(":2: NUL byte"), std::string::npos) << edited(nul);
  std::string indented = good;
  indented.insert(indented.find("\ncase") + 1, " ");
  EXPECT_NE(edited(indented).find(":2: expected 'case'"), std::string::npos) << edited(indented);
  EXPECT_NE(edited(good + "p 0 0 0\n").find("text after 'end'"), std::string::npos);
  std::string other = good;
  other.replace(other.find("case demo/lit_line"), 18, "case demo/lit_lin2");
  EXPECT_NE(edited(other).find(":2: golden of case 'demo/lit_lin2', not 'demo/lit_line'"), std::string::npos)
      << edited(other);
  std::string exr = good;
  exr.replace(exr.find("\nimage "), exr.find('\n', exr.find("\nimage ") + 1) - exr.find("\nimage "),
              "\nimage exr ../../../../etc/passwd");
  EXPECT_NE(edited(exr).find("not this golden's own 'lit_line.exr'"), std::string::npos) << edited(exr);
  fs::remove_all(root);
}

TEST(Golden, CommittedGoldensAreFresh) {
  // A golden whose case text or reference version changed must be re-blessed (`ffconform bless`).
  const fs::path cases = fs::path(FF_SOURCE_DIR) / "cases";
  if (!fs::exists(fs::path(FF_SOURCE_DIR) / "golden" / "cases")) GTEST_SKIP() << "no golden tree yet";
  std::vector<std::string> stale;
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(cases)) {
    if (!e.is_regular_file() || e.path().extension() != ".case") continue;
    Scene s = parse_case_file(e.path().string());
    auto g = load_golden(FF_SOURCE_DIR, s);
    if (!g) continue;
    ++checked;
    if (golden_is_stale(*g, s)) stale.push_back(s.name + ": " + golden_staleness(*g, s));
  }
  std::string all;
  for (const auto& l : stale) all += "  " + l + "\n";
  EXPECT_TRUE(stale.empty()) << stale.size() << " stale goldens of " << checked
                             << "; run `ffconform bless --stale-only`:\n"
                             << all;
}

}  // namespace
}  // namespace ff
