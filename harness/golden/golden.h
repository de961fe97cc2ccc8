// Goldens: the oracle's stored output per case, so a run compares against exact stored values and
// needs no MPFR. `ffconform bless` writes them; a stale golden (case text or reference changed since)
// is detected, never silently used.
//
// Layout: golden/cases/<folder>/<stem>.golden (text) and, when the image has a non-zero pixel,
// golden/cases/<folder>/<stem>.exr (OpenEXR float RGBA, ZIP, top row first as viewers expect).
// Text format (one record per line, every double a C99 hex float, "0"/"1" for 0 and 1):
//   ffconform-golden 4                               (format 3, without clip-w and raster, is read too)
//   case <name>
//   input-hash fnv1a64:<16 hex digits over the case text, then each call's op, enums and float bits>
//   ref-version <kRefVersion>
//   tier <tier>
//   size <w> <h>
//   bounds <color> <position> <depth> <gradient> <clipW>
//   derivation <text to end of line>
//   errors <n> <e1> ... <en>                          (GL error enums, decimal)
//   primitives <n>
//   p <kind 0-3> <drawIndex> <nverts>                  then nverts lines:
//   v <x> <y> <z> <w> <r> <g> <b> <a> <sr> <sg> <sb> <sa>
//   raster <n>                                          then n lines (one per RasterPos, §2.13):
//   r <valid 0|1> <x> <y> <z> <w> <r> <g> <b> <a> <sr> <sg> <sb> <sa> <distance> <|z_e|> <w bound> <distance bound>
//   coverage <nruns>                                    then lines of runs "<class>:<count>" (class 0 MustNot, 1 May, 2
//   Near, 3 Must) writers <nruns>                                     then runs "<n>:<count>": Outputs::writers (0-255)
//   image none | image exr <stem>.exr | image hex <npixels>   then "<x> <y> <r> <g> <b> <a>" lines (hex)
//   end
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/play/ref_context.h"
#include "harness/case/scene.h"
#include "ref/error_model.h"
#include "ref/outputs.h"

namespace ff {

// Bump when the reference's semantics change (any output of any case may move): every golden is
// then stale until re-blessed. Format changes bump kGoldenFormat instead (the history of both is in
// the commit log). Coverage class 2 = Near, 3 = Must.
inline constexpr std::string_view kRefVersion = "3";
inline constexpr int kGoldenFormat = 4;
// Limits on what is read back: the text file's size (a golden of the documented mesh maximum, about
// 790,000 vertices of ~280 bytes, is ~220 MB) and the image side (the parser's @size range).
inline constexpr std::size_t kMaxGoldenBytes = std::size_t{256} << 20;
inline constexpr std::size_t kMaxGoldenSide = 4096;

struct Golden {
  std::string caseName;
  Outputs out;
  ref::ErrorBounds bounds;
  std::string refVersion;
  std::string inputHash;  // "fnv1a64:<hex>" of the case text and its expanded calls
  std::string tier;       // the tier that produced it ("mpfr" for blessed goldens)
};

// FNV-1a 64 of the case text, as written in the golden's header.
std::string case_input_hash(const Scene& s);

std::string golden_dir(const std::string& root);                   // root + "/golden/cases"
std::string golden_path(const std::string& root, const Scene& s);  // golden_dir/<name>.golden

// nullopt when absent; throws std::runtime_error naming the file and line when malformed, when it
// is not a regular file (FIFO, device, folder, dangling link), over kMaxGoldenBytes, or a golden of
// another case. Strict syntax: no BOM, NUL or CR, each key at the start of its line, nothing after
// "end", an EXR only under the golden's own name.
std::optional<Golden> load_golden(const std::string& root, const Scene& s);

// True when the input hash (case text + expanded calls) or kRefVersion differs from what the golden was made from.
bool golden_is_stale(const Golden& g, const Scene& s);
// Why, in words ("case text or its generated calls changed (hash a -> b)", "reference version 1 -> 2"), empty when
// fresh.
std::string golden_staleness(const Golden& g, const Scene& s);

// Writes the golden and its image atomically (harness/base/atomic_file.h): image first, then the text.
void write_golden(const std::string& root, const Scene& s, const RefRun& run);
void write_golden(const std::string& root, const Scene& s, const RefRun& run, Tier tier);

// The text form alone (no image file): for tests and for tools that want to diff goldens.
// `imageRecord` is the image line(s) to embed ("image none", "image exr x.exr", or hex records).
std::string golden_text(const Golden& g, const std::string& imageRecord);
// Parses golden_text (image records "hex" are read into g.out.image; "exr" names are returned in
// exrName). `where` names the source in errors.
Golden parse_golden_text(const std::string& text, const std::string& where, std::string* exrName = nullptr);

// What `ffconform bless` regenerates (tools/cli_bless.cpp parses the command line).
struct BlessOptions {
  std::vector<std::string> files;  // case files, already discovered
  std::string root = ".";          // where golden/cases lives
  Tier tier = Tier::Mpfr;
  int jobs = 2;
  bool staleOnly = false;  // keep goldens that are fresh
};
// Runs the tier over every case (on `jobs` threads) and writes goldens; prints progress and the total
// time. Returns the number of cases that failed.
int bless_cases(const BlessOptions& o);

}  // namespace ff
