// explore.json and explore.html: what a run found, for people and for scripts.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "harness/explore/explore.h"
#include "harness/report/markup.h"

using nlohmann::json;

namespace ff::explore {
namespace {

json found_json(const Found& f) {
  json j{{"signature", f.sig.name()},
         {"backend", f.sig.backend},
         {"kind", f.sig.kind},
         {"features", describe(f.sig.features)},
         {"firstSignature", f.first.name()},
         {"firstScene", f.firstScene},
         {"firstSeconds", f.firstSeconds},
         {"scenes", f.count},
         {"reduced", f.reduced},
         {"callsBefore", f.callsBefore},
         {"callsAfter", f.callsAfter},
         {"reduceRuns", f.tests},
         {"reduceSeconds", f.reduceSeconds},
         {"differs", f.message},
         {"file", f.file},
         {"case", f.text}};
  j["known"] = f.known ? json{{"case", f.known->caseName}, {"section", f.known->section}} : json(nullptr);
  return j;
}

std::string esc(const std::string& s) { return escape_markup(s, Markup::Html); }

std::string fmt(double v, const char* f = "%.1f") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::string summary_json(const ExploreSummary& s, const ExploreOptions& o) {
  json j;
  j["command"] = o.command;
  j["seed"] = o.seed;
  j["backends"] = o.backends;
  j["jobs"] = o.jobs;
  j["scenes"] = s.scenes;
  j["searchSeconds"] = s.searchSeconds;
  j["totalSeconds"] = s.totalSeconds;
  j["scenesPerSecond"] = s.searchSeconds > 0 ? s.scenes / s.searchSeconds : 0;
  j["nonPassOutcomes"] = s.failingOutcomes;
  j["invalidScenes"] = s.invalidScenes;
  j["invalidExamples"] = s.invalidExamples;
  json fnew = json::array(), fknown = json::array();
  for (const Found& f : s.found) (f.known ? fknown : fnew).push_back(found_json(f));
  j["signaturesNew"] = fnew;
  j["signaturesKnown"] = fknown;
  // Each known deviation class: which found signature rediscovered it first, and when.
  json classes = json::array();
  for (const KnownClass& k : s.knownClasses) {
    json c{{"case", k.caseName}, {"section", k.section}, {"reason", k.reason}, {"signature", k.sig.name()}};
    const Found* first = nullptr;
    for (const Found& f : s.found)
      if (f.known == &k && (!first || f.firstSeconds < first->firstSeconds)) first = &f;
    c["rediscovered"] = first != nullptr;
    if (first) {
      c["bySignature"] = first->sig.name();
      c["afterSeconds"] = first->firstSeconds;
      c["scene"] = first->firstScene;
    }
    classes.push_back(c);
  }
  j["knownClasses"] = classes;
  return j.dump(2) + "\n";
}

std::string summary_html(const ExploreSummary& s, const ExploreOptions& o) {
  std::string h =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>ffconform explore</title><style>"
      "body{font:14px sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
      "padding:3px 6px;vertical-align:top;text-align:left}.new{background:#fdd}.known{background:#dfd}"
      "pre{margin:0;font-size:12px;max-height:24em;overflow:auto}</style></head><body>\n";
  h += "<h1>ffconform explore</h1>\n<p>" + esc(o.command) + "</p>\n<p>seed " + std::to_string(o.seed) + ", " +
       std::to_string(s.scenes) + " scenes in " + fmt(s.searchSeconds) + " s (" +
       fmt(s.searchSeconds > 0 ? s.scenes / s.searchSeconds : 0, "%.2f") + " scenes/s), " +
       std::to_string(s.failingOutcomes) + " non-PASS outcomes, " + std::to_string(s.found.size()) + " signatures; " +
       fmt(s.totalSeconds) + " s with reductions.";
  if (s.invalidScenes) h += " <b>" + std::to_string(s.invalidScenes) + " invalid generated scenes.</b>";
  h += "</p>\n<h2>Known deviation classes</h2>\n<table><tr><th>case</th><th>section</th><th>signature</th>"
       "<th>rediscovered</th></tr>\n";
  for (const KnownClass& k : s.knownClasses) {
    const Found* first = nullptr;
    for (const Found& f : s.found)
      if (f.known == &k && (!first || f.firstSeconds < first->firstSeconds)) first = &f;
    h += "<tr class=\"" + std::string(first ? "known" : "new") + "\"><td>" + esc(k.caseName) + "</td><td>" +
         esc(k.section) + "</td><td>" + esc(k.sig.name()) + "</td><td>" +
         (first ? "after " + fmt(first->firstSeconds) + " s (scene " + std::to_string(first->firstScene) + ")" : "no") +
         "</td></tr>\n";
  }
  h += "</table>\n<h2>Signatures</h2>\n<table><tr><th>signature</th><th>known as</th><th>scenes</th><th>first</th>"
       "<th>calls</th><th>differs</th><th>reduced case</th></tr>\n";
  for (const Found& f : s.found)
    h += "<tr class=\"" + std::string(f.known ? "known" : "new") + "\"><td>" + esc(f.sig.name()) + "</td><td>" +
         (f.known ? esc(f.known->caseName) : "<b>new</b>") + "</td><td>" + std::to_string(f.count) + "</td><td>scene " +
         std::to_string(f.firstScene) + " at " + fmt(f.firstSeconds) + " s</td><td>" + std::to_string(f.callsBefore) +
         " &rarr; " + std::to_string(f.callsAfter) + "</td><td>" + esc(f.message) + "</td><td><pre>" + esc(f.text) +
         "</pre></td></tr>\n";
  h += "</table>\n</body></html>\n";
  return h;
}

}  // namespace ff::explore
