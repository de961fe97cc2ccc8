// Unit tests of the HTML report writer and shard merging. Expected values are hand-made: RFC 4648
// test vectors, hand-counted verdicts, hand-written escapes; images are read back byte for byte.
#include "harness/report/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/judge/image_stats.h"
#include "harness/report/json_input.h"
#include "harness/report/sha256.h"

#include <nlohmann/json.hpp>

namespace ff {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_report_test_" + name + "_" +
                                                  std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

size_t occurrences(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

TEST(Base64, Rfc4648Vectors) {  // RFC 4648 §10
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\xff\xfe\x00", 3)), "//4A");  // hand: 111111 111111 111000 000000
}

TEST(HtmlEscape, MarkupQuotesAndBadBytes) {
  EXPECT_EQ(html_escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
  EXPECT_EQ(html_escape("caf\xC3\xA9\n\tok"), "caf\xC3\xA9\n\tok");  // valid UTF-8, newline, tab kept
  EXPECT_EQ(html_escape("a\xFFz"), "a\xEF\xBF\xBDz");                // invalid byte -> U+FFFD
  EXPECT_EQ(html_escape("a\x01z"), "a\xEF\xBF\xBDz");                // control character -> U+FFFD
  EXPECT_EQ(html_escape("\xC3"), "\xEF\xBF\xBD");                    // truncated sequence
}

TEST(Zoom, EightTimesUpTo64Pixels) {
  EXPECT_EQ(zoom_for(64, 64), 8);
  EXPECT_EQ(zoom_for(1, 1), 8);
  EXPECT_EQ(zoom_for(65, 10), 4);
  EXPECT_EQ(zoom_for(16, 128), 4);
  EXPECT_EQ(zoom_for(129, 1), 2);
  EXPECT_EQ(zoom_for(256, 256), 2);
  EXPECT_EQ(zoom_for(257, 1), 1);
}

// Inverse of base64 for the round trip (brute force over the alphabet, independent of the encoder).
std::string base64_decode(const std::string& s) {
  const std::string abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned acc = 0;
  int bits = 0;
  for (char ch : s) {
    if (ch == '=') break;
    acc = acc << 6 | static_cast<unsigned>(abc.find(ch));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  return out;
}

Image tiny_image() {
  Image im{3, 2, std::vector<float>(3 * 2 * 4, 0.0f)};
  im.at(1, 0)[0] = 1, im.at(1, 0)[3] = 1;
  return im;
}

TEST(EmbedPng, DataUriHoldsTheFileBytesAndSize) {
  const fs::path d = temp_dir("embed");
  write_png(tiny_image(), (d / "a.png").string());
  const EmbeddedImage e = embed_png_file((d / "a.png").string());
  ASSERT_EQ(e.uri.rfind("data:image/png;base64,", 0), 0u);
  EXPECT_EQ(e.width, 3);
  EXPECT_EQ(e.height, 2);
  EXPECT_EQ(base64_decode(e.uri.substr(22)), slurp(d / "a.png"));
}

TEST(EmbedPng, MissingOrNotPngGivesNothing) {
  const fs::path d = temp_dir("embed_bad");
  std::ofstream(d / "fake.png") << "not a png at all";
  EXPECT_TRUE(embed_png_file((d / "fake.png").string()).uri.empty());
  EXPECT_TRUE(embed_png_file((d / "absent.png").string()).uri.empty());
  EXPECT_TRUE(embed_png_file("").uri.empty());
}

CaseResult make_case(const std::string& name, const std::string& backend, Verdict v) {
  CaseResult c;
  c.caseName = name, c.backend = backend, c.verdict = v, c.title = name + " title";
  c.file = "cases/" + name + ".case";
  return c;
}

// Two PASS, one FAIL, one KNOWN-DEVIATION, one CRASH (hand count: total 5).
RunResults sample_run() {
  RunResults r;
  r.environment = {{"GALLIUM_DRIVER", "llvmpipe"}};
  r.cases.push_back(make_case("lighting/a", "osmesa", Verdict::Pass));
  r.cases.push_back(make_case("lighting/a", "egl", Verdict::Pass));
  CaseResult fail = make_case("raster/line", "osmesa", Verdict::Fail);
  fail.tags = {"raster", "line"};
  fail.message = "<script>alert(1)</script>";
  fail.cmp.vertices = {true, false, "1 of 2", -0.5, 1};
  fail.cmp.color = {true, true, "ok", 0.25, 0};
  fail.cmp.rows = {{0, 0, "x", 1.25, 1.25, 0, 0.0625, 0.0625, true},
                   {0, 1, "y", 7.5, 8.0, 0.5, 0.0625, -0.4375, false}};
  fail.refImagePath = "nowhere/ref.png";  // absent: "image missing"
  r.cases.push_back(fail);
  CaseResult kd = make_case("lighting/spot", "osmesa", Verdict::KnownDeviation);
  kd.deviation = Deviation{"lighting/spot", "2.14.1", "strict spot test", 4};
  r.cases.push_back(kd);
  CaseResult crash = make_case("clip/huge", "egl", Verdict::Crash);
  crash.signal = 11;
  crash.stderrTail = "last line <b>";
  r.cases.push_back(crash);
  return r;
}

// The panel data the page's script renders from (<script type="application/json" id="report-data">).
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  const size_t a = html.find(open) + open.size();
  return nlohmann::json::parse(html.substr(a, html.find("</script>", a) - a));
}

std::string section_of(const std::string& html, const std::string& id) {
  const size_t a = html.find("id=\"" + id + "\"");
  if (a == std::string::npos) return "";
  return html.substr(a, html.find("</table>", a) - a);
}

TEST(ReportHtml, CountsThenTheNonPassTableFirstWorstFirst) {
  const std::string h = report_html(sample_run());
  EXPECT_NE(h.find("id=\"count-PASS\">2<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-FAIL\">1<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-KNOWN-DEVIATION\">1<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-CRASH\">1<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-TIMEOUT\">0<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-total\">5<"), std::string::npos);
  EXPECT_LT(h.find("id=\"count-total\""), h.find("<table"));
  EXPECT_EQ(h.find("<table"), h.find("<table id=\"problems\""));  // the first table
  EXPECT_EQ(occurrences(h, "<tr class=\"case-row\""), 5u);
  // FAIL, CRASH, KNOWN-DEVIATION in that order (sample_run indices 2, 4, 3); the two PASS collapsed.
  const std::string p = section_of(h, "problems");
  EXPECT_EQ(occurrences(p, "<tr class=\"case-row\""), 3u);
  EXPECT_LT(p.find("data-index=\"2\""), p.find("data-index=\"4\""));
  EXPECT_LT(p.find("data-index=\"4\""), p.find("data-index=\"3\""));
  EXPECT_NE(h.find("<details id=\"rest\">"), std::string::npos);
  EXPECT_EQ(occurrences(section_of(h, "rest-table"), "<tr class=\"case-row\""), 2u);
}

TEST(ReportHtml, EmptyProblemTableSaysSo) {
  RunResults r;
  r.cases.push_back(make_case("lighting/a", "osmesa", Verdict::Pass));
  const std::string p = section_of(report_html(r), "problems");
  EXPECT_NE(p.find("Every result passed"), std::string::npos);
  EXPECT_EQ(p.find("case-row"), std::string::npos);
}

TEST(ReportHtml, SelfContainedAndOnlyItsOwnScriptRuns) {
  const std::string h = report_html(sample_run());
  EXPECT_EQ(h.find("http://"), std::string::npos);
  EXPECT_EQ(h.find("https://"), std::string::npos);
  EXPECT_EQ(h.find("<link"), std::string::npos);
  EXPECT_EQ(h.find("<script src"), std::string::npos);
  EXPECT_EQ(h.find("url(") == std::string::npos ? "" : h.substr(h.find("url(") + 4, 5), "data:");  // the scale bar
  // CSP: scripts by hash only (no 'unsafe-inline', so no on* attribute runs); the hash is the script's.
  const std::string tag = "<script>";
  const size_t a = h.find(tag) + tag.size();
  const std::string script = h.substr(a, h.find("</script>", a) - a);
  const auto d = sha256(script);
  const std::string want =
      "script-src 'sha256-" + base64_encode(std::string_view(reinterpret_cast<const char*>(d.data()), d.size())) + "'";
  EXPECT_NE(h.find(want), std::string::npos);
  EXPECT_EQ(h.find("script-src 'unsafe-inline'"), std::string::npos);
  EXPECT_EQ(occurrences(h, "<script"), 2u);  // the data and the script
}

TEST(ReportHtml, TextIsEscapedInRowsAndData) {
  const std::string h = report_html(sample_run());
  EXPECT_EQ(h.find("<script>alert"), std::string::npos);
  EXPECT_NE(h.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);  // the row
  EXPECT_NE(h.find("\\u003cscript>alert(1)\\u003c/script>"), std::string::npos);  // the data
  const auto j = page_data(h);
  EXPECT_EQ(j["cases"][2]["m"], "<script>alert(1)</script>");
  EXPECT_EQ(j["cases"][4]["err"], "last line <b>");
  EXPECT_EQ(j["cases"][4]["sig"], "11 (SIGSEGV)");
}

// An image the run did not make gets no figure; a named, unreadable file is "image missing".
TEST(ReportHtml, NoFigureForAnImageTheRunDidNotMake) {
  const auto j = page_data(report_html(sample_run()));
  ASSERT_EQ(j["cases"][2]["imgs"].size(), 1u);
  EXPECT_EQ(j["cases"][2]["imgs"][0]["missing"], "nowhere/ref.png");
  EXPECT_FALSE(j["cases"][0].contains("imgs"));
}

TEST(ReportHtml, RowAttributesForFilteringAndSorting) {
  const std::string h = report_html(sample_run());
  // FAIL: layers vertices (-0.5) and colour (0.25) ran: smallest margin -0.5; vertices failed, its
  // worst row 0.4375 past a bound of 0.0625 (overshoot 7): badness 1 + log10(8) = 1.90308999, by hand.
  EXPECT_NE(h.find("data-verdict=\"FAIL\" data-backend=\"osmesa\" data-folder=\"raster\" data-tags=\"raster line\""),
            std::string::npos);
  EXPECT_NE(h.find("data-rank=\"0\" data-badness=\"1.90308999\" data-margin=\"-0.5\""), std::string::npos);
  EXPECT_NE(h.find("data-verdict=\"CRASH\""), std::string::npos);
  EXPECT_NE(h.find("data-verdict=\"PASS\""), std::string::npos);
}

TEST(ReportHtml, DeviationReasonsTable) {
  RunResults r = sample_run();
  CaseResult kd2 = make_case("lighting/spot", "egl", Verdict::KnownDeviation);
  kd2.deviation = Deviation{"lighting/spot", "2.14.1", "strict spot test", 9};
  r.cases.push_back(kd2);
  CaseResult kd3 = make_case("clip/far", "egl", Verdict::KnownDeviation);
  kd3.deviation = Deviation{"clip/far",
                            "GL 2.1 \xC2\xA7"
                            "2.12",
                            "float interpolation", 18};
  r.cases.push_back(kd3);
  const std::string h = report_html(r);
  const std::string t = section_of(h, "deviation-reasons");
  EXPECT_EQ(occurrences(t, "<tr><td>"), 2u);  // two distinct reasons
  EXPECT_NE(t.find("<td>strict spot test</td><td>\xC2\xA7"
                   "2.14.1</td><td>egl, osmesa</td>"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("golden/deviations/egl.txt:9\ngolden/deviations/osmesa.txt:4"), std::string::npos) << t;
  EXPECT_NE(t.find("data-target=\"case-3\""), std::string::npos);
  EXPECT_NE(t.find("<td>GL 2.1 \xC2\xA7"
                   "2.12</td>"),
            std::string::npos);  // not "§GL 2.1 §2.12"
  EXPECT_EQ(h.find("\xC2\xA7GL"), std::string::npos);
  const auto j = page_data(h);
  EXPECT_EQ(j["cases"][6]["dev"]["file"], "golden/deviations/egl.txt");
  EXPECT_EQ(j["cases"][6]["dev"]["line"], 18);
}

TEST(ReportHtml, VertexRowsFailingFirst) {
  const auto rows = page_data(report_html(sample_run()))["cases"][2]["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][3], 7.5);
  EXPECT_EQ(rows[1][3], 1.25);
}

TEST(ReportHtml, EmbedsImagesFoundUnderBaseDir) {
  const fs::path d = temp_dir("base");
  fs::create_directories(d / "img");
  write_png(tiny_image(), (d / "img" / "r.png").string());
  RunResults r;
  CaseResult c = make_case("raster/p", "osmesa", Verdict::Fail);
  c.refImagePath = "img/r.png";  // relative to the run folder
  r.cases.push_back(c);
  ReportOptions o;
  o.baseDir = d.string();
  const auto im = page_data(report_html(r, o))["cases"][0]["imgs"][0];
  EXPECT_EQ(im["uri"], "data:image/png;base64," + base64_encode(slurp(d / "img" / "r.png")));
  EXPECT_EQ(im["w"], 3);
  EXPECT_EQ(im["h"], 2);
  EXPECT_EQ(im["z"], 8);
}

// Issue 15 #4: a results file naming files outside its own folder gets none of them into the page.
TEST(ReportHtml, ReadsNoFileOutsideTheResultsFolder) {
  const fs::path d = temp_dir("contain"), outside = temp_dir("outside");
  write_png(tiny_image(), (outside / "secret.png").string());
  std::ofstream(outside / "secret.case") << "SECRET-TEXT\n";
  std::ofstream(d / "notes.txt") << "NOT-A-CASE\n";
  RunResults r;
  CaseResult c = make_case("raster/p", "osmesa", Verdict::Fail);
  c.refImagePath = (outside / "secret.png").string();                                 // absolute, outside
  c.actualImagePath = (fs::path("..") / outside.filename() / "secret.png").string();  // relative, escaping
  c.file = (outside / "secret.case").string();
  r.cases.push_back(c);
  CaseResult c2 = make_case("raster/q", "osmesa", Verdict::Fail);
  c2.file = (d / "notes.txt").string();  // inside, but not a case file
  r.cases.push_back(c2);
  ReportOptions o;
  o.baseDir = d.string();
  o.caseRoots = {d.string()};
  const std::string h = report_html(r, o);
  EXPECT_EQ(h.find(base64_encode(slurp(outside / "secret.png"))), std::string::npos);
  EXPECT_EQ(h.find("SECRET-TEXT"), std::string::npos);
  EXPECT_EQ(h.find("NOT-A-CASE"), std::string::npos);
  const auto j = page_data(h);
  EXPECT_EQ(j["cases"][0]["imgs"][0]["missing"], (outside / "secret.png").string());
  EXPECT_TRUE(j["texts"][(outside / "secret.case").string()].is_null());
}

TEST(ReportHtml, EachCaseTextOnceAndCapped) {
  const fs::path d = temp_dir("text");
  fs::create_directories(d / "cases" / "raster");
  std::ofstream(d / "cases" / "raster" / "p.case") << "@title p\nBegin POINTS\nEnd\n";
  {
    std::ofstream big(d / "cases" / "raster" / "big.case");
    for (int i = 0; i < 1000; ++i) big << "Vertex2f 1 2  # line " << i << "\n";  // 1000 lines of ~22 bytes
  }
  RunResults r;
  for (const char* b : {"osmesa", "egl"}) {
    r.cases.push_back(make_case("raster/p", b, Verdict::Fail));
    r.cases.back().file = (d / "cases" / "raster" / "p.case").string();
    r.cases.push_back(make_case("raster/big", b, Verdict::Pass));
    r.cases.back().file = (d / "cases" / "raster" / "big.case").string();
  }
  ReportOptions o;
  o.baseDir = d.string();
  o.maxCaseTextBytes = 1000;
  const std::string h = report_html(r, o);
  EXPECT_EQ(occurrences(h, "Begin POINTS"), 1u);  // one copy for both backends
  const auto t = page_data(h)["texts"];
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[(d / "cases" / "raster" / "p.case").string()][0], "@title p\nBegin POINTS\nEnd\n");
  const auto big = t[(d / "cases" / "raster" / "big.case").string()];
  EXPECT_LE(big[0].get<std::string>().size(), 1000u);
  EXPECT_GT(big[1].get<long>(), 900);  // lines left out, counted
}

TEST(ReportHtml, BaselineChangesSection) {
  RunResults old = sample_run();
  old.cases[2].verdict = Verdict::Pass;  // raster/line passed before: now a regression
  ReportOptions o;
  o.baseline = &old;
  const std::string t = section_of(report_html(sample_run(), o), "changes-table");
  EXPECT_EQ(occurrences(t, "<tr class=\"change"), 1u);
  EXPECT_NE(t.find("<td>regression</td><td><a class=\"goto\" data-target=\"case-2\">raster/line</a>"),
            std::string::npos)
      << t;
}

TEST(ReportHtml, EnvironmentOneTableDifferencesPerBackend) {
  RunResults r = sample_run();
  r.cases[0].info = {{"GL_VERSION", "4.5"}, {"GL_RENDERER", "llvmpipe"}};
  r.cases[1].info = {{"GL_VERSION", "4.5"}, {"GL_RENDERER", "softpipe"}};
  r.cases[4].info = r.cases[1].info;
  r.cases[2].info = r.cases[3].info = r.cases[0].info;
  const std::string t = section_of(report_html(r), "env");
  EXPECT_EQ(occurrences(t, "GL_VERSION"), 1u);
  EXPECT_NE(t.find("<tr><th>GL_VERSION</th><td colspan=\"2\">4.5</td></tr>"), std::string::npos) << t;
  EXPECT_NE(t.find("<tr><th>GL_RENDERER</th><td>softpipe</td><td>llvmpipe</td></tr>"), std::string::npos) << t;
  EXPECT_EQ(occurrences(report_html(r), "<table class=\"grid env\""), 1u);
}

TEST(ReportHtml, BenchTableAndPlotAsImage) {
  const fs::path d = temp_dir("bench");
  std::ofstream(d / "bench.json") << R"({"context":{},"benchmarks":[
    {"name":"BM_Light<float>","run_type":"iteration","real_time":12.5,"cpu_time":12.4,"time_unit":"ns","maxErr":3e-7},
    {"name":"BM_Light<double>","run_type":"iteration","real_time":20.0,"cpu_time":19.9,"time_unit":"ns","maxErr":1e-15}]})";
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"10\" height=\"10\"><rect width=\"5\" height=\"5\"/></svg>\n";
  std::ofstream(d / "bench.svg") << svg;
  ReportOptions o;
  o.benchJsonPath = (d / "bench.json").string();
  const std::string h = report_html(sample_run(), o);
  EXPECT_NE(h.find("id=\"bench-table\""), std::string::npos);
  EXPECT_NE(h.find("<td>BM_Light&lt;double&gt;</td>"), std::string::npos);
  EXPECT_NE(h.find("<th>maxErr</th>"), std::string::npos);
  EXPECT_EQ(h.find("<th>run_type</th>"), std::string::npos);
  EXPECT_NE(h.find("id=\"bench-plot\"><img alt=\"bench plot\" src=\"data:image/svg+xml;base64," + base64_encode(svg)),
            std::string::npos);
}

// Issue 15 #3: the plot is an image, so its script and handlers never run; nothing of it is markup.
TEST(ReportHtml, BenchScriptsStayInsideTheImage) {
  const fs::path d = temp_dir("bench_bad");
  ReportOptions o;
  o.benchJsonPath = (d / "absent.json").string();
  EXPECT_NE(report_html(sample_run(), o).find("bench results not found"), std::string::npos);
  std::ofstream(d / "b.json") << R"({"rows":[{"tier":"float","ns":1}],)"
                              << R"("svg":"<svg onload=\"pwnA()\"><script>pwnB()</script>)"
                              << R"(<image href=x onerror=pwnC()/></svg>"})";
  o.benchJsonPath = (d / "b.json").string();
  const std::string h = report_html(sample_run(), o);
  EXPECT_NE(h.find("<td>float</td>"), std::string::npos);
  for (const char* s : {"pwnA", "pwnB", "pwnC", "onload", "onerror"}) EXPECT_EQ(h.find(s), std::string::npos) << s;
  EXPECT_NE(h.find("src=\"data:image/svg+xml;base64,"), std::string::npos);
  // svgPath leaving the bench's folder is not read.
  const fs::path outside = temp_dir("bench_outside");
  std::ofstream(outside / "p.svg") << "<svg>OUTSIDE</svg>";
  std::ofstream(d / "c.json") << "{\"rows\":[],\"svgPath\":\"../" << outside.filename().string() << "/p.svg\"}";
  o.benchJsonPath = (d / "c.json").string();
  EXPECT_EQ(report_html(sample_run(), o).find(base64_encode("<svg>OUTSIDE</svg>")), std::string::npos);
}

