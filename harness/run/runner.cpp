#include "harness/base/clock.h"
#include "harness/run/runner.h"

#include <sys/mman.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>

#include "harness/case/parser.h"
#include "harness/golden/golden.h"
#include "harness/report/report.h"
#include "harness/run/discover.h"
#include "harness/run/jobs.h"
#include "harness/run/lifetime.h"
#include "harness/run/output.h"
#include "harness/worker/worker_pool.h"

namespace fs = std::filesystem;

namespace ff {
namespace {

// Counters shared by the job processes, for one progress line.
struct Progress {
  std::atomic<long> done{0}, failed{0};
  long total = 0;
  double start = 0;
};

// A live line on a terminal; in a CI log, one plain line every 10 s (and the final one).
void print_progress(const Progress& p, bool final) {
  static const bool tty = isatty(STDERR_FILENO);
  static double lastLine = 0;
  double now = now_seconds(), el = now - p.start;
  if (!tty && !final && now - lastLine < 10) return;
  lastLine = now;
  long d = p.done.load(), f = p.failed.load();
  double eta = d > 0 ? el / d * (p.total - d) : 0;
  std::fprintf(stderr, "%s[%ld/%ld] %ld failing  %.1fs elapsed  ~%.0fs left   %s", tty ? "\r" : "", d, p.total, f, el,
               eta, final || !tty ? "\n" : "");
  std::fflush(stderr);
}

std::map<std::string, std::string> run_environment() {
  std::map<std::string, std::string> env;
  struct utsname u {};
  if (uname(&u) == 0) env["host"] = std::string(u.sysname) + " " + u.release + " " + u.machine;
  env["cpus"] = std::to_string(sysconf(_SC_NPROCESSORS_ONLN));
  for (const char* v : {"GALLIUM_DRIVER", "LIBGL_ALWAYS_SOFTWARE", "EGL_PLATFORM", "LP_NUM_THREADS", "LP_PERF",
                        "DRAW_USE_LLVM", "MESA_MVP_DP4", "MESA_GL_VERSION_OVERRIDE"})
    if (const char* x = std::getenv(v)) env[v] = x;
  return env;
}

// The policy on top of verdict_is_failure: QUALITY-WARNING under --warnings-fail.
bool counts_as_failure(const CaseResult& c, const RunOptions& opt) {
  return verdict_is_failure(c.verdict) || (opt.warningsFail && c.verdict == Verdict::QualityWarning);
}
bool backend_unavailable(const CaseResult& c) {
  auto it = c.info.find("ffconform.unsupported");
  return c.verdict == Verdict::Unsupported && it != c.info.end() && it->second == "backend";
}
bool input_error(const CaseResult& c) {
  auto it = c.info.find("ffconform.error");
  return it != c.info.end() && it->second == "input";
}

void print_result_line(const CaseResult& c) {
  std::fprintf(stderr, "\r%-16s %s [%s] %s\n", std::string(verdict_name(c.verdict)).c_str(), c.caseName.c_str(),
               c.backend.c_str(), c.message.substr(0, 240).c_str());
}

RunResults run_shard(const std::vector<std::string>& files, const RunOptions& opt, const CaseContext& ctx, int index,
                     int count, Progress* progress) {
  RunResults r;
  for (size_t i = 0; i < files.size(); ++i) {
    if (static_cast<int>(i % count) != index) continue;
    for (const Backend& b : opt.backends) {
      CaseResult c = run_one(files[i], b, ctx);
      if (progress) {
        progress->done++;
        if (counts_as_failure(c, opt)) progress->failed++;
      }
      // --quiet still names every result that is not PASS: its one line is what a CI log needs.
      if (c.verdict != Verdict::Pass && (opt.quiet || counts_as_failure(c, opt))) print_result_line(c);
      r.cases.push_back(std::move(c));
    }
  }
  return r;
}

// One line saying where the verdicts' inputs come from.
void print_sources(const RunOptions& opt, const CaseContext& ctx, const std::map<std::string, DeviationList>& rules) {
  std::string line = "ffconform: root " + (ctx.root.empty() ? std::string("(none found)") : ctx.root) + "; reference: ";
  line += ctx.liveReference ? "live " + std::string(tier_name(ctx.liveTier)) + " tier (--live-reference)"
                            : "goldens in " + golden_dir(ctx.root) + " (missing or stale is an error)";
  line += "; deviation rules:";
  for (const Backend& b : opt.backends) {
    auto it = rules.find(b.label());
    if (it == rules.end() || !b.is_gl()) continue;
    std::error_code ec;
    const bool exists = fs::exists(it->second.file, ec);
    line += " " + it->second.file + (exists ? " (" + std::to_string(it->second.rules.size()) + " rules)" : " (none)");
  }
  std::fprintf(stderr, "%s\n", line.c_str());
}

// The (case, backend) pairs the run selected and got no result for.
std::vector<CaseResult> missing_results(const std::vector<std::string>& files, const RunOptions& opt,
                                        const RunResults& got, const std::string& why) {
  std::set<std::pair<std::string, std::string>> have;
  for (const CaseResult& c : got.cases) have.insert({c.file, c.backend});
  std::vector<CaseResult> out;
  for (const std::string& f : files)
    for (const Backend& b : opt.backends)
      if (!have.count({f, b.label()})) {
        CaseResult c;
        c.file = f;
        c.caseName = scene_name_for(f);
        c.backend = b.label();
        c.verdict = Verdict::BadOutput;
        c.message = "no result: " + why;
        c.info["ffconform.error"] = "missing";
        out.push_back(std::move(c));
      }
  return out;
}

// Rules that explained no result, when the run covered the whole catalogue (a rule no case needs
// is stale; on a subset it would only be noise).
void warn_unused_rules(const std::map<std::string, DeviationList>& rules, const RunResults& r) {
  std::set<std::pair<std::string, std::string>> used;
  for (const CaseResult& c : r.cases)
    if (c.deviation) used.insert({c.backend, c.deviation->rule});
  for (auto& [label, list] : rules)
    for (const Deviation& d : list.rules)
      if (!used.count({label, d.rule}))
        std::fprintf(stderr, "ffconform: warning: %s:%d: rule '%s' explained no result of this run\n",
                     list.file.c_str(), d.line, d.rule.c_str());
}

}  // namespace

namespace {

// KNOWN-DEVIATION and PASS only, and no passing backend lists a rule that explained another's.
bool documented_asymmetry(const std::vector<const CaseResult*>& rs, const std::map<std::string, DeviationList>& rules) {
  for (const CaseResult* x : rs) {
    if (x->verdict == Verdict::Pass) continue;
    if (x->verdict != Verdict::KnownDeviation || !x->deviation) return false;
    for (const CaseResult* y : rs) {
      if (y->verdict != Verdict::Pass) continue;
      const auto list = rules.find(y->backend);
      if (list == rules.end() || list->second.find(x->deviation->rule) != nullptr) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<std::string> backend_disagreements(const RunResults& r, const std::map<std::string, DeviationList>& rules) {
  // Two Mesa paths run the same driver code for vertices; their verdicts on a case must match.
  // A verdict that is the same on every real-GL backend agrees; ref:/mutant: backends are not GL.
  std::map<std::string, std::vector<const CaseResult*>> byCase;
  for (const CaseResult& c : r.cases)
    if (c.backend.rfind("ref", 0) != 0 && c.backend.rfind("mutant:", 0) != 0) byCase[c.caseName].push_back(&c);
  std::vector<std::string> out;
  for (auto& [name, rs] : byCase) {
    const bool same =
        std::all_of(rs.begin(), rs.end(), [&](const CaseResult* c) { return c->verdict == rs.front()->verdict; });
    if (same || documented_asymmetry(rs, rules)) continue;
    std::string d = name + ":";
    for (const CaseResult* x : rs) d += " " + x->backend + "=" + std::string(verdict_name(x->verdict));
    out.push_back(d);
  }
  return out;
}

ExitStatus run_cases(const RunOptions& optIn) {
  RunOptions opt = optIn;
  if (opt.backends.empty()) opt.backends = {parse_any_backend("osmesa"), parse_any_backend("egl")};
  CaseContext ctx;
  std::vector<std::string> all;
  std::map<std::string, DeviationList> rules;
  try {
    std::vector<std::string> inputs = opt.inputs;
    if (inputs.empty()) {
      const std::string r = find_project_root({}, opt.root);
      inputs = {(fs::path(r.empty() ? "." : r) / "cases").string()};
    }
    all = discover_cases(inputs);
    ctx.root = find_project_root(all, opt.root);
    for (const Backend& b : opt.backends)
      if (!ctx.root.empty()) rules[b.label()] = load_deviations(deviations_path(ctx.root, b.label()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform: %s\n", e.what());
    return ExitStatus::Usage;
  }
  ctx.liveReference = opt.liveReference;
  ctx.liveTier = opt.tier;
  ctx.timeoutSeconds = opt.timeoutSeconds;
  ctx.maxMemoryBytes = opt.maxMemoryBytes ? opt.maxMemoryBytes : default_max_memory(opt.jobs);
  ctx.isolate = opt.isolate;
  ctx.imagesDir = (fs::path(opt.outDir) / "images").string();
  ctx.variant = opt.variant;
  ctx.variantTier = opt.tier;
  ctx.rules = &rules;

  std::vector<std::string> files;  // this shard's share of the catalogue (--shard i/n)
  for (size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % opt.shardCount) == opt.shardIndex) files.push_back(all[i]);
  if (files.empty()) {
    std::fprintf(stderr, "ffconform: no case selected (%zu found%s); nothing was tested\n", all.size(),
                 opt.shardCount > 1
                     ? (", shard " + std::to_string(opt.shardIndex) + "/" + std::to_string(opt.shardCount)).c_str()
                     : "");
    return ExitStatus::Incomplete;
  }
  print_sources(opt, ctx, rules);

  // Refused before any case runs: results that would collide, an output folder that cannot take them
  // (not writable, too little space, another run writing there).
  std::vector<std::string> labels;
  for (const Backend& b : opt.backends) labels.push_back(b.label());
  const std::string clashes[] = {duplicate_backends(labels, [](const std::string& l) { return l; }),
                                 duplicate_case_names(discover_inputs(files))};
  for (const std::string& clash : clashes)
    if (!clash.empty()) {
      std::fprintf(stderr, "ffconform: %s\n", clash.c_str());
      return ExitStatus::Usage;
    }
  std::optional<OutputDir> outDir;
  try {
    outDir.emplace(opt.outDir, static_cast<long>(files.size() * opt.backends.size()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform: %s\n", e.what());
    return ExitStatus::Usage;
  }
  HelperGuard helpers;  // a signal to the run ends the ticker and the job processes with it
  const pid_t runPid = getpid();
  const double t0 = now_seconds();

  // Shared counters across the job processes.
  void* mem = mmap(nullptr, sizeof(Progress), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  Progress* progress = mem == MAP_FAILED ? nullptr : new (mem) Progress;
  if (progress) {
    progress->total = static_cast<long>(files.size() * opt.backends.size());
    progress->start = t0;
  }

  RunResults results;
  std::vector<std::string> problems;
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(files.size())));
  if (jobs == 1) {
    pid_t ticker = -1;
    if (!opt.quiet && progress && (ticker = fork()) == 0) {
      die_with_parent(runPid);
      for (;;) {
        print_progress(*progress, false);
        usleep(500000);
      }
    }
    if (ticker > 0) helpers.add(ticker);
    results = run_shard(files, opt, ctx, 0, 1, progress);
    WorkerPool::process_pool().stop_all();
    if (ticker > 0) {
      kill(ticker, SIGKILL);
      waitpid(ticker, nullptr, 0);
      helpers.remove(ticker);
    }
  } else {
    // One process per job, forked before any GL or thread exists.
    JobsOutcome j = run_jobs(
        jobs, opt.outDir, make_run_id(),
        [&](int k) {
          die_with_parent(runPid);
          RunResults part = run_shard(files, opt, ctx, k, jobs, progress);
          WorkerPool::process_pool().stop_all();
          return part;
        },
        [&] {
          if (!opt.quiet && progress) print_progress(*progress, false);
        });
    results = std::move(j.merged);
    problems = std::move(j.problems);
  }
  if (!opt.quiet && progress) print_progress(*progress, true);
  for (const std::string& p : problems) std::fprintf(stderr, "ffconform: %s\n", p.c_str());
  std::vector<CaseResult> missing =
      missing_results(files, opt, results, problems.empty() ? "its job ended without it" : problems.front());
  for (const CaseResult& c : missing) print_result_line(c);
  if (!missing.empty())
    std::fprintf(stderr, "ffconform: %zu of %zu results missing (listed above as BAD-OUTPUT)\n", missing.size(),
                 files.size() * opt.backends.size());
  for (CaseResult& c : missing) results.cases.push_back(std::move(c));

  std::sort(results.cases.begin(), results.cases.end(), [](const CaseResult& a, const CaseResult& b) {
    return std::tie(a.caseName, a.backend) < std::tie(b.caseName, b.backend);
  });
  results.environment = run_environment();
  for (const CaseResult& c : results.cases)
    for (const char* k : {"GL_RENDERER", "GL_VERSION", "GL_VENDOR", "GL_SUBPIXEL_BITS"})
      if (auto it = c.info.find(k); it != c.info.end()) results.environment[c.backend + "." + k] = it->second;
  results.seconds = now_seconds() - t0;
  results.command = opt.command;

  // The three files together or none (harness/run/output.h).
  std::vector<OutputFile> outputs = {{"results.json", [&](const std::string& p) { write_results_json(results, p); }},
                                     {"junit.xml", [&](const std::string& p) { write_junit_xml(results, p); }}};
  if (opt.writeReport) {
    ReportOptions ro;
    std::error_code ec;
    if (!opt.benchJson.empty() && fs::exists(opt.benchJson, ec)) ro.benchJsonPath = opt.benchJson;
    outputs.push_back({"report.html", [&, ro](const std::string& p) { write_report_html(results, p, ro); }});
  }
  try {
    publish_together(opt.outDir, outputs);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform: %s\n", e.what());
    if (progress) munmap(progress, sizeof(Progress));
    return ExitStatus::Incomplete;
  }

  // Under ctest, CDash takes the failing cases' pictures from these lines on standard output.
  if (std::getenv("DASHBOARD_TEST_FROM_CTEST")) std::fputs(dart_measurements(results).c_str(), stdout);
  bool failures = false, incomplete = !problems.empty() || !missing.empty(), inputErrors = false;
  long unavailable = 0;
  if (opt.requireAgreement) {
    const std::vector<std::string> disagreements = backend_disagreements(results, rules);
    for (const std::string& d : disagreements) std::fprintf(stderr, "ffconform: backends disagree: %s\n", d.c_str());
    if (!disagreements.empty()) failures = true;
  }
  std::map<Verdict, long> counts;
  for (const CaseResult& c : results.cases) {
    counts[c.verdict]++;
    if (counts_as_failure(c, opt)) failures = true;
    if (c.verdict == Verdict::BadOutput) incomplete = true;  // a worker's answer (or a job's) was lost
    if (input_error(c)) inputErrors = true;
    if (backend_unavailable(c)) ++unavailable;
  }
  if (unavailable && !opt.allowUnsupported) {
    std::fprintf(stderr,
                 "ffconform: %ld result(s) UNSUPPORTED because a requested backend could not run; the run is "
                 "incomplete (pass --allow-unsupported to accept that)\n",
                 unavailable);
    incomplete = true;
  }
  if (results.cases.size() == files.size() * opt.backends.size() && all.size() == files.size() && !ctx.root.empty() &&
      !opt.quiet && discover_cases({(fs::path(ctx.root) / "cases").string()}).size() == all.size())
    warn_unused_rules(rules, results);
  std::string line;
  for (auto& [v, n] : counts) line += " " + std::string(verdict_name(v)) + "=" + std::to_string(n);
  const ExitStatus status = incomplete    ? ExitStatus::Incomplete
                            : inputErrors ? ExitStatus::Usage
                            : failures    ? ExitStatus::Failures
                                          : ExitStatus::Pass;
  std::fprintf(stderr, "ffconform: %zu results in %.1fs:%s -> %s (exit %d)\n", results.cases.size(), results.seconds,
               line.c_str(), (fs::path(opt.outDir) / "report.html").string().c_str(), exit_code(status));
  if (progress) munmap(progress, sizeof(Progress));
  return status;
}

}  // namespace ff
