#include "harness/report/results.h"

#include "harness/report/markup.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>
#include <stdexcept>

#include "harness/base/atomic_file.h"
#include "harness/judge/image_stats.h"

namespace ff {
namespace {

using nlohmann::json;

// ---- numbers: JSON has no inf/NaN -------------------------------------------------------------

json num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double num_of(const json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return NAN;
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
  }
  throw std::runtime_error("results.json: expected a number, got " + j.dump());
}

double num_at(const json& o, const char* key, double dflt = 0) { return o.contains(key) ? num_of(o[key]) : dflt; }

template <class T>
T get_or(const json& o, const char* key, T dflt) {
  return o.contains(key) ? o[key].get<T>() : dflt;
}

// ---- CompareResult <-> JSON --------------------------------------------------------------------

json layer_json(const LayerResult& l) {
  return {{"ran", l.ran}, {"pass", l.pass}, {"summary", l.summary}, {"worstMargin", num(l.worstMargin)},
          {"failures", l.failures}};
}

LayerResult layer_of(const json& j) {
  LayerResult l;
  l.ran = get_or(j, "ran", false);
  l.pass = get_or(j, "pass", true);
  l.summary = get_or<std::string>(j, "summary", "");
  l.worstMargin = num_at(j, "worstMargin", INFINITY);
  l.failures = get_or(j, "failures", 0L);
  return l;
}

// A row is a compact array in the order of kRowColumns (results.json holds tens of thousands).
const std::vector<std::string> kRowColumns{"prim", "vert", "field", "ref", "actual", "diff", "bound", "margin", "pass"};

json row_json(const VertexRow& r) {
  return json::array({r.prim, r.vert, r.field, num(r.ref), num(r.actual), num(r.diff), num(r.bound), num(r.margin),
                      r.pass});
}

VertexRow row_of(const json& j) {
  if (!j.is_array() || j.size() != kRowColumns.size())
    throw std::runtime_error("results.json: a vertex row must be an array of " + std::to_string(kRowColumns.size()));
  return VertexRow{j[0].get<int>(), j[1].get<int>(), j[2].get<std::string>(), num_of(j[3]), num_of(j[4]),
                   num_of(j[5]),    num_of(j[6]),    num_of(j[7]),            j[8].get<bool>()};
}

json compare_json(const CompareResult& c) {
  json rows = json::array();
  for (const VertexRow& r : c.rows) rows.push_back(row_json(r));
  return {{"layers",
           {{"vertices", layer_json(c.vertices)},
            {"coverage", layer_json(c.coverage)},
            {"color", layer_json(c.color)},
            {"image", layer_json(c.image)}}},
          {"stats",
           {{"haveImageStats", c.haveImageStats}, {"maxError", num(c.maxError)}, {"meanError", num(c.meanError)},
            {"rmsError", num(c.rmsError)}, {"psnr", num(c.psnr)}, {"maxX", c.maxX}, {"maxY", c.maxY},
            {"failingPixels", c.failingPixels}, {"nanPixels", c.nanPixels}}},
          {"rowColumns", kRowColumns},
          {"rows", rows},
          {"notes", c.notes}};
}

CompareResult compare_of(const json& j) {
  CompareResult c;
  const json& L = j.at("layers");
  c.vertices = layer_of(L.at("vertices"));
  c.coverage = layer_of(L.at("coverage"));
  c.color = layer_of(L.at("color"));
  c.image = layer_of(L.at("image"));
  const json& s = j.at("stats");
  c.haveImageStats = get_or(s, "haveImageStats", false);
  c.maxError = num_at(s, "maxError"), c.meanError = num_at(s, "meanError"), c.rmsError = num_at(s, "rmsError");
  c.psnr = num_at(s, "psnr");
  c.maxX = get_or(s, "maxX", -1), c.maxY = get_or(s, "maxY", -1);
  c.failingPixels = get_or(s, "failingPixels", 0L), c.nanPixels = get_or(s, "nanPixels", 0L);
  for (const json& r : j.at("rows")) c.rows.push_back(row_of(r));
  c.notes = get_or(j, "notes", std::vector<std::string>{});
  return c;
}

json bounds_json(const CompareBounds& b) {
  return {{"color", num(b.color)}, {"position", num(b.position)}, {"depth", num(b.depth)},
          {"pixelColor", num(b.pixelColor)}, {"derivation", b.derivation}, {"colorTieDraws", b.colorTieDraws}};
}

CompareBounds bounds_of(const json& j) {
  return CompareBounds{num_at(j, "color"), num_at(j, "position"), num_at(j, "depth"), num_at(j, "pixelColor"),
                       get_or<std::string>(j, "derivation", ""), get_or(j, "colorTieDraws", std::vector<int>{})};
}

// ---- CaseResult <-> JSON -----------------------------------------------------------------------

json case_json(const CaseResult& c) {
  json dev = nullptr;
  if (c.deviation)
    dev = {{"rule", c.deviation->rule}, {"section", c.deviation->section}, {"reason", c.deviation->reason},
           {"line", c.deviation->line}};
  return {{"case", c.caseName},
          {"file", c.file},
          {"backend", c.backend},
          {"title", c.title},
          {"tags", c.tags},
          {"verdict", std::string(verdict_name(c.verdict))},
          {"bounds", bounds_json(c.bounds)},
          {"compare", compare_json(c.cmp)},
          {"message", c.message},
          {"signal", c.signal},
          {"stderrTail", c.stderrTail},
          {"deviation", dev},
          {"seconds", num(c.seconds)},
          {"info", c.info},
          {"images",
           {{"ref", c.refImagePath}, {"actual", c.actualImagePath}, {"diff", c.diffImagePath},
            {"mask", c.maskImagePath}, {"diffScale", num(c.diffScale)}, {"variant", c.variantImagePath},
            {"variantLabel", c.variantLabel}}}};
}

CaseResult case_of(const json& j) {
  CaseResult c;
  c.caseName = j.at("case").get<std::string>();
  c.file = get_or<std::string>(j, "file", "");
  c.backend = j.at("backend").get<std::string>();
  c.title = get_or<std::string>(j, "title", "");
  c.tags = get_or(j, "tags", std::vector<std::string>{});
  const std::string v = j.at("verdict").get<std::string>();
  auto verdict = verdict_from_name(v);
  if (!verdict) throw std::runtime_error("results.json: unknown verdict '" + v + "' for " + c.caseName);
  c.verdict = *verdict;
  if (j.contains("bounds")) c.bounds = bounds_of(j["bounds"]);
  if (j.contains("compare")) c.cmp = compare_of(j["compare"]);
  c.message = get_or<std::string>(j, "message", "");
  c.signal = get_or(j, "signal", 0);
  c.stderrTail = get_or<std::string>(j, "stderrTail", "");
  if (j.contains("deviation") && !j["deviation"].is_null()) {
    const json& d = j["deviation"];
    c.deviation = Deviation{d.at(d.contains("rule") ? "rule" : "case").get<std::string>(), d.at("section").get<std::string>(),
                            d.at("reason").get<std::string>(), get_or(d, "line", 0)};
  }
  c.seconds = num_at(j, "seconds");
  c.info = get_or(j, "info", std::map<std::string, std::string>{});
  if (j.contains("images")) {
    const json& im = j["images"];
    c.refImagePath = get_or<std::string>(im, "ref", "");
    c.actualImagePath = get_or<std::string>(im, "actual", "");
    c.diffImagePath = get_or<std::string>(im, "diff", "");
    c.maskImagePath = get_or<std::string>(im, "mask", "");
    c.diffScale = num_at(im, "diffScale");
    c.variantImagePath = get_or<std::string>(im, "variant", "");
    c.variantLabel = get_or<std::string>(im, "variantLabel", "");
  }
  return c;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// ---- XML ---------------------------------------------------------------------------------------

std::string xml_escape(const std::string& s) { return escape_markup(s, Markup::Xml); }

// Shortest text that reads back as the same double; "inf", "-inf", "nan" for the rest.
std::string num_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void property(std::ostringstream& x, const std::string& name, const std::string& value) {
  x << "        <property name=\"" << xml_escape(name) << "\" value=\"" << xml_escape(value) << "\"/>\n";
}

std::string folder_of(const std::string& caseName) {
  size_t p = caseName.rfind('/');
  if (p == std::string::npos) return "cases";
  std::string f = caseName.substr(0, p);
  std::replace(f.begin(), f.end(), '/', '.');
  return f;
}

std::string stem_of(const std::string& caseName) {
  size_t p = caseName.rfind('/');
  return p == std::string::npos ? caseName : caseName.substr(p + 1);
}

void layer_properties(std::ostringstream& x, const char* name, const LayerResult& l) {
  if (!l.ran) return;
  const std::string p = std::string(name) + ".";
  property(x, p + "pass", l.pass ? "true" : "false");
  property(x, p + "failures", std::to_string(l.failures));
  property(x, p + "worstMargin", num_text(l.worstMargin));
  property(x, p + "summary", l.summary);
}

void case_properties(std::ostringstream& x, const CaseResult& c) {
  x << "      <properties>\n";
  property(x, "verdict", std::string(verdict_name(c.verdict)));
  property(x, "backend", c.backend);
  layer_properties(x, "vertices", c.cmp.vertices);
  layer_properties(x, "coverage", c.cmp.coverage);
  layer_properties(x, "color", c.cmp.color);
  layer_properties(x, "image", c.cmp.image);
  if (c.cmp.haveImageStats) {
    property(x, "maxError", num_text(c.cmp.maxError));
    property(x, "meanError", num_text(c.cmp.meanError));
    property(x, "rmsError", num_text(c.cmp.rmsError));
    property(x, "psnr", num_text(c.cmp.psnr));
    property(x, "maxX", std::to_string(c.cmp.maxX));
    property(x, "maxY", std::to_string(c.cmp.maxY));
    property(x, "failingPixels", std::to_string(c.cmp.failingPixels));
  }
  property(x, "bounds.color", num_text(c.bounds.color));
  property(x, "bounds.position", num_text(c.bounds.position));
  property(x, "bounds.depth", num_text(c.bounds.depth));
  property(x, "bounds.pixelColor", num_text(c.bounds.pixelColor));
  if (!c.bounds.derivation.empty()) property(x, "bounds.derivation", c.bounds.derivation);
  if (c.deviation) {
    property(x, "deviation.section", c.deviation->section);
    property(x, "deviation.reason", c.deviation->reason);
  }
  for (auto& [k, v] : c.info) property(x, "info." + k, v);
  x << "      </properties>\n";
}

// What a reader of a failure needs: the message, each layer's summary, the failing values.
std::string failure_text(const CaseResult& c) {
  std::ostringstream t;
  if (!c.message.empty()) t << c.message << "\n";
  const std::pair<const char*, const LayerResult*> layers[] = {
      {"vertices", &c.cmp.vertices}, {"coverage", &c.cmp.coverage}, {"color", &c.cmp.color}, {"image", &c.cmp.image}};
  for (auto& [name, l] : layers)
    if (l->ran) t << name << ": " << (l->pass ? "pass" : "FAIL") << ": " << l->summary << "\n";
  int shown = 0;
  for (const VertexRow& r : failing_first(c.cmp.rows)) {
    if (r.pass || shown++ == 20) break;
    t << "  prim " << r.prim << " vert " << r.vert << " " << r.field << ": ref " << num_text(r.ref) << " GL "
      << num_text(r.actual) << " diff " << num_text(r.diff) << " bound " << num_text(r.bound) << " margin "
      << num_text(r.margin) << "\n";
  }
  if (c.signal) t << "signal " << c.signal << "\n";
  return t.str();
}

std::string system_out(const CaseResult& c) {
  std::ostringstream o;
  o << verdict_name(c.verdict) << " " << c.caseName << " [" << c.backend << "]\n";
  for (const std::string& n : c.cmp.notes) o << "note: " << n << "\n";
  if (c.deviation) o << "known deviation: " << c.deviation->section << ": " << c.deviation->reason << "\n";
  auto dart = [&](const char* name, const std::string& path) {
    if (!path.empty())
      o << "<DartMeasurementFile name=\"" << name << "\" type=\"image/png\">" << path << "</DartMeasurementFile>\n";
  };
  dart("TestImage", c.actualImagePath);
  dart("ValidImage", c.refImagePath);
  dart("DifferenceImage2", c.diffImagePath);
  for (const std::string* p : {&c.refImagePath, &c.actualImagePath, &c.diffImagePath, &c.maskImagePath,
                               &c.variantImagePath})
    if (!p->empty()) o << "[[ATTACHMENT|" << *p << "]]\n";
  return o.str();
}

void outcome_element(std::ostringstream& x, const CaseResult& c) {
  const std::string type(verdict_name(c.verdict));
  const std::string msg = c.message.empty() ? type : c.message;
  switch (c.verdict) {
    case Verdict::Fail:
    case Verdict::UnexpectedPass:
      x << "      <failure type=\"" << type << "\" message=\"" << xml_escape(msg) << "\">"
        << xml_escape(failure_text(c)) << "</failure>\n";
      break;
    case Verdict::Crash:
    case Verdict::Timeout:
    case Verdict::BadOutput:
    case Verdict::ResourceLimit:
      x << "      <error type=\"" << type << "\" message=\"" << xml_escape(msg) << "\">"
        << xml_escape(failure_text(c)) << "</error>\n";
      break;
    case Verdict::Unsupported: x << "      <skipped message=\"" << xml_escape(msg) << "\"/>\n"; break;
    case Verdict::QualityWarning:
      x << "      <system-err>" << xml_escape("QUALITY-WARNING: " + msg) << "</system-err>\n";
      break;
    case Verdict::Pass:
    case Verdict::KnownDeviation: break;
  }
}

void testcase(std::ostringstream& x, const CaseResult& c) {
  x << "    <testcase classname=\"" << xml_escape(folder_of(c.caseName)) << "\" name=\""
    << xml_escape(stem_of(c.caseName) + " [" + c.backend + "]") << "\" file=\"" << xml_escape(c.file)
    << "\" time=\"" << num_text(c.seconds) << "\">\n";
  case_properties(x, c);
  outcome_element(x, c);
  x << "      <system-out>" << xml_escape(system_out(c)) << "</system-out>\n";
  if (!c.stderrTail.empty()) x << "      <system-err>" << xml_escape(c.stderrTail) << "</system-err>\n";
  x << "    </testcase>\n";
}

}  // namespace

// Compact JSON, one case per line (greppable, diffable, a tenth of the indented size); keys sorted
// ("cases" sorts first, so splicing it in front keeps the order).
std::string results_to_json(const RunResults& r) {
  std::map<std::string, long> counts;
  for (const CaseResult& c : r.cases) ++counts[std::string(verdict_name(c.verdict))];
  json rest = {{"schema", "ffconform-results/1"}, {"command", r.command}, {"environment", r.environment},
               {"seconds", num(r.seconds)},         {"counts", counts}};
  // Invalid UTF-8 (a driver's stderr) is replaced, not thrown on.
  auto dump = [](const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); };
  std::string out = "{\"cases\":[";
  for (size_t i = 0; i < r.cases.size(); ++i) out += (i ? ",\n" : "\n") + dump(case_json(r.cases[i]));
  return out + "\n]," + dump(rest).substr(1) + "\n";
}

