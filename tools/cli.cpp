// The ffconform command: run, check, bless, bench, report, mutants, list.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "harness/base/atomic_file.h"
#include "harness/case/error.h"
#include "harness/case/parser.h"
#include "harness/report/report.h"
#include "harness/report/results.h"
#include "harness/run/runner.h"

#include "bench/bench.h"
#include "harness/golden/golden.h"
#include "harness/explore/explore_cli.h"

namespace {
using namespace ff;

constexpr const char* kUsage = R"(usage: ffconform COMMAND [options]

commands:
  run [CASES|DIRS...]   run cases (default: cases/) against backends and judge them
      --backend LIST    comma-separated: osmesa, osmesa:softpipe, egl, egl:llvmpipe, egl:softpipe,
                        egl-device, ref:<tier>, mutant:<name>        (default: osmesa,egl)
      --out DIR         results.json, junit.xml, report.html, images/  (default: out)
      -j N              parallel jobs (processes)                     (default: 1)
      --timeout S       per-case worker timeout in seconds            (default: 60)
      --tier T          live reference tier when no fresh golden: float double long-double float128 mpfr
      --no-golden       always compare against the live reference tier
      --shard I/N       run shard I of N (also GTEST_SHARD_INDEX / GTEST_TOTAL_SHARDS)
      --root DIR        repository root holding golden/ (default: .)
      --require-agreement  fail the run when the real-GL backends disagree on a case's verdict
                        (PASS and KNOWN-DEVIATION only count as agreeing when the deviation is
                        listed for every backend that shows it)
      --bench-json F    bench results to embed in the report (default: out/bench/bench.json if present)
      --quiet           only failures and the summary
  check FILES...        parse case files and report errors (file:line:column)
  bless [CASES|DIRS]    regenerate goldens from the MPFR oracle
  bench [--quick]       speed/accuracy table per tier, side by side with Mesa
  report RESULTS.json... [--out report.html] [--bench-json F]   merge shards and write one report
  mutants [CASES|DIRS]  run every mutant reference over the catalogue; print the kill table
                        and the legal controls (must pass every case) [--out FILE.md];
                        exit 1 if a mutant survives or a control fails
  list [CASES|DIRS]     list the cases that would run
  explore               differential random search: generate scenes, judge them as `run` does,
                        reduce the first scene of each new signature to DIR/found/<signature>.case
      --backend LIST    comma-separated backends, as for run                 (default: osmesa)
      --seconds N | --scenes N   search N seconds, or exactly scenes 0..N-1 (deterministic per seed)
      --seed S          scene stream (default: 1)      --out DIR  (default: out/explore)
      -j N              parallel search jobs (processes)                      (default: 1)
      --timeout S       per-run worker timeout in seconds                     (default: 10)
      --reduce-runs N, --reduce-seconds S, --max-reductions N   reduction budgets (300, 120, 40)
      --classify FILES  print each case's verdict and signature per backend instead
      --print I         print generated scene I of --seed S and exit

Exit status: 0 when every result is PASS, KNOWN-DEVIATION or UNSUPPORTED; 1 otherwise; 2 on usage errors.
)";

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "ffconform: %s\n(run 'ffconform help' for usage)\n", msg.c_str());
  std::exit(2);
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  size_t p = 0;
  while (p <= s.size()) {
    size_t q = s.find(',', p);
    if (q == std::string::npos) q = s.size();
    if (q > p) out.push_back(s.substr(p, q - p));
    p = q + 1;
  }
  return out;
}

std::string need(int& i, int argc, char** argv) {
  if (i + 1 >= argc) usage_error(std::string("option ") + argv[i] + " needs a value");
  return argv[++i];
}

