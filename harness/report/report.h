// report.html: one self-contained page for a run (results.json's RunResults). Everything is
// inline: CSS, JS, the case PNGs as base64 data: URIs, the magma scale bar (OpenImageIO's
// color_map, PNG-encoded in memory), the bench's SVG plot. No network, no external file: the page
// can be mailed, attached to CI or opened offline.
//
// What the page holds (ids and attributes are a contract with tests/report_browser_test.sh):
//   - #count-<VERDICT> (e.g. #count-PASS, #count-KNOWN-DEVIATION) and #count-total: verdict counts;
//     per-folder and per-backend count tables; the environment and each backend's GL info;
//   - #cases: one <tr class="case-row"> per (case, backend) with data-verdict, data-folder,
//     data-tags (space-separated), data-backend, data-margin (smallest margin to tolerance over the
//     layers that ran; "-Infinity" for CRASH/TIMEOUT/BAD-OUTPUT without a comparison);
//     filters #filter-verdict, #filter-folder, #filter-tag, #filter-text also read from and write to
//     the URL hash ("report.html#verdict=FAIL&folder=clip&tag=spot"); hidden rows get `hidden`;
//     #count-visible says how many rows show; the margin column header #sort-margin sorts (also
//     "#sort=margin" or "#sort=-margin" in the hash); "#focus=case-N" opens case N and scrolls to it;
//   - one <details class="case-detail" id="case-N"> per case (open unless PASS): message, layers,
//     bounds, known deviation (section, reason), crash (signal, worker's last output), images
//     (reference / actual / difference heatmap + scale bar / coverage mask + legend, zoomed with
//     nearest-neighbour), image statistics, the vertex table (failing rows first), the case text
//     with line numbers. Every embedded <img class="case-img"> gets data-decoded="1" once it has
//     decoded (naturalWidth > 0) or data-broken="1"; an image absent on disk is "image missing".
//   - body[data-ready="1"] once the script has run.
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
  int maxVertexRows = 200;     // per case; the rest is counted, not shown (failing rows come first)
  int maxPassVertexRows = 20;  // the same for PASS cases (they are collapsed; keeps big runs small)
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
// read from) becomes resultsDir/path, so a merged report finds every shard's images.
void resolve_image_paths(RunResults& r, const std::string& resultsDir);

// ---- building blocks, exposed for tests -------------------------------------------------------

// RFC 4648 §4 base64 with '=' padding.
std::string base64_encode(std::string_view bytes);
// Text for HTML element content and double-quoted attribute values: & < > " ' escaped; invalid
// UTF-8 and control characters other than tab/newline replaced by U+FFFD.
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