RunResults results_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(std::string("results.json: ") + e.what());
  }
  try {
    RunResults r;
    r.command = get_or<std::string>(j, "command", "");
    r.environment = get_or(j, "environment", std::map<std::string, std::string>{});
    r.seconds = num_at(j, "seconds");
    for (const json& c : j.at("cases")) r.cases.push_back(case_of(c));
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("results.json: ") + e.what());
  }
}

void write_results_json(const RunResults& r, const std::string& path) { write_file_atomic(path, results_to_json(r)); }

RunResults read_results_json(const std::string& path) {
  try {
    return results_from_json(read_file(path));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

RunResults merge_results(const std::vector<RunResults>& shards) {
  RunResults m;
  for (const RunResults& s : shards) {
    m.cases.insert(m.cases.end(), s.cases.begin(), s.cases.end());
    m.environment.insert(s.environment.begin(), s.environment.end());
    m.seconds = std::max(m.seconds, s.seconds);
    if (m.command.empty()) m.command = s.command;
  }
  std::stable_sort(m.cases.begin(), m.cases.end(), [](const CaseResult& a, const CaseResult& b) {
    return std::tie(a.caseName, a.backend) < std::tie(b.caseName, b.backend);
  });
  return m;
}

std::string results_to_junit(const RunResults& r) {
  long failures = 0, errors = 0, skipped = 0;
  for (const CaseResult& c : r.cases) {
    failures += c.verdict == Verdict::Fail || c.verdict == Verdict::UnexpectedPass;
    errors += c.verdict == Verdict::Crash || c.verdict == Verdict::Timeout || c.verdict == Verdict::BadOutput ||
              c.verdict == Verdict::ResourceLimit;
    skipped += c.verdict == Verdict::Unsupported;
  }
  std::ostringstream counts;
  counts << "tests=\"" << r.cases.size() << "\" failures=\"" << failures << "\" errors=\"" << errors
         << "\" skipped=\"" << skipped << "\" time=\"" << num_text(r.seconds) << "\"";
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"ffconform\" " << counts.str() << ">\n";
  x << "  <testsuite name=\"ffconform\" " << counts.str() << ">\n";
  x << "    <properties>\n";
  for (auto& [k, v] : r.environment)
    x << "      <property name=\"" << xml_escape("env." + k) << "\" value=\"" << xml_escape(v) << "\"/>\n";
  if (!r.command.empty()) x << "      <property name=\"command\" value=\"" << xml_escape(r.command) << "\"/>\n";
  x << "    </properties>\n";
  for (const CaseResult& c : r.cases) testcase(x, c);
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

void write_junit_xml(const RunResults& r, const std::string& path) { write_file_atomic(path, results_to_junit(r)); }

void write_case_images(const Outputs& ref, const Outputs& actual, const std::string& dir, const std::string& stem,
                       CaseResult& c) {
  std::filesystem::create_directories(dir);
  const std::string base = (std::filesystem::path(dir) / stem).string();
  if (has_pixels(ref.image)) write_png(ref.image, c.refImagePath = base + ".ref.png");
  if (has_pixels(actual.image)) write_png(actual.image, c.actualImagePath = base + ".actual.png");
  if (has_pixels(c.cmp.diff)) c.diffScale = 255.0 * write_diff_heatmap(c.cmp.diff, c.diffImagePath = base + ".diff.png");
  if (!c.cmp.coverageMask.empty() && has_pixels(ref.image) &&
      c.cmp.coverageMask.size() == static_cast<size_t>(ref.image.width) * ref.image.height)
    write_coverage_mask(c.cmp.coverageMask, ref.image.width, ref.image.height, c.maskImagePath = base + ".mask.png");
}

}  // namespace ff
