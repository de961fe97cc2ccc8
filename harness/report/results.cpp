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
#include "harness/report/json_input.h"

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
  return {{"ran", l.ran},
          {"pass", l.pass},
          {"summary", l.summary},
          {"worstMargin", num(l.worstMargin)},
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
  return json::array(
      {r.prim, r.vert, r.field, num(r.ref), num(r.actual), num(r.diff), num(r.bound), num(r.margin), r.pass});
}

VertexRow row_of(const json& j) {
  if (!j.is_array() || j.size() != kRowColumns.size())
    throw std::runtime_error("results.json: a vertex row must be an array of " + std::to_string(kRowColumns.size()));
  return VertexRow{j[0].get<int>(), j[1].get<int>(), j[2].get<std::string>(), num_of(j[3]), num_of(j[4]), num_of(j[5]),
                   num_of(j[6]),    num_of(j[7]),    j[8].get<bool>()};
}

json compare_json(const CompareResult& c) {
  json rows = json::array();
  for (const VertexRow& r : c.rows) rows.push_back(row_json(r));
  return {{"layers",
           {{"vertices", layer_json(c.vertices)},
            {"coverage", layer_json(c.coverage)},
            {"color", layer_json(c.color)},
            {"image", layer_json(c.image)},
            {"rasterpos", layer_json(c.rasterPos)},
            {"feedback", layer_json(c.feedback)}}},
          {"stats",
           {{"haveImageStats", c.haveImageStats},
            {"maxError", num(c.maxError)},
            {"meanError", num(c.meanError)},
            {"rmsError", num(c.rmsError)},
            {"psnr", num(c.psnr)},
            {"maxX", c.maxX},
            {"maxY", c.maxY},
            {"failingPixels", c.failingPixels},
            {"nanPixels", c.nanPixels}}},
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
  if (L.contains("rasterpos")) c.rasterPos = layer_of(L.at("rasterpos"));  // older results.json have neither
  if (L.contains("feedback")) c.feedback = layer_of(L.at("feedback"));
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
  return {{"color", num(b.color)},      {"position", num(b.position)},
          {"depth", num(b.depth)},      {"pixelColor", num(b.pixelColor)},
          {"derivation", b.derivation}, {"colorTieDraws", b.colorTieDraws},
          {"clipW", num(b.clipW)}};
}

CompareBounds bounds_of(const json& j) {
  return CompareBounds{num_at(j, "color"),
                       num_at(j, "position"),
                       num_at(j, "depth"),
                       num_at(j, "pixelColor"),
                       get_or<std::string>(j, "derivation", ""),
                       get_or(j, "colorTieDraws", std::vector<int>{}),
                       j.contains("clipW") ? num_at(j, "clipW") : 0.0};
}

// ---- CaseResult <-> JSON -----------------------------------------------------------------------

json case_json(const CaseResult& c) {
  json dev = nullptr;
  if (c.deviation)
    dev = {{"rule", c.deviation->rule},
           {"section", c.deviation->section},
           {"reason", c.deviation->reason},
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
           {{"ref", c.refImagePath},
            {"actual", c.actualImagePath},
            {"diff", c.diffImagePath},
            {"mask", c.maskImagePath},
            {"excess", c.excessImagePath},
            {"extra", c.extraImages},
            {"diffScale", num(c.diffScale)}}}};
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
    c.deviation =
        Deviation{d.at(d.contains("rule") ? "rule" : "case").get<std::string>(), d.at("section").get<std::string>(),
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
    c.excessImagePath = get_or<std::string>(im, "excess", "");
    c.extraImages = get_or(im, "extra", std::map<std::string, std::string>{});
    c.diffScale = num_at(im, "diffScale");
  }
  return c;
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

// "backend.folder" with the folder's '/' as '.', so Jenkins and GitLab group by backend first.
std::string classname_of(const CaseResult& c) {
  size_t p = c.caseName.rfind('/');
  std::string f = p == std::string::npos ? "cases" : c.caseName.substr(0, p);
  std::replace(f.begin(), f.end(), '/', '.');
  std::string b = c.backend;
  std::replace(b.begin(), b.end(), '.', '-');
  return b + "." + f;
}

std::string stem_of(const std::string& caseName) {
  size_t p = caseName.rfind('/');
  return p == std::string::npos ? caseName : caseName.substr(p + 1);
}

// Only a failure's figures: per failed layer its count and worst margin, the image statistics
// when the image differs, and the bounds they were judged against. PASS and skipped results get none.
void case_properties(std::ostringstream& x, const CaseResult& c) {
  if (!verdict_is_failure(c.verdict)) return;
  std::ostringstream p;
  const std::pair<const char*, const LayerResult*> layers[] = {
      {"vertices", &c.cmp.vertices}, {"coverage", &c.cmp.coverage},   {"color", &c.cmp.color},
      {"image", &c.cmp.image},       {"rasterpos", &c.cmp.rasterPos}, {"feedback", &c.cmp.feedback}};
  bool anyFailed = false;
  for (auto& [name, l] : layers)
    if (l->ran && !l->pass) {
      anyFailed = true;
      property(p, std::string(name) + ".failures", std::to_string(l->failures));
      property(p, std::string(name) + ".worstMargin", num_text(l->worstMargin));
    }
  if (c.cmp.haveImageStats && c.cmp.failingPixels > 0) {
    property(p, "maxError", num_text(c.cmp.maxError));
    property(p, "maxX", std::to_string(c.cmp.maxX));
    property(p, "maxY", std::to_string(c.cmp.maxY));
    property(p, "failingPixels", std::to_string(c.cmp.failingPixels));
  }
  if (anyFailed) {
    property(p, "bounds.color", num_text(c.bounds.color));
    property(p, "bounds.position", num_text(c.bounds.position));
    property(p, "bounds.pixelColor", num_text(c.bounds.pixelColor));
  }
  if (c.signal) property(p, "signal", std::to_string(c.signal));
  if (!p.str().empty()) x << "      <properties>\n" << p.str() << "      </properties>\n";
}

// What a reader of a failure needs: the message, each layer's summary, the failing values.
std::string failure_text(const CaseResult& c) {
  std::ostringstream t;
  if (!c.message.empty()) t << c.message << "\n";
  const std::pair<const char*, const LayerResult*> layers[] = {
      {"vertices", &c.cmp.vertices}, {"coverage", &c.cmp.coverage},   {"color", &c.cmp.color},
      {"image", &c.cmp.image},       {"rasterpos", &c.cmp.rasterPos}, {"feedback", &c.cmp.feedback}};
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

// A path as an attachment: relative to the JUnit file's folder (GitLab resolves it from there).
std::string attachment_path(const std::string& path, const std::string& junitDir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  const fs::path base = fs::absolute(junitDir.empty() ? "." : junitDir, ec);
  const fs::path rel = abs.lexically_normal().lexically_relative(base.lexically_normal());
  return rel.empty() ? path : rel.generic_string();
}

std::string system_out(const CaseResult& c, const std::string& junitDir) {
  std::ostringstream o;
  o << verdict_name(c.verdict) << " " << c.caseName << " [" << c.backend << "]\n";
  for (const std::string& n : c.cmp.notes) o << "note: " << n << "\n";
  if (c.deviation) o << "known deviation: " << c.deviation->section << ": " << c.deviation->reason << "\n";
  for (const std::string& p : case_image_paths(c)) o << "[[ATTACHMENT|" << attachment_path(p, junitDir) << "]]\n";
  return o.str();
}

void outcome_element(std::ostringstream& x, const CaseResult& c) {
  const std::string type(verdict_name(c.verdict));
  const std::string msg = c.message.empty() ? type : c.message;
  if (verdict_is_failure(c.verdict)) {
    // FAIL and UNEXPECTED-PASS: the implementation's answer is wrong; the rest: it gave none.
    const bool wrong = c.verdict == Verdict::Fail || c.verdict == Verdict::UnexpectedPass;
    const char* tag = wrong ? "failure" : "error";
    x << "      <" << tag << " type=\"" << type << "\" message=\"" << xml_escape(msg) << "\">"
      << xml_escape(failure_text(c)) << "</" << tag << ">\n";
  } else if (c.verdict == Verdict::KnownDeviation) {
    const std::string reason = c.deviation ? c.deviation->reason : c.message;
    x << "      <skipped message=\"" << xml_escape("known deviation: " + reason) << "\"/>\n";
  } else if (c.verdict == Verdict::Unsupported) {
    x << "      <skipped message=\"" << xml_escape("unsupported: " + msg) << "\"/>\n";
  }
}

void testcase(std::ostringstream& x, const CaseResult& c, const std::string& junitDir) {
  x << "    <testcase classname=\"" << xml_escape(classname_of(c)) << "\" name=\"" << xml_escape(stem_of(c.caseName))
    << "\" file=\"" << xml_escape(c.file) << "\" time=\"" << num_text(c.seconds) << "\">\n";
  case_properties(x, c);
  outcome_element(x, c);
  x << "      <system-out>" << xml_escape(system_out(c, junitDir)) << "</system-out>\n";
  if (!c.stderrTail.empty() && verdict_is_failure(c.verdict))
    x << "      <system-err>" << xml_escape(c.stderrTail) << "</system-err>\n";
  if (c.verdict == Verdict::QualityWarning)  // green, but said: beyond the tight bound, within §2.1.1's loose one
    x << "      <system-err>" << xml_escape("QUALITY-WARNING: " + (c.message.empty() ? "" : c.message))
      << "</system-err>\n";
  x << "    </testcase>\n";
}

}  // namespace

// Compact JSON, one case per line (greppable, diffable, a tenth of the indented size); keys sorted
// ("cases" sorts first, so splicing it in front keeps the order).
std::string results_to_json(const RunResults& r) {
  std::map<std::string, long> counts;
  for (const CaseResult& c : r.cases) ++counts[std::string(verdict_name(c.verdict))];
  json rest = {{"schema", "ffconform-results/1"},
               {"command", r.command},
               {"environment", r.environment},
               {"seconds", num(r.seconds)},
               {"counts", counts}};
  // Invalid UTF-8 (a driver's stderr) is replaced, not thrown on.
  auto dump = [](const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); };
  std::string out = "{\"cases\":[";
  for (size_t i = 0; i < r.cases.size(); ++i) out += (i ? ",\n" : "\n") + dump(case_json(r.cases[i]));
  return out + "\n]," + dump(rest).substr(1) + "\n";
}

