// Unit tests of the HTML report writer and shard merging. Expected values are hand-made: RFC 4648
// test vectors, hand-counted verdicts, hand-written escapes; images are read back byte for byte.
#include "harness/report/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/judge/image_stats.h"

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

// The <details> element of case `i`, as text.
std::string detail_of(const std::string& html, int i) {
  const size_t a = html.find("<details class=\"case-detail\" id=\"case-" + std::to_string(i) + "\"");
  if (a == std::string::npos) return "";
  return html.substr(a, html.find("</details>", a) - a);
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
  fail.cmp.rows = {{0, 0, "x", 1.25, 1.25, 0, 0.0625, 0.0625, true}, {0, 1, "y", 7.5, 8.0, 0.5, 0.0625, -0.4375, false}};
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

TEST(ReportHtml, SummaryCountsPerVerdict) {
  const std::string h = report_html(sample_run());
  EXPECT_NE(h.find("id=\"count-PASS\">2<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-FAIL\">1<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-KNOWN-DEVIATION\">1<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-CRASH\">1<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-TIMEOUT\">0<"), std::string::npos);
  EXPECT_NE(h.find("id=\"count-total\">5<"), std::string::npos);
  EXPECT_EQ(occurrences(h, "<tr class=\"case-row\""), 5u);
  EXPECT_NE(h.find("<tr data-folder=\"lighting\"><th>lighting</th>"), std::string::npos);
  EXPECT_NE(h.find("<tr data-backend=\"egl\"><th>egl</th>"), std::string::npos);
}

TEST(ReportHtml, SelfContained) {
  const std::string h = report_html(sample_run());
  EXPECT_EQ(h.find("http://"), std::string::npos);
  EXPECT_EQ(h.find("https://"), std::string::npos);
  EXPECT_EQ(h.find("<link"), std::string::npos);
  EXPECT_EQ(h.find("<script src"), std::string::npos);
  for (size_t p = h.find("src=\""); p != std::string::npos; p = h.find("src=\"", p + 1))
    EXPECT_EQ(h.compare(p + 5, 5, "data:"), 0) << h.substr(p, 40);
  EXPECT_EQ(h.find("url(") == std::string::npos ? "" : h.substr(h.find("url(") + 4, 5), "data:");  // the scale bar
}

TEST(ReportHtml, EscapesCaseTextAndMarksMissingImages) {
  const std::string h = report_html(sample_run());
  EXPECT_EQ(h.find("<script>alert"), std::string::npos);
  EXPECT_NE(h.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(detail_of(h, 2).find("image missing"), std::string::npos);
  EXPECT_NE(detail_of(h, 4).find("last line &lt;b&gt;"), std::string::npos);
}

// Found by the browser test on a real run: a KNOWN-DEVIATION judged by its image budget has no
// coverage mask (empty path), and the page said "image missing" for it. An image the run did not
// make gets no figure; only a named, unreadable file is "image missing" (the FAIL above, count 1).
TEST(ReportHtml, NoFigureForAnImageTheRunDidNotMake) {
  const std::string h = report_html(sample_run());
  EXPECT_EQ(occurrences(h, "class=\"image-missing\""), 1u);
  EXPECT_EQ(detail_of(h, 2).find("coverage errors"), std::string::npos);   // maskImagePath empty
  EXPECT_NE(detail_of(h, 2).find("nowhere/ref.png"), std::string::npos);   // the named one, with its path
}

TEST(ReportHtml, PassCollapsedOthersOpen) {
  const std::string h = report_html(sample_run());
  const std::string pass = detail_of(h, 0), fail = detail_of(h, 2);
  EXPECT_EQ(pass.substr(0, pass.find('>')).find(" open"), std::string::npos);
  EXPECT_NE(fail.substr(0, fail.find('>')).find(" open"), std::string::npos);
}

TEST(ReportHtml, RowAttributesForFilteringAndSorting) {
  const std::string h = report_html(sample_run());
  // FAIL: layers vertices (-0.5) and colour (0.25) ran: smallest margin -0.5, by hand.
  EXPECT_NE(h.find("data-margin=\"-0.5\" data-verdict=\"FAIL\" data-folder=\"raster\" data-tags=\"raster line\""),
            std::string::npos);
  // CRASH without a comparison sorts first; PASS without layers last.
  EXPECT_NE(h.find("data-margin=\"-Infinity\" data-verdict=\"CRASH\""), std::string::npos);
  EXPECT_NE(h.find("data-margin=\"Infinity\" data-verdict=\"PASS\""), std::string::npos);
}

TEST(ReportHtml, DeviationAndCrashDetails) {
  const std::string h = report_html(sample_run());
  const std::string kd = detail_of(h, 3), crash = detail_of(h, 4);
  EXPECT_NE(kd.find("§2.14.1"), std::string::npos);
  EXPECT_NE(kd.find("strict spot test"), std::string::npos);
  EXPECT_NE(crash.find("signal 11 (SIGSEGV)"), std::string::npos);
}

TEST(ReportHtml, VertexTableFailingRowsFirst) {
  const std::string fail = detail_of(report_html(sample_run()), 2);
  const size_t bad = fail.find("<td class=\"num\">7.5</td>"), good = fail.find("<td class=\"num\">1.25</td>");
  ASSERT_NE(bad, std::string::npos);
  ASSERT_NE(good, std::string::npos);
  EXPECT_LT(bad, good);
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
  const std::string h = report_html(r, o);
  EXPECT_NE(h.find("src=\"data:image/png;base64," + base64_encode(slurp(d / "img" / "r.png")) + "\""), std::string::npos);
  EXPECT_NE(h.find("width=\"24\" height=\"16\""), std::string::npos);  // 3x2 at x8
}

TEST(ReportHtml, CaseTextWithLineNumbers) {
  const fs::path d = temp_dir("text");
  fs::create_directories(d / "cases" / "raster");
  std::ofstream(d / "cases" / "raster" / "p.case") << "@title p\nBegin POINTS\nEnd\n";
  RunResults r;
  r.cases.push_back(make_case("raster/p", "osmesa", Verdict::Fail));
  ReportOptions o;
  o.baseDir = d.string();
  const std::string h = report_html(r, o);
  EXPECT_NE(h.find("<span class=\"ln\">1</span><span class=\"dir\">@title p</span>"), std::string::npos);
  EXPECT_NE(h.find("<span class=\"ln\">3</span><span>End</span>"), std::string::npos);
  EXPECT_EQ(h.find("<span class=\"ln\">4</span>"), std::string::npos);
}

TEST(ReportHtml, BenchTableAndInlineSvg) {
  const fs::path d = temp_dir("bench");
  std::ofstream(d / "bench.json") << R"({"context":{},"benchmarks":[
    {"name":"BM_Light<float>","run_type":"iteration","real_time":12.5,"cpu_time":12.4,"time_unit":"ns","maxErr":3e-7},
    {"name":"BM_Light<double>","run_type":"iteration","real_time":20.0,"cpu_time":19.9,"time_unit":"ns","maxErr":1e-15}]})";
  std::ofstream(d / "bench.svg") << "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                                    "width=\"10\" height=\"10\"><rect width=\"5\" height=\"5\"/></svg>\n";
  ReportOptions o;
  o.benchJsonPath = (d / "bench.json").string();
  const std::string h = report_html(sample_run(), o);
  EXPECT_NE(h.find("id=\"bench-table\""), std::string::npos);
  EXPECT_NE(h.find("<td>BM_Light&lt;double&gt;</td>"), std::string::npos);
  EXPECT_NE(h.find("<th>maxErr</th>"), std::string::npos);
  EXPECT_EQ(h.find("<th>run_type</th>"), std::string::npos);
  EXPECT_NE(h.find("id=\"bench-plot\"><svg xmlns"), std::string::npos);
  EXPECT_EQ(h.find("<?xml"), std::string::npos);
}

TEST(ReportHtml, BenchMissingOrScriptedIsANoteNotAnError) {
  const fs::path d = temp_dir("bench_bad");
  ReportOptions o;
  o.benchJsonPath = (d / "absent.json").string();
  EXPECT_NE(report_html(sample_run(), o).find("bench results not found"), std::string::npos);
  std::ofstream(d / "b.json") << R"({"rows":[{"tier":"float","ns":1}],"svg":"<svg><script>x()</script></svg>"})";
  o.benchJsonPath = (d / "b.json").string();
  const std::string h = report_html(sample_run(), o);
  EXPECT_NE(h.find("<td>float</td>"), std::string::npos);
  EXPECT_EQ(h.find("x()"), std::string::npos);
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
  r.cases[0].refImagePath = "images/a.png";         // exists under d only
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
