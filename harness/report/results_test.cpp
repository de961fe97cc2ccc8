// results.json round trip, junit.xml well-formedness, image files and atomic writes. Expected
// values are the inputs written here, read back (round trip) or counted by hand.
#include "harness/report/results.h"

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "harness/base/atomic_file.h"
#include "harness/report/json_input.h"

namespace ff {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("ff_results_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::vector<std::string> entries() const {
    std::vector<std::string> v;
    for (auto& e : fs::directory_iterator(path)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

CaseResult failing_case() {
  CaseResult c;
  c.caseName = "lighting/spot_edge";
  c.file = "cases/lighting/spot_edge.case";
  c.backend = "osmesa";
  c.title = "spot cone edge at 90 degrees";
  c.tags = {"lighting", "spot"};
  c.verdict = Verdict::Fail;
  c.bounds = CompareBounds{1.0 / 64, 0.5, 1.0 / 1024, 2.0 / 256, "colour: 3 ulp x 12 ops + 1/2 LSB"};
  c.cmp.vertices = LayerResult{true, false, "1 of 7 values out", -0.125, 1};
  c.cmp.image = LayerResult{true, true, "max difference 0", 0, 0};
  c.cmp.rows = {VertexRow{0, 0, "x", 10, 10.625, 0.625, 0.5, -0.125, false},
                VertexRow{0, 0, "r", 0.1, kNaN, kNaN, 1.0 / 64, -kInf, false},
                VertexRow{0, 0, "g", 0.1 + 0.2, 0.30000000000000004, 0, 1.0 / 64, 1.0 / 64, true}};
  c.cmp.maxError = 3, c.cmp.meanError = 0.1875, c.cmp.rmsError = 0.75, c.cmp.psnr = kInf;
  c.cmp.maxX = 1, c.cmp.maxY = 0, c.cmp.failingPixels = 1, c.cmp.nanPixels = 0, c.cmp.haveImageStats = true;
  c.cmp.notes = {"feedback has no secondary colour"};
  c.message = "vertices: 1 of 7 values out";
  c.stderrTail = "warning: <&> \"quoted\" 'x'\n\x01 bell\xff bad byte";
  c.deviation = Deviation{"lighting/spot_edge", "2.14.1", "Mesa uses '>' at the cone", 7};
  c.seconds = 0.25;
  c.info = {{"GL_RENDERER", "llvmpipe (LLVM 15.0.6, 256 bits)"}, {"GL_SUBPIXEL_BITS", "8"}};
  c.refImagePath = "out/spot_edge.ref.png";
  c.actualImagePath = "out/spot_edge.actual.png";
  c.diffImagePath = "out/spot_edge.diff.png";
  c.maskImagePath = "out/spot_edge.mask.png";
  c.diffScale = 3;
  c.extraImages["Phong (not GL)"] = "out/spot_edge.variant.png";
  return c;
}

RunResults sample_run() {
  RunResults r;
  r.command = "ffconform run cases --backend osmesa";
  r.environment = {{"GALLIUM_DRIVER", "llvmpipe"}, {"MESA_VERSION", "22.3.6"}};
  r.seconds = 1.5;
  r.cases.push_back(failing_case());
  CaseResult crash;
  crash.caseName = "extreme/huge_w";
  crash.backend = "egl";
  crash.verdict = Verdict::Crash;
  crash.signal = 11;
  crash.message = "worker killed by SIGSEGV";
  r.cases.push_back(crash);
  CaseResult skip;
  skip.caseName = "seed";  // no folder
  skip.backend = "egl";
  skip.verdict = Verdict::Unsupported;
  skip.message = "needs GL_ARB_imaging";
  r.cases.push_back(skip);
  CaseResult pass;
  pass.caseName = "clip/a/b";
  pass.backend = "osmesa";
  pass.verdict = Verdict::Pass;
  r.cases.push_back(pass);
  return r;
}

bool same_double(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(ResultsJson, RoundTripsEveryField) {
  TempDir d;
  RunResults r = sample_run();
  const std::string path = (d.path / "results.json").string();
  write_results_json(r, path);
  RunResults back = read_results_json(path);
  ASSERT_EQ(back.cases.size(), 4u);
  EXPECT_EQ(back.command, r.command);
  EXPECT_EQ(back.environment, r.environment);
  EXPECT_EQ(back.seconds, 1.5);
  const CaseResult &a = r.cases[0], &b = back.cases[0];
  EXPECT_EQ(b.caseName, a.caseName);
  EXPECT_EQ(b.file, a.file);
  EXPECT_EQ(b.title, a.title);
  EXPECT_EQ(b.tags, a.tags);
  EXPECT_EQ(b.verdict, Verdict::Fail);
  EXPECT_EQ(b.bounds.color, 1.0 / 64);
  EXPECT_EQ(b.bounds.derivation, a.bounds.derivation);
  EXPECT_EQ(b.cmp.vertices.worstMargin, -0.125);
  EXPECT_EQ(b.cmp.coverage.worstMargin, kInf);  // default, written as "inf"
  EXPECT_FALSE(b.cmp.coverage.ran);
  EXPECT_EQ(b.cmp.psnr, kInf);
  EXPECT_EQ(b.cmp.meanError, 0.1875);
  EXPECT_EQ(b.cmp.failingPixels, 1);
  ASSERT_EQ(b.cmp.rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const VertexRow &x = a.cmp.rows[i], &y = b.cmp.rows[i];
    EXPECT_EQ(y.field, x.field);
    EXPECT_TRUE(same_double(y.ref, x.ref) && same_double(y.actual, x.actual) && same_double(y.diff, x.diff) &&
                same_double(y.margin, x.margin) && y.bound == x.bound && y.pass == x.pass)
        << "row " << i;
  }
  EXPECT_EQ(b.cmp.rows[2].ref, 0.1 + 0.2);  // shortest round-trip text keeps every bit
  EXPECT_EQ(b.cmp.notes, a.cmp.notes);
  EXPECT_EQ(b.message, a.message);
  ASSERT_TRUE(b.deviation);
  EXPECT_EQ(b.deviation->section, "2.14.1");
  EXPECT_EQ(b.deviation->line, 7);
  EXPECT_EQ(b.info, a.info);
  EXPECT_EQ(b.maskImagePath, a.maskImagePath);
  EXPECT_EQ(b.diffScale, 3);
  EXPECT_EQ(b.extraImages, a.extraImages);
  EXPECT_EQ(back.cases[1].signal, 11);
  EXPECT_EQ(back.cases[1].verdict, Verdict::Crash);
  EXPECT_FALSE(back.cases[1].deviation);
  // Invalid UTF-8 in stderr is replaced on writing; from then on the text is stable.
  EXPECT_NE(b.stderrTail.find("bell"), std::string::npos);
  EXPECT_EQ(results_to_json(back), results_to_json(read_results_json(path)));
}

// Removes the value of every "seconds" key (up to the next ',' or newline).
std::string strip_seconds(std::string s) {
  const std::string key = "\"seconds\":";
  for (size_t p = s.find(key); p != std::string::npos; p = s.find(key, p + key.size())) {
    size_t e = s.find_first_of(",\n", p + key.size());
    s.erase(p + key.size(), e - p - key.size());
  }
  return s;
}

// Stripping every "seconds" field leaves runs that differ only in timing byte-identical.
TEST(ResultsJson, DeterministicApartFromSeconds) {
  RunResults a = sample_run(), b = sample_run();
  b.seconds = 9;
  b.cases[0].seconds = 7;
  EXPECT_EQ(results_to_json(a), results_to_json(sample_run()));
  EXPECT_NE(results_to_json(a), results_to_json(b));
  EXPECT_EQ(strip_seconds(results_to_json(a)), strip_seconds(results_to_json(b)));
}

TEST(ResultsJson, CountsPerVerdict) {
  const std::string j = results_to_json(sample_run());
  EXPECT_NE(j.find("\"FAIL\":1"), std::string::npos) << j.substr(0, 400);
  EXPECT_NE(j.find("\"CRASH\":1"), std::string::npos);
  EXPECT_EQ(std::count(j.begin(), j.end(), '\n'), 6);  // "{cases:[", 4 case lines, "],...}"
}

TEST(ResultsJson, BadInputIsAnErrorNamingThePath) {
  TempDir d;
  const std::string path = (d.path / "bad.json").string();
  write_file_atomic(path, "{ \"cases\": [ ");
  try {
    read_results_json(path);
    ADD_FAILURE();
  } catch (const InputFileError& e) {  // an input error: the CLI's exit status 2
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
  EXPECT_THROW(results_from_json(R"({"cases":[{"case":"a","backend":"b","verdict":"MAYBE"}]})"), InputFileError);
  EXPECT_THROW(results_from_json(R"({"cases":[{"case":"a","backend":"b","verdict":"PASS","seconds":[]}]})"),
               InputFileError);
  EXPECT_THROW(results_from_json(R"([1,2])"), InputFileError);
  EXPECT_THROW(results_from_json(R"({"cases":[7]})"), InputFileError);
  EXPECT_THROW(read_results_json((d.path / "missing.json").string()), InputFileError);
  EXPECT_THROW(read_results_json(d.path.string()), InputFileError);  // a directory
}

TEST(ResultsJson, EmptyRunRoundTrips) {
  RunResults e;
  e.command = "x";
  RunResults back = results_from_json(results_to_json(e));
  EXPECT_TRUE(back.cases.empty());
  EXPECT_EQ(back.command, "x");
}

TEST(ResultsJson, MergeOrdersByCaseThenBackend) {
  RunResults s1, s2;
  CaseResult c;
  c.caseName = "b", c.backend = "osmesa", s1.cases.push_back(c);
  c.caseName = "a", c.backend = "osmesa", s1.cases.push_back(c);
  c.caseName = "a", c.backend = "egl", s2.cases.push_back(c);
  s1.seconds = 2, s2.seconds = 3;
  RunResults m = merge_results({s1, s2});
  ASSERT_EQ(m.cases.size(), 3u);
  EXPECT_EQ(m.cases[0].caseName + m.cases[0].backend, "aegl");
  EXPECT_EQ(m.cases[1].caseName + m.cases[1].backend, "aosmesa");
  EXPECT_EQ(m.cases[2].caseName, "b");
  EXPECT_EQ(m.seconds, 3);
}

// ---- a small strict XML reader (elements, attributes, the five entities, numeric refs) ------

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;  // unescaped character data directly inside
  std::vector<XmlElement> children;
};

class XmlReader {
 public:
  explicit XmlReader(const std::string& s) : s_(s) {}
  XmlElement document() {
    if (s_.rfind("<?xml", 0) == 0) p_ = s_.find("?>") + 2;
    skip_ws();
    XmlElement root = element();
    skip_ws();
    if (p_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error("XML offset " + std::to_string(p_) + ": " + why);
  }
  void skip_ws() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  std::string name() {
    size_t b = p_;
    while (p_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '-' || s_[p_] == '_' ||
                              s_[p_] == ':' || s_[p_] == '.'))
      ++p_;
    if (b == p_) fail("expected a name");
    return s_.substr(b, p_ - b);
  }
  void expect(char c) {
    if (p_ >= s_.size() || s_[p_] != c) fail(std::string("expected '") + c + "'");
    ++p_;
  }
  std::string entity() {
    size_t e = s_.find(';', p_);
    if (e == std::string::npos) fail("unterminated entity");
    std::string n = s_.substr(p_ + 1, e - p_ - 1);
    p_ = e + 1;
    static const std::map<std::string, std::string> kNamed{
        {"amp", "&"}, {"lt", "<"}, {"gt", ">"}, {"quot", "\""}, {"apos", "'"}};
    if (auto it = kNamed.find(n); it != kNamed.end()) return it->second;
    if (n.size() > 1 && n[0] == '#' && std::all_of(n.begin() + 1, n.end(), ::isdigit))
      return std::string(1, static_cast<char>(std::stoi(n.substr(1))));
    fail("unknown entity &" + n + ";");
  }
  std::string chars_until(char stop) {
    std::string o;
    while (p_ < s_.size() && s_[p_] != stop) {
      if (s_[p_] == '<') fail("raw '<' in character data");
      if (s_[p_] == '&') {
        o += entity();
        continue;
      }
      const unsigned char c = static_cast<unsigned char>(s_[p_]);
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') fail("control character");
      o += s_[p_++];
    }
    return o;
  }
  XmlElement element() {
    expect('<');
    XmlElement e;
    e.name = name();
    for (;;) {
      skip_ws();
      if (p_ < s_.size() && s_[p_] == '/') {
        ++p_, expect('>');
        return e;
      }
      if (p_ < s_.size() && s_[p_] == '>') break;
      std::string a = name();
      expect('='), expect('"');
      std::string v = chars_until('"');
      expect('"');
      if (!e.attrs.emplace(a, v).second) fail("duplicate attribute " + a);
    }
    expect('>');
    for (;;) {
      e.text += chars_until('<');
      if (s_.compare(p_, 2, "</") == 0) {
        p_ += 2;
        if (name() != e.name) fail("mismatched end tag for " + e.name);
        skip_ws(), expect('>');
        return e;
      }
      e.children.push_back(element());
    }
  }
  const std::string& s_;
  size_t p_ = 0;
};

std::vector<const XmlElement*> find_all(const XmlElement& e, const std::string& name) {
  std::vector<const XmlElement*> out;
  if (e.name == name) out.push_back(&e);
  for (const XmlElement& c : e.children)
    for (const XmlElement* f : find_all(c, name)) out.push_back(f);
  return out;
}

const XmlElement* child(const XmlElement& e, const std::string& name) {
  for (const XmlElement& c : e.children)
    if (c.name == name) return &c;
  return nullptr;
}

std::string property(const XmlElement& testcase, const std::string& name) {
  for (const XmlElement* p : find_all(testcase, "property"))
    if (p->attrs.at("name") == name) return p->attrs.at("value");
  return "<none>";
}

// The checker can fail: it rejects what is not well-formed.
TEST(JunitXml, ReaderRejectsMalformedXml) {
  for (const char* bad : {"<a><b></a>", "<a x=\"<\"/>", "<a>&foo;</a>", "<a>x & y</a>", "<a/><b/>", "<a x='1'/>",
                          "<a>\x01</a>", "<a x=\"1\" x=\"2\"/>"})
    EXPECT_THROW(XmlReader(bad).document(), std::runtime_error) << bad;
  EXPECT_EQ(XmlReader("<a x=\"&lt;\"><b/>t&amp;</a>").document().text, "t&");
}

TEST(JunitXml, WellFormedOneSuitePerBackend) {
  TempDir d;
  const std::string path = (d.path / "junit.xml").string();
  RunResults r = sample_run();
  for (std::string* p :
       {&r.cases[0].refImagePath, &r.cases[0].actualImagePath, &r.cases[0].diffImagePath, &r.cases[0].maskImagePath})
    *p = (d.path / *p).string();  // absolute, as with an absolute --out
  write_junit_xml(r, path);
  XmlElement root = XmlReader(slurp(path)).document();
  EXPECT_EQ(root.name, "testsuites");
  ASSERT_EQ(find_all(root, "testcase").size(), 4u);
  // Hand count of sample_run(): one FAIL, one CRASH, one UNSUPPORTED, one PASS.
  EXPECT_EQ(root.attrs.at("tests"), "4");
  EXPECT_EQ(root.attrs.at("failures"), "1");
  EXPECT_EQ(root.attrs.at("errors"), "1");
  EXPECT_EQ(root.attrs.at("skipped"), "1");
  // One suite per backend, in name order: egl (CRASH, UNSUPPORTED), osmesa (FAIL, PASS).
  auto suites = find_all(root, "testsuite");
  ASSERT_EQ(suites.size(), 2u);
  EXPECT_EQ(suites[0]->attrs.at("name"), "egl");
  EXPECT_EQ(suites[0]->attrs.at("tests"), "2");
  EXPECT_EQ(suites[0]->attrs.at("errors"), "1");
  EXPECT_EQ(suites[1]->attrs.at("name"), "osmesa");
  EXPECT_EQ(suites[1]->attrs.at("failures"), "1");
  auto egl = find_all(*suites[0], "testcase"), osm = find_all(*suites[1], "testcase");
  ASSERT_EQ(osm.size(), 2u);
  const XmlElement& f = *osm[0];
  EXPECT_EQ(f.attrs.at("classname"), "osmesa.lighting");
  EXPECT_EQ(f.attrs.at("name"), "spot_edge");
  EXPECT_EQ(f.attrs.at("time"), "0.25");
  EXPECT_EQ(property(f, "vertices.worstMargin"), "-0.125");  // the failed layer's figures
  EXPECT_EQ(property(f, "vertices.failures"), "1");
  EXPECT_EQ(property(f, "maxError"), "3");
  EXPECT_EQ(property(f, "image.worstMargin"), "<none>");  // a passing layer carries nothing
  EXPECT_EQ(property(f, "info.GL_SUBPIXEL_BITS"), "<none>");
  EXPECT_LT(find_all(root, "property").size(), 12u);  // no environment, no per-case info
  const XmlElement* failure = child(f, "failure");
  ASSERT_NE(failure, nullptr);
  EXPECT_NE(failure->text.find("prim 0 vert 0 x: ref 10 GL 10.625"), std::string::npos) << failure->text;
  const XmlElement* out = child(f, "system-out");
  ASSERT_NE(out, nullptr);
  // The difference first, every path relative to the JUnit file's folder.
  EXPECT_EQ(out->text.find("[[ATTACHMENT|"), out->text.find("[[ATTACHMENT|out/spot_edge.diff.png]]")) << out->text;
  for (const char* p : {"ref", "actual", "mask"})
    EXPECT_NE(out->text.find(std::string("[[ATTACHMENT|out/spot_edge.") + p + ".png]]"), std::string::npos) << p;
  const XmlElement* err = child(f, "system-err");
  ASSERT_NE(err, nullptr);
  EXPECT_NE(err->text.find("<&> \"quoted\" 'x'"), std::string::npos);  // escaped, then read back
  EXPECT_EQ(child(*osm[1], "failure"), nullptr);
  EXPECT_EQ(child(*osm[1], "properties"), nullptr);  // PASS: no properties
  EXPECT_EQ(osm[1]->attrs.at("classname"), "osmesa.clip.a");
  ASSERT_EQ(egl.size(), 2u);
  EXPECT_EQ(egl[0]->attrs.at("classname"), "egl.extreme");
  EXPECT_NE(child(*egl[0], "error"), nullptr);
  EXPECT_EQ(egl[1]->attrs.at("classname"), "egl.cases");  // a case outside any folder
  ASSERT_NE(child(*egl[1], "skipped"), nullptr);
  EXPECT_EQ(child(*egl[1], "skipped")->attrs.at("message"), "unsupported: needs GL_ARB_imaging");
}

TEST(JunitXml, KnownDeviationIsSkippedWithItsReason) {
  RunResults r;
  CaseResult c = failing_case();
  c.verdict = Verdict::KnownDeviation;
  r.cases.push_back(c);
  c.verdict = Verdict::UnexpectedPass;
  r.cases.push_back(c);
  XmlElement root = XmlReader(results_to_junit(r)).document();
  auto cases = find_all(root, "testcase");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(child(*cases[0], "failure"), nullptr);
  ASSERT_NE(child(*cases[0], "skipped"), nullptr);
  EXPECT_EQ(child(*cases[0], "skipped")->attrs.at("message"), "known deviation: Mesa uses '>' at the cone");
  EXPECT_EQ(root.attrs.at("skipped"), "1");
  ASSERT_NE(child(*cases[1], "failure"), nullptr);
  EXPECT_EQ(child(*cases[1], "failure")->attrs.at("type"), "UNEXPECTED-PASS");
}

// CDash: the images of failing results only, absolute paths (ctest reads them from its own cwd).
TEST(Dart, MeasurementFilesForFailuresOnly) {
  const std::string t = dart_measurements(sample_run());
  const std::string abs = fs::absolute("out/spot_edge.diff.png").string();
  EXPECT_NE(t.find("<DartMeasurementFile name=\"DifferenceImage2 lighting/spot_edge [osmesa]\" type=\"image/png\">" +
                   abs + "</DartMeasurementFile>"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("name=\"TestImage lighting/spot_edge [osmesa]\""), std::string::npos);
  EXPECT_NE(t.find("name=\"ValidImage lighting/spot_edge [osmesa]\""), std::string::npos);
  RunResults kd = sample_run();
  kd.cases[0].verdict = Verdict::KnownDeviation;
  EXPECT_EQ(dart_measurements(kd), "");
}

// A second, independent parser where the machine has one.
TEST(JunitXml, XmllintAcceptsIt) {
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed";
  TempDir d;
  const std::string path = (d.path / "junit.xml").string();
  write_junit_xml(sample_run(), path);
  EXPECT_EQ(std::system(("xmllint --noout '" + path + "'").c_str()), 0);
}

// ---- images ---------------------------------------------------------------------------------

TEST(CaseImages, WritesPngsWithTheRightOrientationAndPalette) {
  TempDir d;
  Outputs ref, act;
  for (Outputs* o : {&ref, &act}) {
    o->image.width = 2, o->image.height = 2;
    o->image.rgba.assign(16, 0.0f);
  }
  ref.image.at(0, 1)[0] = 1, ref.image.at(0, 1)[3] = 1;  // top-left (row 1 is the top) red
  act.image.at(1, 0)[1] = 3.0f / 255;                    // one green difference of 3 steps
  CaseResult c;
  c.cmp.diff.width = 2, c.cmp.diff.height = 2;
  c.cmp.diff.rgba.assign(16, 0.0f);
  c.cmp.diff.at(1, 0)[1] = 3.0f / 255;
  c.cmp.coverageMask = {kOkCovered, kExtra, kMissing, kMay};  // (0,0) (1,0) (0,1) (1,1)
  write_case_images(ref, act, d.path.string(), "t", c);
  EXPECT_EQ(d.entries(),
            (std::vector<std::string>{"t.actual.png", "t.diff.png", "t.excess.png", "t.mask.png", "t.ref.png"}));
  EXPECT_NEAR(c.diffScale, 1.0, 1e-9);  // no pixel-colour bound: one 8-bit step
  float px[4];
  OIIO::ImageBuf refPng(c.refImagePath);
  refPng.getpixel(0, 0, px, 4);  // PNG row 0 = image's top row
  EXPECT_EQ(px[0], 1.0f);
  EXPECT_EQ(px[3], 1.0f);
  OIIO::ImageBuf mask(c.maskImagePath);
  ASSERT_EQ(mask.spec().width, 2);
  auto rgb = [&](int x, int y) {
    float p[3];
    mask.getpixel(x, y, p, 3);
    return std::vector<int>{int(std::lround(p[0] * 255)), int(std::lround(p[1] * 255)), int(std::lround(p[2] * 255))};
  };
  EXPECT_EQ(rgb(0, 1), (std::vector<int>{0, 170, 0}));    // image (0,0) ok-covered: green
  EXPECT_EQ(rgb(1, 1), (std::vector<int>{230, 0, 0}));    // image (1,0) extra: red
  EXPECT_EQ(rgb(0, 0), (std::vector<int>{150, 0, 200}));  // image (0,1) missing: purple
  EXPECT_EQ(rgb(1, 0), (std::vector<int>{240, 220, 0}));  // image (1,1) MAY: yellow
  OIIO::ImageBuf heat(c.diffImagePath);
  float hot[3], cold[3];
  heat.getpixel(1, 1, hot, 3);   // image (1,0): 3 steps, beyond 2 x bound: magma's top (light yellow)
  heat.getpixel(0, 0, cold, 3);  // zero: magma's bottom (near black)
  EXPECT_GT(hot[0] + hot[1] + hot[2], 2.0f);
  EXPECT_LT(cold[0] + cold[1] + cold[2], 0.1f);
}

TEST(CaseImages, OnlyWhatExists) {
  TempDir d;
  Outputs ref, act;  // no images at all
  CaseResult c;
  write_case_images(ref, act, d.path.string(), "t", c);
  EXPECT_TRUE(d.entries().empty());
  EXPECT_TRUE(c.refImagePath.empty() && c.diffImagePath.empty() && c.maskImagePath.empty());
}

// ---- atomic writes --------------------------------------------------------------------------

TEST(AtomicFile, LeavesOnlyTheTarget) {
  TempDir d;
  const std::string path = (d.path / "out.json").string();
  write_file_atomic(path, "first");
  write_file_atomic(path, "second, longer");
  EXPECT_EQ(slurp(path), "second, longer");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"out.json"});
  struct stat st;
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_TRUE(st.st_mode & S_IRGRP);  // not mkstemp's 0600
}

TEST(AtomicFile, FailedWriterLeavesTheOldFileAndNoTemporary) {
  TempDir d;
  const std::string path = (d.path / "img.png").string();
  write_file_atomic(path, "old");
  std::string seen;
  EXPECT_THROW(replace_file_atomic(path, ".png",
                                   [&](const std::string& tmp) {
                                     seen = tmp;
                                     std::ofstream(tmp) << "half";
                                     throw std::runtime_error("writer failed");
                                   }),
               std::runtime_error);
  EXPECT_EQ(seen.substr(seen.size() - 4), ".png");  // the writer saw the suffix it asked for
  EXPECT_EQ(fs::path(seen).parent_path(), d.path);  // in the same folder (atomic rename)
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"img.png"});
}

TEST(AtomicFile, MissingFolderIsAnError) {
  TempDir d;
  EXPECT_THROW(write_file_atomic((d.path / "no" / "such" / "x").string(), "x"), std::runtime_error);
  EXPECT_TRUE(d.entries().empty());
}

}  // namespace
}  // namespace ff
