#include "harness/report/report_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/judge/deviations.h"
#include "harness/report/markup.h"

namespace ff {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// JSON has no inf/NaN: the page's script reads these strings back (as results.json does). Nine
// significant digits, the panel's widest column (the full figures stay in results.json).
json num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return std::strtod(buf, nullptr);
}

// Text for the page: valid UTF-8 (RFC 3629), so the JSON dump never throws and the browser never
// sees a bad byte. The script inserts it with textContent, never as markup.
json text(const std::string& s) { return valid_utf8(s); }

bool inside(const fs::path& p, const fs::path& root) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q)
    if (q == p.end() || *q != *r) return false;
  return true;
}

// The canonical path of `p` when it is a regular file inside one of `roots`, else "".
std::string contained(const fs::path& p, const std::vector<std::string>& roots) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return "";
  const fs::path c = fs::canonical(p, ec);
  if (ec) return "";
  for (const std::string& root : roots) {
    const fs::path r = fs::canonical(root.empty() ? "." : root, ec);
    if (!ec && inside(c, r)) return c.string();
  }
  return "";
}

std::string find_in(const std::string& path, const std::vector<std::string>& roots,
                    const std::vector<std::string>& allowed) {
  if (path.empty()) return "";
  if (std::string hit = contained(path, allowed); !hit.empty()) return hit;
  if (fs::path(path).is_relative())
    for (const std::string& r : roots)
      if (std::string hit = contained(fs::path(r) / path, allowed); !hit.empty()) return hit;
  return "";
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

json layer(const char* name, const LayerResult& l) {
  return json::array({name, l.pass, l.failures, num(l.worstMargin), text(l.summary)});
}

// An image for the panel: caption, data URI, size, zoom, kind ("ref", "actual", "diff", ...).
void add_image(json& imgs, const std::string& caption, const std::string& kind, const std::string& path,
               const FileRules& rules) {
  if (path.empty()) return;
  const EmbeddedImage e = embed_png_file(rules.image(path));
  json im = {{"cap", text(caption)}, {"kind", kind}};
  if (e.uri.empty()) {
    im["missing"] = text(path);
  } else {
    im["uri"] = e.uri, im["w"] = e.width, im["h"] = e.height, im["z"] = zoom_for(e.width, e.height);
  }
  imgs.push_back(im);
}

}  // namespace

std::string FileRules::image(const std::string& path) const { return find_in(path, roots, roots); }

std::string FileRules::case_text(const std::string& path) const {
  if (fs::path(path).extension() != ".case") return "";
  std::vector<std::string> allowed = roots;
  allowed.insert(allowed.end(), caseRoots.begin(), caseRoots.end());
  return find_in(path, allowed, allowed);
}

FileRules file_rules(const ReportOptions& o) {
  FileRules r;
  r.roots = o.resultRoots;
  if (r.roots.empty()) r.roots.push_back(o.baseDir.empty() ? "." : o.baseDir);
  r.caseRoots = o.caseRoots;
  return r;
}

