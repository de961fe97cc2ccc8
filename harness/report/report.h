// report.html: one self-contained page for a run (results.json's RunResults). Everything is
// inline: CSS, JS, the case PNGs as base64 data: URIs, the magma scale bar, the bench plot as an
// <img> of a data: URI. No network, no external file: the page can be mailed, attached to CI or
// opened offline. The Content-Security-Policy allows the page's one script by its SHA-256 hash,
// so no inline event handler and no other script runs, whatever a results file holds.
//
// Order (docs/report.md): the verdict counts (#count-<VERDICT>, #count-total), the filters, the
// table of non-PASS results (#problems: the page's first <table>), the run comparison (#changes,
// with a baseline), the distinct deviation reasons (#deviation-reasons), the rest collapsed
// (<details id="rest"> with #rest-table: PASS and UNSUPPORTED), the environment (#environment:
// one table, values per backend only where backends differ), the bench, the case panels.
//   - each result is one <tr class="case-row"> (in #problems or #rest-table) with data-index,
//     data-verdict, data-backend, data-folder, data-tags, data-rank (verdict order, 0 worst),
//     data-badness (severity.h), data-margin, data-search (name, title, message, deviation reason,
//     lower case). Filters #filter-verdict ("" all, "problems", "failures", or a verdict),
//     #filter-backend, #filter-folder, #filter-tag, #filter-text read and write the URL hash
//     ("#verdict=FAIL&backend=egl&text=spot&sort=margin"); hidden rows get `hidden`;
//     #count-visible counts the rows shown; #problems-empty says so when no problem row shows.
//     Default order: verdict rank, then badness; "sort=margin" / "sort=-margin" sort by margin.
//   - case panels are rendered by the script from the JSON in <script type="application/json"
//     id="report-data"> (one object per result, each case text once): non-PASS panels at load,
//     a PASS panel when it is opened ("#focus=case-N", or a click on its row). A panel is
//     <details class="case-detail" id="case-N"> with the message, the rerun command
//     (<code class="rerun">), layers, bounds, deviation (section, reason, file:line), crash,
//     images (<img class="case-img">, data-decoded="1" once decoded, data-broken="1" if not;
//     "image missing" boxes), image statistics, vertex rows, the case text.
//   - body[data-ready="1"] once the script has run; body[data-ready-ms] the time it took and
//     body[data-interactive-ms] the time from navigation start to then (performance.now()).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "harness/report/results.h"

namespace ff {

struct ReportOptions {
  std::string title = "ffconform report";
  std::string benchJsonPath;  // optional: the bench's speed/accuracy JSON (+ its SVG plot)
  // Where relative paths in the results (images, case files) are looked up, after the current
  // directory: "" means the folder of the report being written (results.json's folder, usually).
  std::string baseDir;
  int maxVertexRows = 200;         // per case; the rest is counted, not shown (failing rows come first)
  int maxPassVertexRows = 0;       // the same for PASS cases (their worst margins are in the layer lines;
                                   // every kept row is in results.json): keeps the main job's page under 1 MB
  int maxKnownVertexRows = 12;     // the same for KNOWN-DEVIATION (failing rows first: enough to see the
                                   // listed fault; the rule says what it is, results.json has the rest)
  size_t maxCaseTextBytes = 2500;  // per case text (shown once however many results share it)
  // Folders the report may read images from (report_data.h FileRules): the results' own folders.
  // Empty: baseDir alone.
  std::vector<std::string> resultRoots;
  // Folders case texts may also come from (the tree the run read its cases from). Default: the
  // current directory.
  std::vector<std::string> caseRoots{"."};
  // The baseline run for the #changes section (run_compare.h); null: no comparison.
  const RunResults* baseline = nullptr;
  double marginThreshold = 1e-6;  // for the comparison's "margin moved"
};

// The page as a string, and written atomically to `path`.
std::string report_html(const RunResults& r, const ReportOptions& opt = {});
void write_report_html(const RunResults& r, const std::string& path, const ReportOptions& opt = {});

// Shards (results.json files from `--shard i/n` runs) into one run. A (case, backend) that appears
// twice is an error (std::invalid_argument naming it): two shards ran the same case, so the
// split was wrong. Otherwise merge_results (results.h): cases ordered by (case name, backend),
// environments united (first shard wins a clash), seconds the largest (shards run side by side).
RunResults merge_shards(const std::vector<RunResults>& shards);

// For shards read from several folders: each relative image path of `r` that is not found from
// the current directory but is found under `resultsDir` (the folder of the results.json it was
// read from) becomes resultsDir/path, so a merged report finds every shard's images. (Whether the
// report then reads it is FileRules' decision: only inside ReportOptions::resultRoots.)
void resolve_image_paths(RunResults& r, const std::string& resultsDir);

// ---- building blocks, exposed for tests -------------------------------------------------------

// RFC 4648 §4 base64 with '=' padding.
std::string base64_encode(std::string_view bytes);
// Text for HTML element content and double-quoted attribute values: & < > " ' escaped; bytes that
// are not well-formed UTF-8 (RFC 3629) and control characters other than tab/newline become U+FFFD.
std::string html_escape(std::string_view s);
// "data:image/png;base64,..." of the file's bytes when it is a PNG OpenImageIO can open, with its
// size; empty uri when the file is absent or not a readable PNG.
struct EmbeddedImage {
  std::string uri;
  int width = 0, height = 0;
};
EmbeddedImage embed_png_file(const std::string& path);
// Nearest-neighbour zoom for an image of this size: ×8 up to 64 px, ×4 to 128, ×2 to 256, else ×1.
int zoom_for(int width, int height);

}  // namespace ff