int cmd_run(int argc, char** argv) {
  RunOptions o;
  for (int i = 0; i < argc; ++i) o.command += (i ? " " : "") + std::string(argv[i]);
  o.command = "ffconform " + o.command;
  if (const char* n = std::getenv("GTEST_TOTAL_SHARDS")) o.shardCount = std::max(1, std::atoi(n));
  if (const char* k = std::getenv("GTEST_SHARD_INDEX")) o.shardIndex = std::atoi(k);
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--backend" || a == "--backends") o.backends = split_commas(need(i, argc, argv));
    else if (a == "--out") o.outDir = need(i, argc, argv);
    else if (a == "-j" || a == "--jobs") o.jobs = std::atoi(need(i, argc, argv).c_str());
    else if (a.rfind("-j", 0) == 0 && a.size() > 2) o.jobs = std::atoi(a.c_str() + 2);
    else if (a == "--timeout") o.timeoutSeconds = std::atof(need(i, argc, argv).c_str());
    else if (a == "--tier") o.tier = parse_tier(need(i, argc, argv));
    else if (a == "--no-golden") o.useGolden = false;
    else if (a == "--root") o.root = need(i, argc, argv);
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--no-report") o.writeReport = false;
    else if (a == "--require-agreement") o.requireAgreement = true;
    else if (a == "--bench-json") o.benchJson = need(i, argc, argv);
    else if (a == "--shard") {
      std::string v = need(i, argc, argv);
      if (std::sscanf(v.c_str(), "%d/%d", &o.shardIndex, &o.shardCount) != 2 || o.shardCount < 1 ||
          o.shardIndex < 0 || o.shardIndex >= o.shardCount)
        usage_error("--shard wants I/N with 0 <= I < N, got '" + v + "'");
    } else if (a.rfind("-", 0) == 0) usage_error("unknown option '" + a + "' for run");
    else o.inputs.push_back(a);
  }
  if (o.backends.empty()) usage_error("--backend needs at least one backend");
  return run_cases(o);
}

int cmd_check(int argc, char** argv) {
  std::vector<std::string> in;
  for (int i = 1; i < argc; ++i) in.push_back(argv[i]);
  if (in.empty()) in = {"cases"};
  int bad = 0;
  auto files = discover_cases(in);
  for (const std::string& f : files) {
    try {
      parse_case_file(f);
    } catch (const UserError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      ++bad;
    }
  }
  std::fprintf(stderr, "ffconform check: %zu files, %d with errors\n", files.size(), bad);
  return bad ? 1 : 0;
}

int cmd_report(int argc, char** argv) {
  std::vector<RunResults> shards;
  std::string out = "report.html";
  ReportOptions ro;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--out") out = need(i, argc, argv);
    else if (a == "--bench-json") ro.benchJsonPath = need(i, argc, argv);
    else {
      shards.push_back(read_results_json(a));
      resolve_image_paths(shards.back(), std::filesystem::path(a).parent_path().string());
    }
  }
  if (shards.empty()) usage_error("report needs at least one results.json");
  RunResults merged = merge_shards(shards);   // a (case, backend) in two shards is an error
  write_report_html(merged, out, ro);
  std::filesystem::path dir = std::filesystem::path(out).parent_path();
  if (shards.size() > 1) {
    write_results_json(merged, (dir / "results.merged.json").string());
    write_junit_xml(merged, (dir / "junit.merged.xml").string());
  }
  std::fprintf(stderr, "ffconform report: %zu results from %zu file(s) -> %s\n", merged.cases.size(), shards.size(),
               out.c_str());
  return 0;
}

// Runs every mutant over the catalogue: a mutant is killed by each case it FAILS.
// The mutant table's file keeps whatever follows this line (hand-written explanations) when it is
// regenerated.
constexpr std::string_view kGeneratedEnd = "\n<!-- end of generated tables: text below is kept by `ffconform mutants --out` -->\n";

std::string kept_prose(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const size_t at = text.find(kGeneratedEnd);
  if (at == std::string::npos) {
    std::fprintf(stderr, "ffconform mutants: %s has no end-of-tables marker; its old text is replaced\n", path.c_str());
    return "";
  }
  return text.substr(at + kGeneratedEnd.size());
}