CaseText read_case_text(const FileRules& rules, const std::string& file, size_t maxBytes) {
  CaseText t;
  const std::string where = rules.case_text(file);
  if (where.empty()) return t;
  std::ifstream f(where, std::ios::binary);
  if (!f) return t;
  t.found = true;
  std::string line;
  while (std::getline(f, line)) {
    if (t.text.size() + line.size() + 1 > maxBytes) {
      ++t.moreLines;
      continue;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    t.text += line + "\n";
  }
  t.text = valid_utf8(t.text);
  return t;
}

int Strings::id(const std::string& s) {
  auto [it, added] = index.emplace(s, static_cast<int>(list.size()));
  if (added) list.push_back(valid_utf8(s));
  return it->second;
}

std::string deviation_file(const std::string& backend) {
  std::string p = deviations_path("", backend);
  return p.rfind("./", 0) == 0 ? p.substr(2) : p;
}

std::string section_text(const std::string& section) {
  return section.find("\xC2\xA7") != std::string::npos ? section : "\xC2\xA7" + section;
}

json case_data(const CaseResult& c, const ReportOptions& o, const FileRules& rules, Strings& strings) {
  json d = {{"n", text(c.caseName)}, {"b", text(c.backend)}, {"v", std::string(verdict_name(c.verdict))},
            {"t", text(c.title)},    {"m", text(c.message)}, {"s", num(c.seconds)}};
  // The file is left out where it is the catalogue's own path for the name (the page derives it).
  if (c.file != "cases/" + c.caseName + ".case") d["f"] = text(c.file);
  json layers = json::array();
  const std::pair<const char*, const LayerResult*> ls[] = {
      {"vertices", &c.cmp.vertices}, {"coverage", &c.cmp.coverage},   {"colour", &c.cmp.color},
      {"image", &c.cmp.image},       {"rasterpos", &c.cmp.rasterPos}, {"feedback", &c.cmp.feedback}};
  for (auto& [name, l] : ls)
    if (l->ran) layers.push_back(layer(name, *l));
  d["layers"] = layers;
  d["bounds"] = json::array({num(c.bounds.color), num(c.bounds.position), num(c.bounds.depth), num(c.bounds.pixelColor),
                             strings.id(c.bounds.derivation)});
  if (c.cmp.haveImageStats)
    d["stats"] = json::array({num(c.cmp.maxError), c.cmp.maxX, c.cmp.maxY, num(c.cmp.meanError), num(c.cmp.rmsError),
                              num(c.cmp.psnr), c.cmp.failingPixels, c.cmp.nanPixels});
  json notes = json::array();
  for (const std::string& s : c.cmp.notes)  // a PASS shows no rows, so the note on how many were kept goes too
    if (!(c.verdict == Verdict::Pass && s.rfind("vertex rows:", 0) == 0)) notes.push_back(text(s));
  if (!notes.empty()) d["notes"] = notes;
  if (c.deviation)
    d["dev"] = {{"section", text(section_text(c.deviation->section))},
                {"reason", text(c.deviation->reason)},
                {"file", text(deviation_file(c.backend))},
                {"line", c.deviation->line}};
  if (c.signal) d["sig"] = std::to_string(c.signal) + " (" + signal_name(c.signal) + ")";
  if (!c.stderrTail.empty()) d["err"] = text(c.stderrTail);
  json imgs = json::array();
  add_image(imgs, "reference", "ref", c.refImagePath, rules);
  add_image(imgs, "actual (" + c.backend + ")", "actual", c.actualImagePath, rules);
  for (auto& [caption, path] : c.extraImages) add_image(imgs, caption, "extra", path, rules);
  add_image(imgs, "difference", "diff", c.diffImagePath, rules);
  add_image(imgs, "beyond the bound", "excess", c.excessImagePath, rules);
  add_image(imgs, "coverage errors", "mask", c.maskImagePath, rules);
  if (!imgs.empty()) d["imgs"] = imgs, d["scale"] = num(c.diffScale);
  if (!c.cmp.rows.empty()) {
    const std::vector<VertexRow> rows = failing_first(c.cmp.rows);
    const int limit = c.verdict == Verdict::Pass             ? o.maxPassVertexRows
                      : c.verdict == Verdict::KnownDeviation ? o.maxKnownVertexRows
                                                             : o.maxVertexRows;
    const size_t shown = std::min(rows.size(), static_cast<size_t>(std::max(limit, 0)));
    json rs = json::array();
    for (size_t k = 0; k < shown; ++k) {
      const VertexRow& v = rows[k];
      rs.push_back(json::array({v.prim, v.vert, text(v.field), num(v.ref), num(v.actual), num(v.diff), num(v.bound),
                                num(v.margin), v.pass}));
    }
    if (!rs.empty()) d["rows"] = rs;
    d["nrows"] = rows.size();
  }
  return d;
}

}  // namespace ff
