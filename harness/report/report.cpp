#include "harness/report/report.h"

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
#include "harness/report/json_input.h"
#include "harness/report/markup.h"
#include "harness/report/report_assets.h"
#include "harness/report/report_data.h"
#include "harness/report/run_compare.h"
#include "harness/report/severity.h"
#include "harness/report/sha256.h"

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

// A number for JavaScript's parseFloat (data-margin, data-badness), nine significant digits.
std::string js_num(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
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

std::string join(const std::set<std::string>& v, const char* sep) {
  return join(std::vector<std::string>(v.begin(), v.end()), sep);
}

// A JSON value as the text of a <script type="application/json">: "<" written as \u003c so
// nothing in it can close the element or open a comment (HTML §4.12.1.3).
std::string script_json(const json& j) {
  const std::string d = j.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string o;
  o.reserve(d.size());
  for (char ch : d) o += ch == '<' ? std::string("\\u003c") : std::string(1, ch);
  return o;
}

std::string base64_sha256(std::string_view text) {
  const auto h = sha256(text);
  return base64_encode(std::string_view(reinterpret_cast<const char*>(h.data()), h.size()));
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

// ---- the page ----------------------------------------------------------------------------------

struct Counts {
  std::map<Verdict, long> byVerdict;
  long total = 0;
  void add(Verdict v) { ++byVerdict[v], ++total; }
  long of(Verdict v) const {
    auto it = byVerdict.find(v);
    return it == byVerdict.end() ? 0 : it->second;
  }
};

class Page {
 public:
  Page(const RunResults& r, const ReportOptions& o) : r_(r), o_(o), rules_(file_rules(o)) {}
  std::string build();

 private:
  void head(const std::string& script);
  void header();
  void cards();
  void filters();
  void problems(const std::vector<size_t>& order);
  void changes();
  void deviations();
  void rest(const std::vector<size_t>& order);
  void environment();
  void bench();
  void bench_table(const json& j);
  void bench_plot(const json& j, const fs::path& jsonPath);
  void row(size_t i);
  std::string data();

  const RunResults& r_;
  const ReportOptions& o_;
  const FileRules rules_;
  std::ostringstream h_;
};

std::string Page::build() {
  const std::vector<size_t> order = severity_order(r_.cases);
  std::ostringstream body;
  h_ << "<body data-ready=\"0\">\n<header class=\"top\"><h1>" << esc(o_.title) << "</h1>";
  header();
  h_ << "</header>\n<main>\n<section id=\"overview\">\n";
  cards();
  filters();
  problems(order);
  h_ << "</section>\n";
  changes();
  deviations();
  rest(order);
  environment();
  bench();
  h_ << "<section id=\"details\"><h2>Cases</h2>\n<p id=\"focus-note\" class=\"muted\">One case shown. "
     << "<a class=\"goto\" id=\"focus-all\">Show the whole report</a></p>\n<div id=\"panels\"></div></section>\n"
     << "</main>\n<script type=\"application/json\" id=\"report-data\">" << data() << "</script>\n";
  const std::string script = kReportScript;
  h_ << "<script>" << script << "</script>\n</body>\n</html>\n";
  const std::string bodyText = h_.str();
  h_.str("");
  head(script);
  return h_.str() + bodyText;
}

void Page::head(const std::string& script) {
  // The one script by its hash (CSP 3 §8.3): an injected <script> or on* attribute cannot run.
  h_ << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
     << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
     << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
        "style-src 'unsafe-inline'; script-src 'sha256-"
     << base64_sha256(script) << "'\">\n<title>" << esc(o_.title) << "</title>\n<style>\n"
     << kReportStyle << ".magma-bar{background-image:url(" << magma_bar_uri()
     << ");background-size:100% 100%}\n</style>\n</head>\n";
}

void Page::header() {
  std::set<std::string> backends;
  for (const CaseResult& c : r_.cases) backends.insert(c.backend);
  h_ << "<div class=\"sub\"><span>" << r_.cases.size() << " results</span><span>backends: " << esc(join(backends, ", "))
     << "</span><span>" << num(r_.seconds, 4) << " s</span>";
  if (!r_.command.empty()) h_ << "<code>" << esc(r_.command) << "</code>";
  h_ << "</div>";
}

void Page::cards() {
  Counts all;
  for (const CaseResult& c : r_.cases) all.add(c.verdict);
  h_ << "<div class=\"cards\">\n<button class=\"card total\" data-verdict=\"\"><span class=\"n\" id=\"count-total\">"
     << all.total << "</span><span class=\"l\">total</span></button>\n";
  for (Verdict v : verdicts_in_report_order())
    h_ << "<button class=\"card v-" << lower(vname(v)) << (all.of(v) ? "" : " zero") << "\" data-verdict=\"" << vname(v)
       << "\"><span class=\"n\" id=\"count-" << vname(v) << "\">" << all.of(v) << "</span><span class=\"l\">"
       << vname(v) << "</span></button>\n";
  h_ << "</div>\n";
}

void Page::filters() {
  std::set<std::string> folders, tags, backends;
  for (const CaseResult& c : r_.cases) {
    folders.insert(folder_of(c.caseName));
    tags.insert(c.tags.begin(), c.tags.end());
    backends.insert(c.backend);
  }
  auto select = [&](const char* name, const std::set<std::string>& values) {
    h_ << "<label>" << name << " <select id=\"filter-" << name << "\"><option value=\"\">all</option>";
    for (const std::string& v : values) h_ << "<option>" << esc(v) << "</option>";
    h_ << "</select></label>\n";
  };
  h_ << "<div class=\"filters\">\n<label>verdict <select id=\"filter-verdict\"><option value=\"\">all</option>"
     << "<option value=\"problems\">not PASS</option><option value=\"failures\">failures (CI)</option>";
  for (Verdict v : verdicts_in_report_order()) h_ << "<option>" << vname(v) << "</option>";
  h_ << "</select></label>\n";
  select("backend", backends);
  select("folder", folders);
  select("tag", tags);
  h_ << "<label>search <input id=\"filter-text\" type=\"search\" placeholder=\"name, title, message, reason\">"
     << "</label>\n<span class=\"muted\"><span id=\"count-visible\">" << r_.cases.size() << "</span> of "
     << r_.cases.size() << " shown</span></div>\n";
}

constexpr const char* kRowHead =
    "<thead><tr><th>verdict</th><th>case</th><th>backend</th><th>title</th><th>message / reason</th>"
    "<th class=\"sortable\" data-sort=\"badness\" title=\"how badly it failed over all layers: per failed layer 1 + "
    "log10(1 + overshoot in bounds); 0 when every layer passed\">badness</th><th class=\"sortable\" "
    "data-sort=\"margin\" title=\"smallest bound - |difference| over the layers that ran; negative: failed by "
    "that much\">margin</th></tr></thead>";

void Page::problems(const std::vector<size_t>& order) {
  long n = 0;
  for (size_t i : order) n += verdict_is_problem(r_.cases[i].verdict);
  h_ << "<h2>Not PASS <span class=\"muted\">(" << n << "; worst first)</span></h2>\n"
     << "<div class=\"scroll\"><table id=\"problems\" class=\"grid cases\">" << kRowHead << "<tbody>\n";
  for (size_t i : order)
    if (verdict_is_problem(r_.cases[i].verdict)) row(i);
  h_ << "<tr id=\"problems-empty\" class=\"empty-note\"" << (n ? " hidden" : "") << "><td colspan=\"7\">"
     << (n ? "No result matches the filters." : "Every result passed (or is UNSUPPORTED): nothing to show here.")
     << "</td></tr>\n</tbody></table></div>\n";
}

void Page::row(size_t i) {
  const CaseResult& c = r_.cases[i];
  const double m = worst_margin(c), b = badness(c);
  const std::string shown = c.deviation ? c.deviation->reason : c.message;
  h_ << "<tr class=\"case-row\" data-index=\"" << i << "\" data-verdict=\"" << vname(c.verdict) << "\" data-backend=\""
     << esc(c.backend) << "\" data-folder=\"" << esc(folder_of(c.caseName)) << "\" data-tags=\""
     << esc(join(c.tags, " ")) << "\" data-case=\"" << esc(c.caseName) << "\""
     << (verdict_is_failure(c.verdict) ? " data-failure=\"1\"" : "") << " data-rank=\"" << verdict_rank(c.verdict)
     << "\" data-badness=\"" << js_num(b) << "\" data-margin=\"" << js_num(m) << "\"><td><span class=\"badge v-"
     << lower(vname(c.verdict)) << "\">" << vname(c.verdict) << "</span></td><td><a class=\"goto\" data-target=\"case-"
     << i << "\">" << esc(c.caseName) << "</a></td><td>" << esc(c.backend) << "</td><td>" << esc(c.title)
     << "</td><td class=\"msg\">" << esc(shown) << "</td><td class=\"num\">" << (b > 0 ? num(b, 3) : "")
     << "</td><td class=\"num" << (m < 0 ? " bad" : "") << "\">" << (std::isinf(m) && m > 0 ? "—" : num(m, 4))
     << "</td></tr>\n";
}

void Page::changes() {
  if (!o_.baseline) return;
  const RunComparison cmp = compare_runs(*o_.baseline, r_, o_.marginThreshold);
  h_ << "<section id=\"changes\"><h2>Changes against the baseline <span class=\"muted\">(" << cmp.regressions
     << " regression(s), " << cmp.fixes << " fix(es), " << cmp.changed << " changed, " << cmp.margins
     << " margin(s) moved, " << cmp.added << " new, " << cmp.removed << " removed)</span></h2>\n"
     << "<table id=\"changes-table\" class=\"grid\"><thead><tr><th>change</th><th>case</th><th>backend</th>"
     << "<th>before</th><th>now</th><th>margin before</th><th>margin now</th></tr></thead><tbody>\n";
  std::map<std::pair<std::string, std::string>, size_t> index;
  for (size_t i = 0; i < r_.cases.size(); ++i) index[{r_.cases[i].caseName, r_.cases[i].backend}] = i;
  for (const RunChange& ch : cmp.changes) {
    auto it = index.find({ch.caseName, ch.backend});
    h_ << "<tr class=\"change c-" << change_kind_name(ch.kind) << "\"><td>" << change_kind_name(ch.kind) << "</td><td>";
    if (it != index.end())
      h_ << "<a class=\"goto\" data-target=\"case-" << it->second << "\">" << esc(ch.caseName) << "</a>";
    else
      h_ << esc(ch.caseName);
    h_ << "</td><td>" << esc(ch.backend) << "</td><td>" << esc(ch.oldVerdict) << "</td><td>" << esc(ch.newVerdict)
       << "</td><td class=\"num\">" << (ch.oldVerdict.empty() ? "" : num(ch.oldMargin, 4)) << "</td><td class=\"num\">"
       << (ch.newVerdict.empty() ? "" : num(ch.newMargin, 4)) << "</td></tr>\n";
  }
  if (cmp.changes.empty()) h_ << "<tr><td colspan=\"7\" class=\"muted\">no change</td></tr>\n";
  h_ << "</tbody></table></section>\n";
}

// One row per distinct (reason, section): where it applies and where it is listed.
void Page::deviations() {
  struct Group {
    std::set<std::string> backends, listed;
    std::vector<size_t> cases;
  };
  std::map<std::pair<std::string, std::string>, Group> groups;
  for (size_t i = 0; i < r_.cases.size(); ++i) {
    const CaseResult& c = r_.cases[i];
    if (!c.deviation) continue;
    Group& g = groups[{c.deviation->reason, section_text(c.deviation->section)}];
    g.backends.insert(c.backend);
    g.cases.push_back(i);
    g.listed.insert(deviation_file(c.backend) + ":" + std::to_string(c.deviation->line));
  }
  if (groups.empty()) return;
  h_ << "<section id=\"deviations\"><h2>Known deviations <span class=\"muted\">(" << groups.size()
     << " distinct reasons)</span></h2>\n<table id=\"deviation-reasons\" class=\"grid\"><thead><tr><th>reason</th>"
     << "<th>spec</th><th>backends</th><th>cases</th><th>listed at</th></tr></thead><tbody>\n";
  for (auto& [key, g] : groups) {
    h_ << "<tr><td>" << esc(key.first) << "</td><td>" << esc(key.second) << "</td><td>" << esc(join(g.backends, ", "))
       << "</td><td>";
    for (size_t i : g.cases)
      h_ << "<a class=\"goto\" data-target=\"case-" << i << "\">" << esc(r_.cases[i].caseName) << " ["
         << esc(r_.cases[i].backend) << "]</a><br>";
    h_ << "</td><td class=\"files\">" << esc(join(g.listed, "\n")) << "</td></tr>\n";
  }
  h_ << "</tbody></table></section>\n";
}

void Page::rest(const std::vector<size_t>& order) {
  long n = 0;
  for (size_t i : order) n += !verdict_is_problem(r_.cases[i].verdict);
  h_ << "<details id=\"rest\"><summary><h2>PASS and UNSUPPORTED <span class=\"muted\">(" << n
     << ")</span></h2></summary>\n<div class=\"scroll\"><table id=\"rest-table\" class=\"grid cases\">" << kRowHead
     << "<tbody>\n";
  for (size_t i : order)
    if (!verdict_is_problem(r_.cases[i].verdict)) row(i);
  h_ << "</tbody></table></div></details>\n";
}

// One table: a key whose value is the same for every backend has one cell; a key that differs
// shows one cell per backend. The run's own keys named "<backend>.KEY" count as that backend's.
void Page::environment() {
  std::set<std::string> backends;
  for (const CaseResult& c : r_.cases) backends.insert(c.backend);
  std::map<std::string, std::map<std::string, std::set<std::string>>> byKey;  // key -> backend -> values
  std::map<std::string, std::string> common;
  for (const CaseResult& c : r_.cases)
    for (auto& [k, v] : c.info)
      if (k != "backend") byKey[k][c.backend].insert(v);
  for (auto& [k, v] : r_.environment) {
    const size_t dot = k.find('.');
    if (dot != std::string::npos && backends.count(k.substr(0, dot)))
      byKey[k.substr(dot + 1)][k.substr(0, dot)].insert(v);
    else
      common[k] = v;
  }
  std::map<std::string, std::string> same;
  std::map<std::string, std::map<std::string, std::string>> differ;
  for (auto& [k, per] : byKey) {
    std::set<std::string> all;
    for (auto& [b, vals] : per) all.insert(join(vals, " | "));
    if (all.size() == 1 && per.size() == backends.size())
      same[k] = *all.begin();
    else
      for (const std::string& b : backends) differ[k][b] = per.count(b) ? join(per[b], " | ") : "—";
  }
  h_ << "<section id=\"environment\"><h2>Environment</h2>\n<table class=\"grid env\" id=\"env\"><thead><tr><th></th>"
     << "<th colspan=\"" << std::max<size_t>(backends.size(), 1) << "\">all backends</th></tr></thead><tbody>\n";
  for (auto* m : {&common, &same})
    for (auto& [k, v] : *m)
      h_ << "<tr><th>" << esc(k) << "</th><td colspan=\"" << std::max<size_t>(backends.size(), 1) << "\">" << esc(v)
         << "</td></tr>\n";
  if (!differ.empty()) {
    h_ << "<tr class=\"sub\"><th>per backend</th>";
    for (const std::string& b : backends) h_ << "<th>" << esc(b) << "</th>";
    h_ << "</tr>\n";
    for (auto& [k, per] : differ) {
      h_ << "<tr><th>" << esc(k) << "</th>";
      for (auto& [b, v] : per) h_ << "<td>" << esc(v) << "</td>";
      h_ << "</tr>\n";
    }
  }
  h_ << "</tbody></table></section>\n";
}

// ---- bench -------------------------------------------------------------------------------------
// Accepted: Google Benchmark's --benchmark_out JSON ({"benchmarks": [{name, real_time, cpu_time,
// time_unit, counters...}]}) or the suite's own table ({"columns": [...]?, "rows": [{...}]}).
// The plot: "svg" (inline text) or "svgPath" (relative to the JSON, inside its folder), else
// <stem>.svg beside it; shown as an <img> of a data: URI, where SVG runs no script (HTML §4.8.3).

void Page::bench() {
  if (o_.benchJsonPath.empty()) return;
  h_ << "<section id=\"bench\"><h2>Speed and accuracy</h2>\n";
  const auto text = read_bytes(o_.benchJsonPath);
  if (!text) {
    h_ << "<p class=\"muted\">bench results not found: " << esc(o_.benchJsonPath) << "</p></section>\n";
    return;
  }
  const json j = parse_json_bounded(*text, o_.benchJsonPath);
  if (!j.is_object()) throw InputFileError(o_.benchJsonPath + ": bench results are not a JSON object");
  bench_table(j);
  bench_plot(j, o_.benchJsonPath);
  h_ << "</section>\n";
}

std::string cell_text(const json& v) {
  if (v.is_number()) return num(v.get<double>(), 5);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

void Page::bench_table(const json& j) {
  static const std::set<std::string> kSkip = {"run_name",
                                              "run_type",
                                              "repetitions",
                                              "repetition_index",
                                              "threads",
                                              "family_index",
                                              "per_family_instance_index",
                                              "aggregate_unit"};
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
      if (!kSkip.count(it.key()) && std::find(cols.begin(), cols.end(), it.key()) == cols.end())
        cols.push_back(it.key());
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

void Page::bench_plot(const json& j, const fs::path& jsonPath) {
  std::optional<std::string> svg;
  if (j.contains("svg") && j["svg"].is_string()) svg = j["svg"].get<std::string>();
  fs::path file = jsonPath;
  file.replace_extension(".svg");
  if (j.contains("svgPath") && j["svgPath"].is_string())
    file = jsonPath.parent_path() / j["svgPath"].get<std::string>();
  FileRules beside;
  beside.roots = {jsonPath.parent_path().empty() ? "." : jsonPath.parent_path().string()};
  if (!svg) {
    const std::string where = beside.image(file.string());
    if (!where.empty()) svg = read_bytes(where);
  }
  if (!svg) return;
  if (svg->find("<svg") == std::string::npos) {
    h_ << "<p class=\"muted\">bench plot not embedded (not an SVG)</p>\n";
    return;
  }
  h_ << "<div class=\"plot\" id=\"bench-plot\"><img alt=\"bench plot\" src=\"data:image/svg+xml;base64,"
     << base64_encode(*svg) << "\"></div>\n";
}

std::string Page::data() {
  json cases = json::array();
  json texts = json::object();
  Strings strings;
  for (const CaseResult& c : r_.cases) {
    cases.push_back(case_data(c, o_, rules_, strings));
    const std::string key = valid_utf8(c.file);
    if (!c.file.empty() && !texts.contains(key)) {
      const CaseText t = read_case_text(rules_, c.file, o_.maxCaseTextBytes);
      texts[key] = t.found ? json::array({t.text, t.moreLines}) : json(nullptr);
    }
  }
  return script_json({{"cases", cases}, {"texts", texts}, {"strings", strings.list}});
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
    for (std::string* p : {&c.refImagePath, &c.actualImagePath, &c.diffImagePath, &c.maskImagePath, &c.excessImagePath})
      if (!p->empty() && fs::path(*p).is_relative() && !fs::exists(*p, ec) && fs::exists(fs::path(resultsDir) / *p, ec))
        *p = (fs::path(resultsDir) / *p).string();
  for (CaseResult& c : r.cases)
    for (auto& [caption, p] : c.extraImages)
      if (!p.empty() && fs::path(p).is_relative() && !fs::exists(p, ec) && fs::exists(fs::path(resultsDir) / p, ec))
        p = (fs::path(resultsDir) / p).string();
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
