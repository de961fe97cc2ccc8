#include "harness/report/report.h"

#include "harness/report/markup.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "harness/base/atomic_file.h"
#include "harness/base/read_file.h"
#include "harness/report/report_assets.h"

namespace ff {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;


// ---- small text helpers ------------------------------------------------------------------------

// Regular files only, at most 64 MiB: a results entry may name a FIFO or /dev/zero (discovery
// reports those as input errors), which must not hang or fill the report.
std::optional<std::string> read_bytes(const std::string& path) {
  try {
    return read_regular_file(path, std::size_t{64} << 20);
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

std::string esc(std::string_view s) { return html_escape(s); }

// A figure for a table cell: 6 significant digits; inf/NaN spelled out (JSON read them back so).
std::string num(double v, int digits = 6) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// A number JavaScript's parseFloat reads back exactly (data-margin).
std::string js_num(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string vname(Verdict v) { return std::string(verdict_name(v)); }

// "clip" for "clip/near_plane"; "(top)" for a case outside any folder.
std::string folder_of(const std::string& caseName) {
  const size_t p = caseName.rfind('/');
  return p == std::string::npos ? "(top)" : caseName.substr(0, p);
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string o;
  for (size_t i = 0; i < v.size(); ++i) o += (i ? sep : "") + v[i];
  return o;
}

const char* signal_name(int sig) {
  switch (sig) {
    case 1: return "SIGHUP";
    case 2: return "SIGINT";
    case 3: return "SIGQUIT";
    case 4: return "SIGILL";
    case 5: return "SIGTRAP";
    case 6: return "SIGABRT";
    case 7: return "SIGBUS";
    case 8: return "SIGFPE";
    case 9: return "SIGKILL";
    case 11: return "SIGSEGV";
    case 13: return "SIGPIPE";
    case 14: return "SIGALRM";
    case 15: return "SIGTERM";
    default: return "signal";
  }
}

// ---- per-case figures --------------------------------------------------------------------------

bool crash_like(Verdict v) {
  return v == Verdict::Crash || v == Verdict::Timeout || v == Verdict::BadOutput || v == Verdict::ResourceLimit;
}

// The smallest margin to tolerance over the layers that ran (negative: failed by that much).
// No layer ran: −∞ for a case that died (sorts first), +∞ otherwise. A NaN margin counts as −∞.
double worst_margin(const CaseResult& c) {
  double m = INFINITY;
  bool any = false;
  for (const LayerResult* l : {&c.cmp.vertices, &c.cmp.coverage, &c.cmp.color, &c.cmp.image}) {
    if (!l->ran) continue;
    any = true;
    m = std::isnan(l->worstMargin) ? -INFINITY : std::min(m, l->worstMargin);
  }
  if (!any && crash_like(c.verdict)) return -INFINITY;
  return m;
}

// A path from the results, looked up as given, then under baseDir. "" when found nowhere.
std::string locate(const std::string& path, const std::string& baseDir) {
  if (path.empty()) return "";
  std::error_code ec;
  if (fs::exists(path, ec)) return path;
  if (fs::path(path).is_relative() && !baseDir.empty()) {
    const fs::path p = fs::path(baseDir) / path;
    if (fs::exists(p, ec)) return p.string();
  }
  return "";
}

// ---- the magma scale bar -----------------------------------------------------------------------

unsigned char unorm8(float c) {
  if (std::isnan(c)) return 0;
  return static_cast<unsigned char>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

// 8-bit RGB pixels, top row first, as PNG bytes in memory (OpenImageIO with an IOVecOutput proxy).
std::string encode_png_rgb8(const std::vector<unsigned char>& px, int width, int height) {
  std::vector<unsigned char> buf;
  OIIO::Filesystem::IOVecOutput proxy(buf);
  auto out = OIIO::ImageOutput::create("png");
  if (!out || !out->set_ioproxy(&proxy)) throw std::runtime_error("report: OpenImageIO cannot write PNG to memory");
  const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open("scale.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
    throw std::runtime_error("report: PNG encoding failed: " + out->geterror());
  return std::string(buf.begin(), buf.end());
}

// 256×1 ramp 0→1 through OpenImageIO's magma, the same map the heatmaps use (image_stats.h).
std::string magma_bar_uri() {
  constexpr int n = 256;
  OIIO::ImageBuf grey(OIIO::ImageSpec(n, 1, 1, OIIO::TypeDesc::FLOAT));
  for (int x = 0; x < n; ++x) {
    const float t = static_cast<float>(x) / (n - 1);
    grey.setpixel(x, 0, &t, 1);
  }
  const OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::color_map(grey, 0, "magma");
  std::vector<float> f(n * 3);
  rgb.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, f.data());
  std::vector<unsigned char> px(f.size());
  std::transform(f.begin(), f.end(), px.begin(), unorm8);
  return "data:image/png;base64," + base64_encode(encode_png_rgb8(px, n, 1));
}

// ---- page sections -----------------------------------------------------------------------------

struct Counts {
  std::map<std::string, long> byVerdict;
  long total = 0;
  void add(Verdict v) { ++byVerdict[vname(v)], ++total; }
  long of(Verdict v) const {
    auto it = byVerdict.find(vname(v));
    return it == byVerdict.end() ? 0 : it->second;
  }
};

class Page {
 public:
  Page(const RunResults& r, const ReportOptions& o) : r_(r), o_(o) {}
  std::string build();

 private:
  void head();
  void header();
  void summary();
  void breakdown(const char* title, const char* idPrefix, const std::map<std::string, Counts>& groups);
  void environment();
  void bench();
  void bench_table(const json& j);
  void bench_svg(const json& j, const fs::path& jsonPath);
  void filters();
  void case_table();
  void case_row(size_t i, const CaseResult& c);
  void case_detail(size_t i, const CaseResult& c);
  void case_layers(const CaseResult& c);
  void case_deviation(const CaseResult& c);
  void case_crash(const CaseResult& c);
  void case_images(const CaseResult& c);
  void figure(const std::string& caption, const std::string& path, const std::string& extra);
  void case_stats(const CaseResult& c);
  void case_vertices(const CaseResult& c);
  void case_text(const CaseResult& c);
  std::string case_attrs(const CaseResult& c) const;

  const RunResults& r_;
  const ReportOptions& o_;
  std::ostringstream h_;
};

std::string Page::build() {
  head();
  h_ << "<body data-ready=\"0\">\n<header class=\"top\"><h1>" << esc(o_.title) << "</h1>";
  header();
  h_ << "</header>\n<main>\n";
  summary();
  environment();
  bench();
  filters();
  case_table();
  h_ << "<section id=\"details\"><h2>Cases</h2>\n<p id=\"focus-note\" class=\"muted\">One case shown. "
     << "<a class=\"goto\" id=\"focus-all\">Show the whole report</a></p>\n";
  for (size_t i = 0; i < r_.cases.size(); ++i) case_detail(i, r_.cases[i]);
  h_ << "</section>\n</main>\n<script>\n" << kReportScript << "</script>\n</body>\n</html>\n";
  return h_.str();
}

void Page::head() {
  h_ << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
     << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
     << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
        "style-src 'unsafe-inline'; script-src 'unsafe-inline'\">\n"
     << "<title>" << esc(o_.title) << "</title>\n<style>\n"
     << kReportStyle << ".magma-bar{background-image:url(" << magma_bar_uri()
     << ");background-size:100% 100%}\n</style>\n</head>\n";
}

void Page::header() {
  std::set<std::string> backends;
  for (const CaseResult& c : r_.cases) backends.insert(c.backend);
  h_ << "<div class=\"sub\"><span>" << r_.cases.size() << " results</span><span>backends: "
     << esc(join(std::vector<std::string>(backends.begin(), backends.end()), ", ")) << "</span><span>"
     << num(r_.seconds, 4) << " s</span>";
  if (!r_.command.empty()) h_ << "<code>" << esc(r_.command) << "</code>";
  h_ << "</div>";
}

void Page::summary() {
  Counts all;
  std::map<std::string, Counts> byFolder, byBackend;
  for (const CaseResult& c : r_.cases) {
    all.add(c.verdict);
    byFolder[folder_of(c.caseName)].add(c.verdict);
    byBackend[c.backend].add(c.verdict);
  }
  h_ << "<section id=\"summary\"><div class=\"cards\">\n";
  h_ << "<button class=\"card total\" data-verdict=\"\"><span class=\"n\" id=\"count-total\">" << all.total
     << "</span><span class=\"l\">total</span></button>\n";
  for (Verdict v : kAllVerdicts)
    h_ << "<button class=\"card v-" << lower(vname(v)) << (all.of(v) ? "" : " zero") << "\" data-verdict=\""
       << vname(v) << "\"><span class=\"n\" id=\"count-" << vname(v) << "\">" << all.of(v)
       << "</span><span class=\"l\">" << vname(v) << "</span></button>\n";
  h_ << "</div>\n<div class=\"breakdowns\">\n";
  breakdown("By folder", "folder", byFolder);
  breakdown("By backend", "backend", byBackend);
  h_ << "</div></section>\n";
}

// One table: a row per group, a column per verdict present anywhere in the run.
void Page::breakdown(const char* title, const char* idPrefix, const std::map<std::string, Counts>& groups) {
  std::vector<Verdict> present;
  for (Verdict v : kAllVerdicts)
    if (std::any_of(groups.begin(), groups.end(), [&](auto& g) { return g.second.of(v) > 0; })) present.push_back(v);
  h_ << "<div class=\"breakdown\"><h3>" << title << "</h3><table id=\"by-" << idPrefix
     << "\" class=\"grid\"><thead><tr><th></th>";
  for (Verdict v : present) h_ << "<th class=\"v-" << lower(vname(v)) << "\">" << vname(v) << "</th>";
  h_ << "<th>total</th></tr></thead><tbody>\n";
  for (auto& [name, c] : groups) {
    h_ << "<tr data-" << idPrefix << "=\"" << esc(name) << "\"><th>" << esc(name) << "</th>";
    for (Verdict v : present) h_ << "<td" << (c.of(v) ? "" : " class=\"zero\"") << ">" << c.of(v) << "</td>";
    h_ << "<td>" << c.total << "</td></tr>\n";
  }
  h_ << "</tbody></table></div>\n";
}

void Page::environment() {
  // Each backend's GL info (GL_RENDERER, GL_VERSION, ...): distinct values over its cases.
  std::map<std::string, std::map<std::string, std::set<std::string>>> info;
  for (const CaseResult& c : r_.cases)
    for (auto& [k, v] : c.info) info[c.backend][k].insert(v);
  h_ << "<section id=\"environment\"><h2>Environment</h2><div class=\"env\">\n";
  h_ << "<table class=\"kv\" id=\"env-run\"><caption>run</caption><tbody>\n";
  if (r_.environment.empty()) h_ << "<tr><td colspan=\"2\" class=\"muted\">(not recorded)</td></tr>\n";
  for (auto& [k, v] : r_.environment) h_ << "<tr><th>" << esc(k) << "</th><td>" << esc(v) << "</td></tr>\n";
  h_ << "</tbody></table>\n";
  for (auto& [backend, keys] : info) {
    h_ << "<table class=\"kv\" data-backend=\"" << esc(backend) << "\"><caption>" << esc(backend)
       << "</caption><tbody>\n";
    for (auto& [k, vals] : keys)
      h_ << "<tr><th>" << esc(k) << "</th><td>"
         << esc(join(std::vector<std::string>(vals.begin(), vals.end()), " | ")) << "</td></tr>\n";
    h_ << "</tbody></table>\n";
  }
  h_ << "</div></section>\n";
}

// ---- bench -------------------------------------------------------------------------------------
// Accepted: Google Benchmark's --benchmark_out JSON ({"benchmarks": [{name, real_time, cpu_time,
// time_unit, counters...}]}) or the suite's own table ({"columns": [...]?, "rows": [{...}]}).
// The plot: "svg" (inline text) or "svgPath" (relative to the JSON), else <stem>.svg beside it.

void Page::bench() {
  if (o_.benchJsonPath.empty()) return;
  h_ << "<section id=\"bench\"><h2>Speed and accuracy</h2>\n";
  const auto text = read_bytes(o_.benchJsonPath);
  if (!text) {
    h_ << "<p class=\"muted\">bench results not found: " << esc(o_.benchJsonPath) << "</p></section>\n";
    return;
  }
  const json j = json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    h_ << "<p class=\"muted\">bench results are not JSON: " << esc(o_.benchJsonPath) << "</p></section>\n";
    return;
  }
  bench_table(j);
  bench_svg(j, o_.benchJsonPath);
  h_ << "</section>\n";
}

std::string cell_text(const json& v) {
  if (v.is_number()) return num(v.get<double>(), 5);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

void Page::bench_table(const json& j) {
  static const std::set<std::string> kSkip = {"run_name", "run_type", "repetitions", "repetition_index", "threads",
                                              "family_index", "per_family_instance_index", "aggregate_unit"};
  const json* rows = j.contains("benchmarks") ? &j["benchmarks"] : j.contains("rows") ? &j["rows"] : nullptr;
  if (!rows || !rows->is_array()) {
    h_ << "<p class=\"muted\">no benchmark rows in " << esc(o_.benchJsonPath) << "</p>\n";
    return;
  }
  std::vector<std::string> cols;
  if (j.contains("columns") && j["columns"].is_array())
    for (const json& c : j["columns"]) cols.push_back(cell_text(c));
  for (const json& row : *rows)
    for (auto it = row.begin(); row.is_object() && it != row.end(); ++it)
      if (!kSkip.count(it.key()) && std::find(cols.begin(), cols.end(), it.key()) == cols.end()) cols.push_back(it.key());
  h_ << "<div class=\"scroll\"><table class=\"grid\" id=\"bench-table\"><thead><tr>";
  for (const std::string& c : cols) h_ << "<th>" << esc(c) << "</th>";
  h_ << "</tr></thead><tbody>\n";
  for (const json& row : *rows) {
    h_ << "<tr>";
    for (const std::string& c : cols)
      h_ << "<td>" << (row.is_object() && row.contains(c) ? esc(cell_text(row[c])) : "") << "</td>";
    h_ << "</tr>\n";
  }
  h_ << "</tbody></table></div>\n";
}

// The <svg> element of a file, inline; anything scripted is refused (the page runs no foreign code).
void Page::bench_svg(const json& j, const fs::path& jsonPath) {
  std::optional<std::string> svg;
  if (j.contains("svg") && j["svg"].is_string()) svg = j["svg"].get<std::string>();
  fs::path file = jsonPath;
  file.replace_extension(".svg");
  if (j.contains("svgPath") && j["svgPath"].is_string()) file = jsonPath.parent_path() / j["svgPath"].get<std::string>();
  if (!svg) svg = read_bytes(file.string());
  if (!svg) return;
  const size_t a = svg->find("<svg"), b = svg->rfind("</svg>");
  if (a == std::string::npos || b == std::string::npos || lower(*svg).find("<script") != std::string::npos) {
    h_ << "<p class=\"muted\">bench plot not embedded (not a plain SVG)</p>\n";
    return;
  }
  h_ << "<div class=\"plot\" id=\"bench-plot\">" << svg->substr(a, b + 6 - a) << "</div>\n";
}

// ---- the case table ----------------------------------------------------------------------------

void Page::filters() {
  std::set<std::string> folders, tags;
  for (const CaseResult& c : r_.cases) {
    folders.insert(folder_of(c.caseName));
    tags.insert(c.tags.begin(), c.tags.end());
  }
  h_ << "<section id=\"table\"><h2>Results</h2><div class=\"filters\">\n"
     << "<label>verdict <select id=\"filter-verdict\"><option value=\"\">all</option>"
     << "<option value=\"failures\">all failures</option>";
  for (Verdict v : kAllVerdicts) h_ << "<option>" << vname(v) << "</option>";
  h_ << "</select></label>\n<label>folder <select id=\"filter-folder\"><option value=\"\">all</option>";
  for (const std::string& f : folders) h_ << "<option>" << esc(f) << "</option>";
  h_ << "</select></label>\n<label>tag <select id=\"filter-tag\"><option value=\"\">all</option>";
  for (const std::string& t : tags) h_ << "<option>" << esc(t) << "</option>";
  h_ << "</select></label>\n<label>name <input id=\"filter-text\" type=\"search\" placeholder=\"substring\"></label>\n"
     << "<span class=\"muted\"><span id=\"count-visible\">" << r_.cases.size() << "</span> of " << r_.cases.size()
     << " shown</span></div>\n";
}

std::string Page::case_attrs(const CaseResult& c) const {
  return " data-verdict=\"" + vname(c.verdict) + "\" data-folder=\"" + esc(folder_of(c.caseName)) +
         "\" data-tags=\"" + esc(join(c.tags, " ")) + "\" data-backend=\"" + esc(c.backend) + "\" data-case=\"" +
         esc(c.caseName) + "\" data-failure=\"" + (verdict_is_failure(c.verdict) ? "1" : "0") + "\"";
}

void Page::case_table() {
  h_ << "<div class=\"scroll\"><table id=\"cases\" class=\"grid cases\"><thead><tr><th>verdict</th><th>case</th>"
     << "<th>backend</th><th>title</th><th>tags</th><th id=\"sort-margin\" class=\"sortable\" title=\"smallest "
     << "bound − |difference| over the layers that ran; negative: failed by that much. Click to sort.\">"
     << "margin ⇅</th><th>message</th><th>s</th></tr></thead><tbody>\n";
  for (size_t i = 0; i < r_.cases.size(); ++i) case_row(i, r_.cases[i]);
  h_ << "</tbody></table></div></section>\n";
}

void Page::case_row(size_t i, const CaseResult& c) {
  const double m = worst_margin(c);
  h_ << "<tr class=\"case-row\" id=\"row-" << i << "\" data-index=\"" << i << "\" data-margin=\"" << js_num(m)
     << "\"" << case_attrs(c) << "><td><span class=\"badge v-" << lower(vname(c.verdict)) << "\">"
     << vname(c.verdict) << "</span></td><td><a class=\"goto\" data-target=\"case-" << i << "\">"
     << esc(c.caseName) << "</a></td><td>" << esc(c.backend) << "</td><td>" << esc(c.title) << "</td><td>";
  for (const std::string& t : c.tags) h_ << "<span class=\"tag\">" << esc(t) << "</span>";
  h_ << "</td><td class=\"num" << (m < 0 ? " bad" : "") << "\">" << (std::isinf(m) ? "—" : num(m, 4))
     << "</td><td class=\"msg\">" << esc(c.message) << "</td><td class=\"num\">" << num(c.seconds, 3)
     << "</td></tr>\n";
}

// ---- one case in detail ------------------------------------------------------------------------

void Page::case_detail(size_t i, const CaseResult& c) {
  h_ << "<details class=\"case-detail\" id=\"case-" << i << "\"" << case_attrs(c)
     << (c.verdict == Verdict::Pass ? "" : " open") << "><summary><span class=\"badge v-"
     << lower(vname(c.verdict)) << "\">" << vname(c.verdict) << "</span> <b>" << esc(c.caseName) << "</b> ["
     << esc(c.backend) << "] <span class=\"muted\">" << esc(c.title) << "</span></summary>\n<div class=\"body\">\n";
  if (!c.message.empty()) h_ << "<p class=\"message\">" << esc(c.message) << "</p>\n";
  case_deviation(c);
  case_crash(c);
  case_images(c);
  h_ << "<div class=\"cols\"><div>";
  case_layers(c);
  case_stats(c);
  case_vertices(c);
  h_ << "</div><div>";
  case_text(c);
  h_ << "</div></div>\n";
  h_ << "</div></details>\n";
}

void Page::case_deviation(const CaseResult& c) {
  if (!c.deviation) return;
  h_ << "<div class=\"box kd\"><b>Known deviation</b> (rule " << esc(c.deviation->rule) << ") — spec §"
     << esc(c.deviation->section)
     << "<span class=\"section\" hidden>" << esc(c.deviation->section) << "</span><br><span class=\"reason\">"
     << esc(c.deviation->reason) << "</span>";
  if (c.deviation->line > 0)
    h_ << " <span class=\"muted\">(listed at line " << c.deviation->line << " of the backend's deviation list)</span>";
  h_ << "</div>\n";
}

void Page::case_crash(const CaseResult& c) {
  if (!crash_like(c.verdict) && c.signal == 0 && c.stderrTail.empty()) return;
  h_ << "<div class=\"box crash\">";
  if (c.signal)
    h_ << "<b>Worker ended by signal " << c.signal << " (" << signal_name(c.signal) << ")</b>";
  else if (c.verdict == Verdict::Timeout)
    h_ << "<b>Worker exceeded its time limit</b>";
  else
    h_ << "<b>Worker output</b>";
  h_ << "<div class=\"muted\">worker's last output:</div><pre class=\"stderr\">"
     << (c.stderrTail.empty() ? "(none)" : esc(c.stderrTail)) << "</pre></div>\n";
}

// An empty path is an image the run did not make (no coverage mask when the coverage layer did not
// run): no figure. A named file that cannot be read is "image missing", with its path.
void Page::figure(const std::string& caption, const std::string& path, const std::string& extra) {
  if (path.empty()) return;
  const EmbeddedImage im = embed_png_file(locate(path, o_.baseDir));
  h_ << "<figure>";
  if (im.uri.empty()) {
    h_ << "<div class=\"image-missing\">image missing<br><small>" << esc(path) << "</small>"
       << "</div><figcaption>" << esc(caption) << "</figcaption>";
  } else {
    const int z = zoom_for(im.width, im.height);
    h_ << "<img class=\"case-img\" alt=\"" << esc(caption) << "\" width=\"" << im.width * z << "\" height=\""
       << im.height * z << "\" src=\"" << im.uri << "\"><figcaption>" << esc(caption) << " <span class=\"muted\">"
       << im.width << "×" << im.height << " ×" << z << "</span></figcaption>";
  }
  h_ << extra << "</figure>\n";
}

void Page::case_images(const CaseResult& c) {
  const bool any = !c.refImagePath.empty() || !c.actualImagePath.empty() || !c.diffImagePath.empty() ||
                   !c.maskImagePath.empty() || !c.variantImagePath.empty();
  if (!any) return;
  h_ << "<div class=\"images\">\n";
  figure("reference", c.refImagePath, "");
  figure("actual (" + c.backend + ")", c.actualImagePath, "");
  figure(c.variantLabel.empty() ? "variant (not GL)" : c.variantLabel, c.variantImagePath, "");
  figure("difference", c.diffImagePath,
         "<div class=\"scale\"><div class=\"magma-bar\"></div><div class=\"ticks\"><span>0</span><span>" +
             num(c.diffScale, 4) + " /255</span></div><div class=\"muted\">max over RGBA, magma</div></div>");
  figure("coverage errors", c.maskImagePath,
         "<ul class=\"legend\"><li><i style=\"background:#00aa00\"></i>correct</li><li><i "
         "style=\"background:#e60000\"></i>extra</li><li><i style=\"background:#9600c8\"></i>missing</li><li><i "
         "style=\"background:#f0dc00\"></i>MAY</li><li><i style=\"background:#0096e6\"></i>moved by one unit "
         "(§3.4.1 rule 1)</li><li><i style=\"background:#000\"></i>empty</li></ul>");
  h_ << "</div>\n";
}

void Page::case_layers(const CaseResult& c) {
  const std::pair<const char*, const LayerResult*> layers[] = {
      {"vertices", &c.cmp.vertices}, {"coverage", &c.cmp.coverage}, {"colour", &c.cmp.color}, {"image", &c.cmp.image}};
  h_ << "<h4>Comparison</h4>";
  if (std::none_of(std::begin(layers), std::end(layers), [](auto& l) { return l.second->ran; })) {
    h_ << "<p class=\"muted\">no comparison ran" << (crash_like(c.verdict) ? " (the worker gave no output)" : "")
       << "</p>\n";
    return;
  }
  h_ << "<table class=\"grid layers\"><thead><tr><th>layer</th><th>result</th><th>failures</th>"
     << "<th>worst margin</th><th>summary</th></tr></thead><tbody>\n";
  for (auto& [name, l] : layers) {
    if (!l->ran) continue;
    h_ << "<tr><th>" << name << "</th><td class=\"" << (l->pass ? "ok\">pass" : "bad\">FAIL") << "</td><td class=\"num\">"
       << l->failures << "</td><td class=\"num\">" << (std::isinf(l->worstMargin) ? "—" : num(l->worstMargin, 4))
       << "</td><td>" << esc(l->summary)
       << "</td></tr>\n";
  }
  h_ << "</tbody></table>\n<p class=\"bounds\">largest bounds over the vertices: vertices layer colour "
     << num(c.bounds.color) << ", position " << num(c.bounds.position) << " px, depth " << num(c.bounds.depth)
     << "; colour layer " << num(c.bounds.pixelColor);
  if (!c.bounds.colorTieDraws.empty())
    h_ << "; " << c.bounds.colorTieDraws.size() << " draw(s) with a colour tie, not compared";
  if (!c.bounds.derivation.empty()) h_ << "<br><span class=\"muted\">" << esc(c.bounds.derivation) << "</span>";
  h_ << "</p>\n";
  if (!c.cmp.notes.empty()) {
    h_ << "<ul class=\"notes\">";
    for (const std::string& n : c.cmp.notes) h_ << "<li>" << esc(n) << "</li>";
    h_ << "</ul>\n";
  }
}

void Page::case_stats(const CaseResult& c) {
  if (!c.cmp.haveImageStats) return;
  const CompareResult& s = c.cmp;
  h_ << "<h4>Image statistics</h4><table class=\"kv stats\"><tbody><tr><th>max error</th><td>" << num(s.maxError, 4)
     << " /255 at (" << s.maxX << ", " << s.maxY << ")</td></tr><tr><th>mean / RMS</th><td>" << num(s.meanError, 4)
     << " / " << num(s.rmsError, 4) << " /255</td></tr><tr><th>PSNR</th><td>" << num(s.psnr, 4)
     << " dB</td></tr><tr><th>failing pixels</th><td>" << s.failingPixels << "</td></tr><tr><th>NaN pixels</th><td>"
     << s.nanPixels << "</td></tr></tbody></table>\n";
}

void Page::case_vertices(const CaseResult& c) {
  if (c.cmp.rows.empty()) return;
  const std::vector<VertexRow> rows = failing_first(c.cmp.rows);
  const int limit = c.verdict == Verdict::Pass ? o_.maxPassVertexRows : o_.maxVertexRows;
  const size_t shown = std::min(rows.size(), static_cast<size_t>(std::max(limit, 0)));
  h_ << "<h4>Vertices <span class=\"muted\">(failing rows first; " << shown << " of " << rows.size()
     << " values)</span></h4><div class=\"scroll\"><table class=\"grid vertices\"><thead><tr><th>prim</th>"
     << "<th>vert</th><th>field</th><th>reference</th><th>actual</th><th>difference</th><th>bound</th>"
     << "<th>margin</th></tr></thead><tbody>\n";
  for (size_t k = 0; k < shown; ++k) {
    const VertexRow& v = rows[k];
    h_ << "<tr class=\"" << (v.pass ? "ok" : "bad") << "\"><td>" << v.prim << "</td><td>" << v.vert << "</td><td>"
       << esc(v.field) << "</td><td class=\"num\">" << num(v.ref, 9) << "</td><td class=\"num\">" << num(v.actual, 9)
       << "</td><td class=\"num\">" << num(v.diff, 4) << "</td><td class=\"num\">" << num(v.bound, 4)
       << "</td><td class=\"num\">" << num(v.margin, 4) << "</td></tr>\n";
  }
  h_ << "</tbody></table></div>\n";
}

void Page::case_text(const CaseResult& c) {
  h_ << "<h4>Case text <span class=\"muted\">" << esc(c.file) << "</span></h4>";
  const std::string where = locate(c.file, o_.baseDir);
  const auto text = where.empty() ? std::nullopt : read_bytes(where);
  if (!text) {
    h_ << "<p class=\"muted\">case file not found</p>\n";
    return;
  }
  h_ << "<pre class=\"src\">";
  std::istringstream in(*text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const bool directive = line.find_first_not_of(" \t") != std::string::npos && line[line.find_first_not_of(" \t")] == '@';
    h_ << "<span class=\"ln\">" << n << "</span><span" << (directive ? " class=\"dir\"" : "") << ">" << esc(line)
       << "</span>\n";
  }
  h_ << "</pre>\n";
}

}  // namespace

// ---- public ------------------------------------------------------------------------------------

std::string base64_encode(std::string_view bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) o += kAlphabet[(v >> s) & 63];
  }
  const size_t rest = bytes.size() - i;  // 0, 1 or 2 bytes left: pad to a full quantum (§4)
  if (rest) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    o += kAlphabet[(v >> 18) & 63];
    o += kAlphabet[(v >> 12) & 63];
    o += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    o += '=';
  }
  return o;
}

std::string html_escape(std::string_view s) { return escape_markup(s, Markup::Html); }

EmbeddedImage embed_png_file(const std::string& path) {
  EmbeddedImage e;
  if (path.empty()) return e;
  auto bytes = read_bytes(path);
  static const std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
  if (!bytes || bytes->compare(0, kSignature.size(), kSignature) != 0) return e;
  OIIO::Filesystem::IOMemReader mem(bytes->data(), bytes->size());
  auto in = OIIO::ImageInput::open("embedded.png", nullptr, &mem);
  if (!in) {
    (void)OIIO::geterror();  // clear OIIO's global error so it does not surface elsewhere
    return e;
  }
  e.width = in->spec().width;
  e.height = in->spec().height;
  in->close();
  if (e.width <= 0 || e.height <= 0) return EmbeddedImage{};
  e.uri = "data:image/png;base64," + base64_encode(*bytes);
  return e;
}

int zoom_for(int width, int height) {
  const int m = std::max(width, height);
  return m <= 64 ? 8 : m <= 128 ? 4 : m <= 256 ? 2 : 1;
}

std::string report_html(const RunResults& r, const ReportOptions& opt) { return Page(r, opt).build(); }

void write_report_html(const RunResults& r, const std::string& path, const ReportOptions& opt) {
  ReportOptions o = opt;
  if (o.baseDir.empty()) o.baseDir = fs::absolute(path).parent_path().string();
  write_file_atomic(path, report_html(r, o));
}

void resolve_image_paths(RunResults& r, const std::string& resultsDir) {
  std::error_code ec;
  for (CaseResult& c : r.cases)
    for (std::string* p : {&c.refImagePath, &c.actualImagePath, &c.diffImagePath, &c.maskImagePath,
                           &c.variantImagePath})
      if (!p->empty() && fs::path(*p).is_relative() && !fs::exists(*p, ec) && fs::exists(fs::path(resultsDir) / *p, ec))
        *p = (fs::path(resultsDir) / *p).string();
}

RunResults merge_shards(const std::vector<RunResults>& shards) {
  std::set<std::pair<std::string, std::string>> seen;
  for (size_t s = 0; s < shards.size(); ++s)
    for (const CaseResult& c : shards[s].cases)
      if (!seen.emplace(c.caseName, c.backend).second)
        throw std::invalid_argument("merge: " + c.caseName + " [" + c.backend + "] appears twice (again in shard " +
                                    std::to_string(s + 1) + " of " + std::to_string(shards.size()) + ")");
  return merge_results(shards);
}

}  // namespace ff