// Issue 15 #5: a bench JSON nested 100,000 deep is an input error naming the file.
TEST(ReportHtml, DeepBenchJsonIsAnInputError) {
  const fs::path d = temp_dir("bench_deep");
  std::ofstream(d / "deep.json") << "{\"rows\":" << std::string(100000, '[') << std::string(100000, ']') << "}";
  ReportOptions o;
  o.benchJsonPath = (d / "deep.json").string();
  try {
    report_html(sample_run(), o);
    ADD_FAILURE();
  } catch (const InputFileError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.json"), std::string::npos);
  }
}

TEST(ReportHtml, WritesTheFile) {
  const fs::path d = temp_dir("write");
  write_report_html(sample_run(), (d / "report.html").string());
  EXPECT_EQ(slurp(d / "report.html").rfind("<!DOCTYPE html>", 0), 0u);
}

TEST(ResolveImagePaths, RelativeToTheShardFolderWhenNotFoundFromHere) {
  const fs::path d = temp_dir("resolve");
  fs::create_directories(d / "images");
  write_png(tiny_image(), (d / "images" / "a.png").string());
  RunResults r;
  r.cases.push_back(make_case("raster/p", "osmesa", Verdict::Fail));
  r.cases[0].refImagePath = "images/a.png";          // exists under d only
  r.cases[0].actualImagePath = "images/absent.png";  // exists nowhere: left as it was
  resolve_image_paths(r, d.string());
  EXPECT_EQ(r.cases[0].refImagePath, (d / "images" / "a.png").string());
  EXPECT_EQ(r.cases[0].actualImagePath, "images/absent.png");
}