RunResults results_from_json(const std::string& text, const std::string& what) {
  const json j = parse_json_bounded(text, what);
  try {
    if (!j.is_object()) throw InputFileError(what + ": not a results object");
    RunResults r;
    r.command = get_or<std::string>(j, "command", "");
    r.environment = get_or(j, "environment", std::map<std::string, std::string>{});
    r.seconds = num_at(j, "seconds");
    if (!j.contains("cases") || !j["cases"].is_array()) throw InputFileError(what + ": no \"cases\" array");
    for (const json& c : j["cases"]) {
      if (!c.is_object())
        throw InputFileError(what + ": case " + std::to_string(r.cases.size() + 1) + " is not an object");
      r.cases.push_back(case_of(c));
    }
    return r;
  } catch (const json::exception& e) {
    throw InputFileError(what + ": " + e.what());
  } catch (const std::runtime_error& e) {  // num_of, case_of: a value of the wrong kind
    throw InputFileError(what + ": " + e.what());
  }
}

void write_results_json(const RunResults& r, const std::string& path) { write_file_atomic(path, results_to_json(r)); }

RunResults read_results_json(const std::string& path) { return results_from_json(read_input_file(path), path); }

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

std::vector<std::string> case_image_paths(const CaseResult& c) {
  std::vector<std::string> v;
  for (const std::string* p :
       {&c.diffImagePath, &c.actualImagePath, &c.refImagePath, &c.excessImagePath, &c.maskImagePath})
    if (!p->empty()) v.push_back(*p);
  for (auto& [caption, p] : c.extraImages)
    if (!p.empty()) v.push_back(p);
  return v;
}