int cmd_mutants(int argc, char** argv) {
  RunOptions o;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--out") out = need(i, argc, argv);
    else if (a == "--root") o.root = need(i, argc, argv);
    else o.inputs.push_back(a);
  }
  if (o.inputs.empty()) o.inputs = {"cases"};
  auto files = discover_cases(o.inputs);
  std::string table = "| mutant | cases that kill it | count |\n|---|---|---|\n";
  int survivors = 0;
  // Eligible cases: conformance cases (no @robustness, no expect_fail) that the clean float-tier
  // reference passes — a mutant runs at float, as a GL implementation would, so a kill is its error
  // and never float's own imprecision.
  std::vector<std::string> eligible;
  for (const std::string& f : files) {
    try {
      Scene sc = parse_case_file(f);
      if (sc.expectFail || sc.expect.noCrash) continue;
    } catch (const UserError&) { continue; }
    if (run_one(f, "ref:float", o, false).verdict == Verdict::Pass) eligible.push_back(f);
  }
  std::fprintf(stderr, "%zu of %zu cases eligible (conformance cases the float reference passes)\n", eligible.size(),
               files.size());
  auto killers_of = [&](ref::Mutant m) {
    std::vector<std::string> killers;
    for (const std::string& f : eligible) {
      CaseResult c = run_one(f, "mutant:" + std::string(ref::mutant_name(m)), o, false);
      if (c.verdict == Verdict::Fail) killers.push_back(c.caseName);
    }
    std::string list;
    for (size_t k = 0; k < killers.size() && k < 6; ++k) list += (k ? ", " : "") + ("`" + killers[k] + "`");
    if (killers.size() > 6) list += ", …";
    return std::pair{killers.size(), list};
  };
  for (ref::Mutant m : ref::kAllMutants) {
    auto [n, list] = killers_of(m);
    if (n == 0) { list = "**SURVIVES**"; ++survivors; }
    table += "| `" + std::string(ref::mutant_name(m)) + "` | " + list + " | " + std::to_string(n) + " |\n";
    std::fprintf(stderr, "%-26s killed by %zu case(s)\n", std::string(ref::mutant_name(m)).c_str(), n);
  }
  // Legal controls: a spec-legal alternative that some case FAILs is the suite over-rejecting.
  std::string controls = "| legal control | cases that fail it (must be none) | count |\n|---|---|---|\n";
  int rejected = 0;
  for (ref::Mutant m : ref::kLegalControls) {
    auto [n, list] = killers_of(m);
    if (n == 0) list = "none";
    else { list = "**REJECTED** " + list; ++rejected; }
    controls += "| `" + std::string(ref::mutant_name(m)) + "` | " + list + " | " + std::to_string(n) + " |\n";
    std::fprintf(stderr, "%-26s (legal control) failed by %zu case(s)\n", std::string(ref::mutant_name(m)).c_str(), n);
  }
  std::printf("%s\n%s", table.c_str(), controls.c_str());
  if (!out.empty()) {
    const std::string md = "# Mutant kill table\n\nGenerated by `ffconform mutants --out " + out + "` over " +
                           std::to_string(files.size()) + " case files. Each mutant is a deliberately wrong reference "
                           "(ref/variant.h) run as the implementation under test; a case kills it when its verdict "
                           "is FAIL.\n\n" + table +
                           "\nEach legal control is an alternative the specification allows, run the same way; no "
                           "case may FAIL it.\n\n" + controls + std::string(kGeneratedEnd) + kept_prose(out);
    try {
      write_file_atomic(out, md);   // write then rename: a reader never sees half a table
    } catch (const std::exception& e) {
      usage_error(std::string("cannot write ") + e.what());
    }
  }
  return survivors || rejected ? 1 : 0;
}

int cmd_list(int argc, char** argv) {
  std::vector<std::string> in;
  for (int i = 1; i < argc; ++i) in.push_back(argv[i]);
  if (in.empty()) in = {"cases"};
  for (const std::string& f : discover_cases(in)) std::printf("%s\t%s\n", scene_name_for(f).c_str(), f.c_str());
  return 0;
}

}  // namespace

int ff_main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::printf("%s", kUsage);
    return argc < 2 ? 2 : 0;
  }
  std::string cmd = argv[1];
  std::vector<std::string> rest(argv + 2, argv + argc);
  try {
    if (cmd == "run") return cmd_run(argc - 1, argv + 1);
    if (cmd == "check") return cmd_check(argc - 1, argv + 1);
    if (cmd == "bless") return ff::bless_main(rest);
    if (cmd == "bench") return ff::bench_main(rest);
    if (cmd == "report") return cmd_report(argc - 1, argv + 1);
    if (cmd == "mutants") return cmd_mutants(argc - 1, argv + 1);
    if (cmd == "list") return cmd_list(argc - 1, argv + 1);
    if (cmd == "explore") return ff::explore::explore_main(rest);
  } catch (const std::invalid_argument& e) {
    usage_error(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform: %s\n", e.what());
    return 1;
  }
  usage_error("unknown command '" + cmd + "'");
}