TEST(MergeShards, OrdersByCaseThenBackendAndUnitesEnvironments) {
  RunResults a, b;
  a.cases = {make_case("raster/z", "osmesa", Verdict::Pass), make_case("clip/a", "osmesa", Verdict::Fail)};
  a.environment = {{"MESA_VERSION", "22.3.6"}};
  a.seconds = 3;
  b.cases = {make_case("clip/a", "egl", Verdict::Pass)};
  b.environment = {{"host", "x"}};
  b.seconds = 5;
  const RunResults m = merge_shards({a, b});
  ASSERT_EQ(m.cases.size(), 3u);
  EXPECT_EQ(m.cases[0].caseName + " " + m.cases[0].backend, "clip/a egl");  // "egl" < "osmesa"
  EXPECT_EQ(m.cases[1].caseName + " " + m.cases[1].backend, "clip/a osmesa");
  EXPECT_EQ(m.cases[2].caseName, "raster/z");
  EXPECT_EQ(m.environment.size(), 2u);
  EXPECT_EQ(m.seconds, 5);  // results.h: shards run side by side, the largest
}

TEST(MergeShards, DuplicateCaseAndBackendIsAnError) {
  RunResults a, b;
  a.cases = {make_case("clip/a", "egl", Verdict::Pass)};
  b.cases = {make_case("clip/a", "egl", Verdict::Fail)};
  EXPECT_THROW(merge_shards({a, b}), std::invalid_argument);
  b.cases[0].backend = "osmesa";  // same case, another backend: fine
  EXPECT_EQ(merge_shards({a, b}).cases.size(), 2u);
}

}  // namespace
}  // namespace ff
