// The ffconform command: run, check, bless, bench, report, mutants, list (CLI11; tools/cli_args.h holds
// the value checks). Every subcommand has its own --help; every usage error exits 2.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "harness/base/atomic_file.h"
#include "harness/base/suggest.h"
#include "harness/case/error.h"
#include "harness/case/parser.h"
#include "harness/explore/explore_cli.h"
#include "harness/golden/golden.h"
#include "harness/report/report.h"
#include "harness/report/results.h"
#include "harness/report/run_compare.h"
#include "harness/report/variant_image.h"
#include "harness/run/discover.h"
#include "harness/run/mutants.h"
#include "harness/run/runner.h"
#include "tools/cli_args.h"

#ifndef FFCONFORM_VERSION
#define FFCONFORM_VERSION "0.2"
#endif

namespace {
using namespace ff;
namespace fs = std::filesystem;

constexpr const char* kExitStatus =
    "Exit status: 0 every result PASS, KNOWN-DEVIATION, QUALITY-WARNING (unless --warnings-fail) or UNSUPPORTED "
    "by @requires; 1 failures; 2 usage or input error (bad flag, no such file, bad case file or deviation list, "
    "missing or stale golden); 3 incomplete run (a job died, a worker's answer was lost, results missing, no case "
    "selected, or a requested backend could not run without --allow-unsupported).";

std::string backend_help() {
  return "comma-separated backends (default osmesa,egl): " + join_names(backend_spellings());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// GTEST_SHARD_INDEX / GTEST_TOTAL_SHARDS, as strict as --shard (ctest's sharding sets them).
void shard_from_environment(RunOptions& o) {
  const char* n = std::getenv("GTEST_TOTAL_SHARDS");
  const char* k = std::getenv("GTEST_SHARD_INDEX");
  if (!n && !k) return;
  cli::parse_shard(std::string(k ? k : "0") + "/" + (n ? n : "1"), "GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS", o.shardIndex,
                   o.shardCount);
}

struct RunArgs {
  RunOptions o;
  std::vector<std::string> backends;
  std::string tier = "double", shard, maxMemory;
};

// "4096" (MiB), "512M", "4G" -> bytes; 0 when the text is not such a size.
std::size_t parse_memory(const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  const std::string unit = end ? end : "";
  const double mib = 1024.0 * 1024;
  const double scale = unit.empty() || unit == "M" || unit == "m" ? mib : unit == "G" || unit == "g" ? 1024 * mib : -1;
  if (end == v.c_str() || scale < 0 || !(x >= 1) || x * scale > 1e18) return 0;
  return static_cast<std::size_t>(x * scale);
}

void add_run(CLI::App& app, RunArgs& a) {
  CLI::App* r = app.add_subcommand("run", "run cases against backends and judge them");
  r->footer(kExitStatus);
  r->add_option("cases", a.o.inputs, "case files or folders (default: <root>/cases)")->check(cli::existing_path());
  r->add_option("--backend,--backends", a.backends, backend_help())->delimiter(',')->check(cli::backend_name());
  r->add_option("--out", a.o.outDir, "results.json, junit.xml, report.html, images/ (default: out)");
  r->add_option("-j,--jobs", a.o.jobs, "parallel jobs (processes), default 1")
      ->check(cli::whole_number("jobs", 1, 256));
  r->add_option("--timeout", a.o.timeoutSeconds, "per-case worker timeout in seconds, default 60")
      ->check(cli::seconds(86400));
  r->add_option("--tier", a.tier, "the live reference tier for --live-reference: " + join_names(tier_names()))
      ->check(cli::tier_name_check());
  r->add_option("--max-memory", a.maxMemory,
                "per-case memory limit of every child (the reference's and each backend's), in MiB or with a G/M "
                "suffix; default: physical memory / (2 x jobs), at least 1G; over it: RESOURCE-LIMIT")
      ->check([](const std::string& v) {
        return parse_memory(v) ? std::string() : "--max-memory wants a size such as 4096, 512M or 4G, got '" + v + "'";
      });
  r->add_flag("--isolate", a.o.isolate, "one GL process per case (default: one per backend and job, reused)");
  r->add_flag("--live-reference,--no-golden", a.o.liveReference,
              "compare against the live reference tier; no golden required");
  r->add_option("--shard", a.shard, "run shard I of N (also GTEST_SHARD_INDEX / GTEST_TOTAL_SHARDS)");
  r->add_option("--root", a.o.root, "project root holding cases/ and golden/ (default: found above the cases)")
      ->check(CLI::ExistingDirectory);
  r->add_flag("--require-agreement", a.o.requireAgreement,
              "fail the run when the real-GL backends disagree on a case's verdict");
  r->add_flag("--allow-unsupported", a.o.allowUnsupported,
              "a backend that cannot run does not make the run incomplete");
  r->add_flag("--warnings-fail", a.o.warningsFail, "QUALITY-WARNING counts as a failure");
  r->add_option("--bench-json", a.o.benchJson, "bench results to embed in the report (if the file exists)");
  r->add_flag(
      "--no-report", [&a](std::int64_t) { a.o.writeReport = false; }, "write no report.html");
  r->add_option("--variant", a.o.variant,
                "also draw each case with a named reference variant (phong: per-fragment lighting) beside the "
                "reference and the implementation; never judged")
      ->check([](const std::string& v) {
        try {
          parse_named_variant(v);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      });
  r->add_flag("--quiet", a.o.quiet, "no progress; one line per result that is not PASS, and the summary");
}

int cmd_run(RunArgs& a, int argc, char** argv) {
  a.o.command = "ffconform";
  for (int i = 0; i < argc; ++i) a.o.command += " " + std::string(argv[i]);
  try {
    shard_from_environment(a.o);
    if (!a.shard.empty()) cli::parse_shard(a.shard, "--shard", a.o.shardIndex, a.o.shardCount);
  } catch (const CLI::ValidationError& e) {
    std::fprintf(stderr, "ffconform run: %s\n", e.what());
    return exit_code(ExitStatus::Usage);
  }
  for (const std::string& b : a.backends) a.o.backends.push_back(parse_any_backend(b));
  a.o.tier = parse_tier(a.tier);
  if (!a.maxMemory.empty()) a.o.maxMemoryBytes = parse_memory(a.maxMemory);
  return exit_code(run_cases(a.o));
}

int cmd_check(const std::vector<std::string>& in) {
  int bad = 0;
  const auto files = discover_cases(in.empty() ? std::vector<std::string>{"cases"} : in);
  for (const std::string& f : files) {
    if (std::string why = entry_problem(f); !why.empty()) {  // a loop, FIFO, device, dangling link
      std::fprintf(stderr, "%s: error: %s\n", f.c_str(), why.c_str());
      ++bad;
      continue;
    }
    try {
      parse_case_file(f);
    } catch (const UserError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      ++bad;
    }
  }
  std::fprintf(stderr, "ffconform check: %zu files, %d with errors\n", files.size(), bad);
  if (files.empty()) return exit_code(ExitStatus::Incomplete);
  return bad ? exit_code(ExitStatus::Usage) : 0;
}

int cmd_report(const std::vector<std::string>& inputs, const std::string& out, const std::string& benchJson,
               const std::string& baselinePath) {
  std::vector<RunResults> shards;
  std::vector<std::string> roots;
  ReportOptions ro;
  ro.benchJsonPath = benchJson;
  try {
    for (const std::string& in : inputs) {
      shards.push_back(read_results_json(in));  // a malformed file: an input error, exit 2
      const std::string dir = fs::path(in).parent_path().string();
      resolve_image_paths(shards.back(), dir);
      roots.push_back(dir.empty() ? "." : dir);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform report: %s\n", e.what());
    return exit_code(ExitStatus::Usage);
  }
  RunResults merged;
  std::optional<RunResults> baseline;
  try {
    merged = merge_shards(shards);  // a (case, backend) in two shards is an error
    if (!baselinePath.empty()) baseline = read_results_json(baselinePath);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform report: %s\n", e.what());
    return exit_code(ExitStatus::Usage);
  }
  ro.resultRoots = roots;
  if (baseline) ro.baseline = &*baseline;
  write_report_html(merged, out, ro);
  const fs::path dir = fs::path(out).parent_path();
  if (shards.size() > 1) {
    write_results_json(merged, (dir / "results.merged.json").string());
    write_junit_xml(merged, (dir / "junit.merged.xml").string());
  }
  if (std::getenv("DASHBOARD_TEST_FROM_CTEST")) std::fputs(dart_measurements(merged).c_str(), stdout);
  long failing = 0;
  for (const CaseResult& c : merged.cases) failing += verdict_is_failure(c.verdict);
  std::fprintf(stderr, "ffconform report: %zu results from %zu file(s), %ld failing -> %s\n", merged.cases.size(),
               shards.size(), failing, out.c_str());
  if (merged.cases.empty()) return exit_code(ExitStatus::Incomplete);
  if (baseline) {  // CI gates on "no new failures": a regression is the failure
    const RunComparison cmp = compare_runs(*baseline, merged, ro.marginThreshold);
    std::fputs(comparison_text(cmp).c_str(), stdout);
    return cmp.regressions ? exit_code(ExitStatus::Failures) : 0;
  }
  return failing ? exit_code(ExitStatus::Failures) : 0;
}

int cmd_bless(const std::vector<std::string>& inputs, bool all, BlessOptions o, const std::string& tier) {
  if (inputs.empty() && !all) {
    std::fprintf(stderr, "ffconform bless: name the cases to bless, or --all for the whole catalogue\n");
    return exit_code(ExitStatus::Usage);
  }
  o.tier = parse_tier(tier);
  std::vector<std::string> in = inputs;
  if (all) in.push_back((fs::path(o.root) / "cases").string());
  o.files = discover_cases(in);
  if (o.files.empty()) {
    std::fprintf(stderr, "ffconform bless: no case selected\n");
    return exit_code(ExitStatus::Incomplete);
  }
  return bless_cases(o) ? exit_code(ExitStatus::Failures) : 0;
}

int cmd_mutants(const std::vector<std::string>& inputs, const std::string& out, const std::string& rootFlag) {
  CaseContext ctx;
  std::vector<std::string> files;
  try {
    files = discover_cases(inputs.empty() ? std::vector<std::string>{"cases"} : inputs);
    ctx.root = find_project_root(files, rootFlag);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform mutants: %s\n", e.what());
    return exit_code(ExitStatus::Usage);
  }
  if (files.empty()) {
    std::fprintf(stderr, "ffconform mutants: no case selected\n");
    return exit_code(ExitStatus::Incomplete);
  }
  const MutantTable t = run_mutant_table(files, ctx);
  std::printf("%s\n%s\n%s", t.killTable.c_str(), t.controlTable.c_str(), t.sensitivityTables.c_str());
  if (!out.empty()) {
    try {
      write_file_atomic(out, mutant_table_markdown(t, out, kept_prose(read_text(out), out)));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ffconform mutants: cannot write %s\n", e.what());
      return exit_code(ExitStatus::Usage);
    }
  }
  return t.survivors || t.rejectedControls || t.unexplainedBlind ? exit_code(ExitStatus::Failures) : 0;
}

int cmd_list(const std::vector<std::string>& in) {
  const auto files = discover_cases(in.empty() ? std::vector<std::string>{"cases"} : in);
  int bad = 0;
  for (const std::string& f : files) {
    if (std::string why = entry_problem(f); !why.empty()) {
      std::fprintf(stderr, "%s: error: %s\n", f.c_str(), why.c_str());
      ++bad;
    } else {
      std::printf("%s\t%s\n", scene_name_for(f).c_str(), f.c_str());
    }
  }
  if (files.empty()) return exit_code(ExitStatus::Incomplete);
  return bad ? exit_code(ExitStatus::Usage) : 0;
}

}  // namespace

int ff_main(int argc, char** argv) {
  CLI::App app{
      "ffconform: a conformance suite for OpenGL fixed-function lighting, clipping and point/line "
      "rasterization",
      "ffconform"};
  app.set_version_flag("--version", "ffconform " FFCONFORM_VERSION);
  app.require_subcommand(1, 1);
  app.footer(kExitStatus);

  RunArgs run;
  add_run(app, run);

  std::vector<std::string> checkIn;
  CLI::App* check = app.add_subcommand("check", "parse case files and report errors (file:line:column)");
  check->add_option("cases", checkIn, "case files or folders (default: cases)")->check(cli::existing_path());

  std::vector<std::string> blessIn;
  bool blessAll = false;
  BlessOptions bless;
  std::string blessTier = "mpfr";
  CLI::App* bl = app.add_subcommand("bless", "regenerate goldens from the oracle tier");
  bl->add_option("cases", blessIn, "case files or folders to bless")->check(cli::existing_path());
  bl->add_flag("--all", blessAll, "bless every case under <root>/cases");
  bl->add_option("--tier", blessTier, "tier: " + join_names(tier_names()))->check(cli::tier_name_check());
  bl->add_option("--root", bless.root, "where golden/cases lives (default: .)")->check(CLI::ExistingDirectory);
  bl->add_option("-j,--jobs", bless.jobs, "threads, default 2")->check(cli::whole_number("jobs", 1, 256));
  bl->add_flag("--stale-only", bless.staleOnly, "keep goldens that are fresh");

  BenchOptions bench;
  CLI::App* be = app.add_subcommand("bench", "speed/accuracy table per tier, side by side with Mesa");
  be->add_option("--out", bench.out, "where bench.json and bench.svg go (default: out/bench)");
  be->add_flag("--quick", bench.quick, "shorter timings and smaller scenes");
  be->add_flag(
      "--no-mesa", [&bench](std::int64_t) { bench.mesa = false; }, "skip the Mesa section");

  std::vector<std::string> reportIn;
  std::string reportOut = "report.html", reportBench, reportBaseline;
  CLI::App* rep = app.add_subcommand("report", "merge results.json files (shards) and write one report");
  rep->add_option("results", reportIn, "results.json files")->required()->check(CLI::ExistingFile);
  rep->add_option("--out", reportOut, "the report's path (default: report.html)");
  rep->add_option("--bench-json", reportBench, "bench results to embed")->check(CLI::ExistingFile);
  rep->add_option("--baseline", reportBaseline,
                  "an earlier run's results.json: print the regressions, fixes, new and removed results and moved "
                  "margins; exit 1 on a regression (and only then)")
      ->check(CLI::ExistingFile);

  std::vector<std::string> mutIn;
  std::string mutOut, mutRoot;
  CLI::App* mu = app.add_subcommand("mutants",
                                    "run every mutant reference; print the kill table and the legal "
                                    "controls; exit 1 if a mutant survives or a control fails");
  mu->add_option("cases", mutIn, "case files or folders (default: cases)")->check(cli::existing_path());
  mu->add_option("--out", mutOut, "also write the tables to this Markdown file");
  mu->add_option("--root", mutRoot, "project root (default: found above the cases)")->check(CLI::ExistingDirectory);

  explore::ExploreOptions ex;
  std::vector<std::string> exClassify;
  bool exClassifying = false;
  long exPrint = -1;
  CLI::App* exp =
      app.add_subcommand("explore",
                         "differential random search: generate scenes, judge them as `run` does, reduce the "
                         "first scene of each new signature to DIR/found/<signature>.case");
  exp->footer(kExitStatus);
  exp->add_option("--backend,--backends", ex.backends, backend_help() + " (default osmesa)")
      ->delimiter(',')
      ->check(cli::backend_name());
  exp->add_option("--seconds", ex.seconds, "search this many seconds")->check(cli::seconds(7 * 86400));
  exp->add_option("--scenes", ex.scenes, "exactly scenes 0..N-1 (deterministic per seed)")
      ->check(cli::whole_number("scenes", 1, 1000000000));
  exp->add_option("--seed", ex.seed, "the scene stream (default 1)");
  exp->add_option("--out", ex.outDir, "explore.json, explore.html, found/ (default out/explore)");
  exp->add_option("-j,--jobs", ex.jobs, "parallel search jobs (processes), default 1")
      ->check(cli::whole_number("jobs", 1, 256));
  exp->add_option("--timeout", ex.timeoutSeconds, "per-run worker timeout in seconds, default 10")
      ->check(cli::seconds(86400));
  exp->add_option("--reduce-runs", ex.reduceTests, "oracle runs per reduction at most (default 300)")
      ->check(cli::whole_number("reduce-runs", 1, 1000000));
  exp->add_option("--reduce-seconds", ex.reduceSeconds, "wall clock per reduction (default 120)")
      ->check(cli::seconds(86400));
  exp->add_option("--max-reductions", ex.maxReductions, "new signatures reduced at most (default 40)")
      ->check(cli::whole_number("max-reductions", 0, 1000000));
  exp->add_option("--root", ex.root, "project root holding cases/ and golden/ (default .)")
      ->check(CLI::ExistingDirectory);
  exp->add_flag("--quiet", ex.quiet, "no progress lines");
  exp->add_flag("--classify", exClassifying, "judge the given case files and print their signatures instead");
  exp->add_option("files", exClassify, "case files for --classify")->check(cli::existing_path());
  exp->add_option("--print", exPrint, "print generated scene I of --seed and exit")
      ->check(cli::whole_number("print", 0, 1000000000));

  std::vector<std::string> listIn;
  CLI::App* li = app.add_subcommand("list", "list the cases that would run");
  li->add_option("cases", listIn, "case files or folders (default: cases)")->check(cli::existing_path());

  if (argc < 2) {
    std::fprintf(stderr, "%s", app.help().c_str());
    return exit_code(ExitStatus::Usage);
  }
  if (const int rc = cli::parse_or_exit(app, argc, argv); rc >= 0) return rc;
  try {
    if (app.got_subcommand("run")) return cmd_run(run, argc - 1, argv + 1);
    if (app.got_subcommand(check)) return cmd_check(checkIn);
    if (app.got_subcommand(bl)) return cmd_bless(blessIn, blessAll, bless, blessTier);
    if (app.got_subcommand(be)) {
      run_bench(bench);
      return 0;
    }
    if (app.got_subcommand(rep)) return cmd_report(reportIn, reportOut, reportBench, reportBaseline);
    if (app.got_subcommand(mu)) return cmd_mutants(mutIn, mutOut, mutRoot);
    if (app.got_subcommand(li)) return cmd_list(listIn);
    if (app.got_subcommand(exp)) {
      ex.command = "ffconform";
      for (int i = 1; i < argc; ++i) ex.command += " " + std::string(argv[i]);
      return explore::explore_command(ex, exClassify, exClassifying, exPrint);
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ffconform: %s\n", e.what());
    return exit_code(ExitStatus::Usage);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform: %s\n", e.what());
    return exit_code(ExitStatus::Failures);
  }
  return exit_code(ExitStatus::Usage);
}