std::string results_to_junit(const RunResults& r, const std::string& junitDir) {
  struct Tally {
    long tests = 0, failures = 0, errors = 0, skipped = 0;
    double seconds = 0;
    std::string attrs() const {
      return "tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
             std::to_string(errors) + "\" skipped=\"" + std::to_string(skipped) + "\" time=\"" + num_text(seconds) +
             "\"";
    }
  };
  std::map<std::string, std::vector<const CaseResult*>> byBackend;
  std::map<std::string, Tally> tally;
  Tally all;
  for (const CaseResult& c : r.cases) {
    byBackend[c.backend].push_back(&c);
    for (Tally* t : {&tally[c.backend], &all}) {
      ++t->tests;
      t->failures += c.verdict == Verdict::Fail || c.verdict == Verdict::UnexpectedPass;
      t->errors += verdict_is_failure(c.verdict) && c.verdict != Verdict::Fail && c.verdict != Verdict::UnexpectedPass;
      t->skipped += c.verdict == Verdict::KnownDeviation || c.verdict == Verdict::Unsupported;
      t->seconds += c.seconds;
    }
  }
  all.seconds = r.seconds;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"ffconform\" " << all.attrs() << ">\n";
  for (auto& [backend, cases] : byBackend) {
    x << "  <testsuite name=\"" << xml_escape(backend) << "\" " << tally[backend].attrs() << ">\n";
    for (const CaseResult* c : cases) testcase(x, *c, junitDir);
    x << "  </testsuite>\n";
  }
  x << "</testsuites>\n";
  return x.str();
}

