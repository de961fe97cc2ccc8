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
  CompareBounds bounds;                // the tolerances the comparison used
  CompareResult cmp;                   // diff image and coverage mask are not stored in JSON (see the PNGs)
  std::string message;                 // one line: why this verdict
  int signal = 0;                      // the worker's signal for CRASH
  std::string stderrTail;              // the worker's last stderr lines
  std::optional<Deviation> deviation;  // the known-deviation entry that applied, copied
  double seconds = 0;
  std::map<std::string, std::string> info;  // GL_RENDERER, GL_VERSION, GL_SUBPIXEL_BITS, ...
  std::string refImagePath, actualImagePath, diffImagePath, maskImagePath;  // "" when not written
  std::string excessImagePath;  // the difference thresholded at the bound (write_excess_mask)
  // Further pictures of the case, shown after the actual image: caption -> path (e.g. a third
  // rendering from another model). Empty for most runs.
  std::map<std::string, std::string> extraImages;
  double diffScale = 0;  // the heatmap's bound (the middle of its palette), 1/255 units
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
// Bad input (not JSON, nested deeper than kMaxJsonDepth, a field of the wrong kind, an unknown
// verdict) throws InputFileError (json_input.h) naming `what`, the file it came from.
RunResults results_from_json(const std::string& text, const std::string& what = "results.json");
void write_results_json(const RunResults& r, const std::string& path);
RunResults read_results_json(const std::string& path);

// Shards into one run: cases concatenated then ordered by (caseName, backend); environments
// merged (first shard wins a clash); seconds the largest (shards run side by side).
RunResults merge_results(const std::vector<RunResults>& shards);

// junit.xml as CI widgets read it: one <testsuite> per backend; <testcase classname="BACKEND.FOLDER"
// (the folder's '/' as '.') name="STEM">. FAIL and UNEXPECTED-PASS are <failure>, CRASH, TIMEOUT,
// BAD-OUTPUT (and any other failure verdict) <error>; KNOWN-DEVIATION is
// <skipped message="known deviation: REASON"/>, UNSUPPORTED <skipped message="unsupported: ...">.
// <properties> only on failures, with the failed layers' figures. <system-out> has GitLab's
// [[ATTACHMENT|path]] lines, the difference heatmap first (GitLab shows only the first), paths
// relative to `junitDir` (the folder the file is written to; GitLab resolves them from there).
std::string results_to_junit(const RunResults& r, const std::string& junitDir = ".");
void write_junit_xml(const RunResults& r, const std::string& path);

// A result's images in attachment order: difference, actual, reference, excess, coverage mask, extras.
std::vector<std::string> case_image_paths(const CaseResult& c);

// CTest/CDash measurement lines for the failing results (verdict_is_failure): one
// <DartMeasurementFile name="DifferenceImage2 CASE [BACKEND]" type="image/png">ABS PATH</...> per
// image (difference, actual as TestImage, reference as ValidImage). Printed on stdout under ctest,
// CDash stores and shows the images.
std::string dart_measurements(const RunResults& r);

// Writes <dir>/<stem>.{ref,actual,diff,excess,mask}.png (those that exist: images need pixels, the
// diff and excess images same-size images, the mask a coverage comparison) and records the paths
// and the heatmap's bound in `c`. The heatmap and the excess mask are scaled against the case's
// pixel-colour bound (c.bounds.pixelColor; one 8-bit step when it is 0). A ':' in `dir` (a backend
// such as "mutant:spot") becomes '-', so the paths work as CI attachments and on every file system.
void write_case_images(const Outputs& ref, const Outputs& actual, const std::string& dir, const std::string& stem,
                       CaseResult& c);

}  // namespace ff
