// Run records: one CaseResult per (case, backend); results.json (every figure and the
// environment, read back by `ffconform report` and shard merging) and junit.xml for CI.
// Both files are written atomically. Determinism: JSON object keys are sorted, cases keep their
// order, and every timing field is called "seconds" (JUnit's own attribute is "time"), so a test
// can strip them and compare two runs byte for byte.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/judge/compare.h"
#include "harness/judge/deviations.h"
#include "harness/judge/verdict.h"
#include "ref/outputs.h"

namespace ff {

struct CaseResult {
  std::string caseName, file, backend, title;  // caseName: "folder/stem" (Scene::name)
  std::vector<std::string> tags;
  Verdict verdict = Verdict::Fail;
  CompareBounds bounds;    // the tolerances the comparison used
  CompareResult cmp;       // diff image and coverage mask are not stored in JSON (see the PNGs)
  std::string message;     // one line: why this verdict
  int signal = 0;          // the worker's signal for CRASH
  std::string stderrTail;  // the worker's last stderr lines
  std::optional<Deviation> deviation;  // the known-deviation entry that applied, copied
  double seconds = 0;
  std::map<std::string, std::string> info;  // GL_RENDERER, GL_VERSION, GL_SUBPIXEL_BITS, ...
  std::string refImagePath, actualImagePath, diffImagePath, maskImagePath;  // "" when not written
  double diffScale = 0;    // the heatmap's top colour, 1/255 units
  std::string variantImagePath, variantLabel;  // `run --variant`: the named variant's picture (not judged)
};

struct RunResults {
  std::vector<CaseResult> cases;
  std::map<std::string, std::string> environment;  // driver variables, versions, host
  double seconds = 0;
  std::string command;
};

// results.json. Non-finite numbers (an infinite margin, PSNR of identical images, a NaN value)
// are written as the strings "inf", "-inf", "nan" and read back as numbers.
std::string results_to_json(const RunResults& r);
RunResults results_from_json(const std::string& text);  // throws std::runtime_error on bad input
void write_results_json(const RunResults& r, const std::string& path);
RunResults read_results_json(const std::string& path);

// Shards into one run: cases concatenated then ordered by (caseName, backend); environments
// merged (first shard wins a clash); seconds the largest (shards run side by side).
RunResults merge_results(const std::vector<RunResults>& shards);

// junit.xml: one <testcase> per (case, backend); classname = the case's folder ("." for '/'),
// name = "<stem> [<backend>]"; figures as <properties>; FAIL and UNEXPECTED-PASS as <failure>,
// CRASH, TIMEOUT and BAD-OUTPUT as <error>, UNSUPPORTED as <skipped>; KNOWN-DEVIATION passes
// with its section and reason as properties. <system-out> carries the CDash measurement tags
// (TestImage = actual, ValidImage = reference, DifferenceImage2 = heatmap) and GitLab's
// [[ATTACHMENT|path]] for every image written.
std::string results_to_junit(const RunResults& r);
void write_junit_xml(const RunResults& r, const std::string& path);

// Writes <dir>/<stem>.{ref,actual,diff,mask}.png (those that exist: images need pixels, the diff
// needs same-size images, the mask a coverage comparison) and records the paths and the
// heatmap's scale in `c`.
void write_case_images(const Outputs& ref, const Outputs& actual, const std::string& dir, const std::string& stem,
                       CaseResult& c);

}  // namespace ff