void write_junit_xml(const RunResults& r, const std::string& path) {
  write_file_atomic(path, results_to_junit(r, std::filesystem::path(path).parent_path().string()));
}

std::string dart_measurements(const RunResults& r) {
  std::ostringstream o;
  std::error_code ec;
  for (const CaseResult& c : r.cases) {
    if (!verdict_is_failure(c.verdict)) continue;
    const std::pair<const char*, const std::string*> files[] = {
        {"DifferenceImage2", &c.diffImagePath}, {"TestImage", &c.actualImagePath}, {"ValidImage", &c.refImagePath}};
    for (auto& [name, p] : files)
      if (!p->empty())
        o << "<DartMeasurementFile name=\"" << name << " " << xml_escape(c.caseName + " [" + c.backend + "]")
          << "\" type=\"image/png\">" << xml_escape(std::filesystem::absolute(*p, ec).string())
          << "</DartMeasurementFile>\n";
  }
  return o.str();
}

void write_case_images(const Outputs& ref, const Outputs& actual, const std::string& dir, const std::string& stem,
                       CaseResult& c) {
  std::string safeDir = dir;
  std::replace(safeDir.begin(), safeDir.end(), ':', '-');
  std::filesystem::create_directories(safeDir);
  const std::string base = (std::filesystem::path(safeDir) / stem).string();
  if (has_pixels(ref.image)) write_png(ref.image, c.refImagePath = base + ".ref.png");
  if (has_pixels(actual.image)) write_png(actual.image, c.actualImagePath = base + ".actual.png");
  if (has_pixels(c.cmp.diff)) {
    const double bound = c.bounds.pixelColor;
    c.diffScale = 255.0 * write_diff_heatmap(c.cmp.diff, c.diffImagePath = base + ".diff.png", bound);
    write_excess_mask(c.cmp.diff, c.diffScale / 255.0, c.excessImagePath = base + ".excess.png");
  }
  if (!c.cmp.coverageMask.empty() && has_pixels(ref.image) &&
      c.cmp.coverageMask.size() == static_cast<size_t>(ref.image.width) * ref.image.height)
    write_coverage_mask(c.cmp.coverageMask, ref.image.width, ref.image.height, c.maskImagePath = base + ".mask.png");
}

}  // namespace ff
