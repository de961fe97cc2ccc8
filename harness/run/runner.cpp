#include "harness/run/runner.h"

#include <sys/mman.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>

#include "harness/play/backend_spec.h"
#include "harness/judge/compare.h"
#include "harness/judge/deviations.h"
#include "harness/case/error.h"
#include "harness/golden/golden.h"
#include "harness/case/parser.h"
#include "harness/report/report.h"
#include "harness/run/budget.h"
#include "harness/run/discover.h"
#include "harness/run/lifetime.h"
#include "harness/run/output.h"
#include "harness/worker/contained_reference.h"
#include "harness/worker/worker.h"
#include "harness/worker/worker_pool.h"

namespace fs = std::filesystem;

namespace ff {
namespace {

double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Counters shared by the shard processes, for one progress line.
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

CompareBounds bounds_for(const ref::ErrorBounds& e, const Scene& s) {
  CompareBounds b;
  b.color = e.color;
  b.position = e.position;
  b.depth = e.depth;
  // Margin from before the writer map: the colour layer now compares only pixels one primitive may
  // write, where §3.4.1's t (and §3.5.1's barycentrics) are taken at the fragment's own centre, so
  // 1.5 pixels of colour gradient is looser than that reading needs. Without it llvmpipe fails 64
  // results over 33 line cases (by up to 0.043, growing with the width: §3.4.2 "replicates"
  // fragments, which may mean each replica carries its column's data, while the reference evaluates
  // t at every replica's centre); which reading the spec takes is open, so the margin stays.
  b.pixelColor = e.color + 1.5 * e.gradient;
  b.derivation = e.derivation;
  for (const ToleranceOverride& t : s.tolerances) {
    if (t.name == "color") { b.color = t.value; b.pixelColor = std::max(b.pixelColor, t.value); }
    if (t.name == "position") b.position = t.value;
    if (t.name == "depth") b.depth = t.value;
    b.derivation += "; @tolerance " + t.name + " (" + t.reason + ")";
  }
  return b;
}

bool requirement_met(const std::string& req, const Outputs& gl) {
  auto get = [&](const std::string& k) {
    for (auto& [key, v] : gl.info) if (key == k) return v;
    return std::string();
  };
  if (req.rfind("GL ", 0) == 0) {
    double want = std::atof(req.c_str() + 3), have = std::atof(get("GL_VERSION").c_str());
    return have + 1e-9 >= want;
  }
  return get("GL_EXTENSIONS").find(req) != std::string::npos;
}

// The reference the backend is judged against: the oracle's golden when present and fresh, else the
// live reference at the chosen tier.
RefRun reference_for(const Scene& s, const RunOptions& opt, std::string& source) {
  if (opt.useGolden) {
    if (auto g = load_golden(opt.root, s); g && !golden_is_stale(*g, s)) {
      source = "golden (mpfr oracle)";
      RefRun r{std::move(g->out), g->bounds, {}};
      return r;
    }
  }
  source = std::string("live reference, ") + std::string(tier_name(opt.tier));
  return run_reference(s, RefOptions{opt.tier, {}, true});
}

ref::Mutant parse_mutant(const std::string& name) {
  std::string all;
  for (const auto& list : {std::span<const ref::Mutant>(ref::kAllMutants), std::span<const ref::Mutant>(ref::kLegalControls)})
    for (ref::Mutant m : list) {
      if (name == ref::mutant_name(m)) return m;
      all += " " + std::string(ref::mutant_name(m));
    }
  throw std::invalid_argument("unknown mutant '" + name + "'; known:" + all);
}

// Runs the implementation under test: a real-GL worker, a reference tier, or a mutant.
WorkerLimits limits_for(const RunOptions& opt) {
  return WorkerLimits{opt.timeoutSeconds, opt.maxMemoryBytes ? opt.maxMemoryBytes : default_max_memory(opt.jobs)};
}

WorkerResult run_backend(const Scene& s, const std::string& backend, const RunOptions& opt) {
  if (backend.rfind("ref:", 0) == 0 || backend.rfind("mutant:", 0) == 0 || backend == "ref") {
    RefOptions ro;
    ro.tier = Tier::Double;
    if (backend.rfind("ref:", 0) == 0) ro.tier = parse_tier(backend.substr(4));
    if (backend.rfind("mutant:", 0) == 0) {   // a mutant plays a float32 implementation
      ro.tier = Tier::Float;
      ro.variants.mutant = parse_mutant(backend.substr(7));
    }
    RefRun run;
    std::string note;
    WorkerResult w = run_reference_contained([&](std::string&) { return run_reference(s, ro); }, limits_for(opt),
                                             run, note);
    w.out = std::move(run.out);
    if (w.status == WorkerStatus::Ok)
      w.out.info.push_back({"GL_RENDERER", "ffconform reference (" + std::string(tier_name(ro.tier)) + ")"});
    return w;
  }
  if (opt.isolate) return run_in_worker(s, parse_backend(backend), limits_for(opt));
  return WorkerPool::process_pool().run(s, parse_backend(backend), limits_for(opt));
}

// The reference's own fate, when it did not answer, as this case's verdict: its timeout and memory
// limit are the case's; a crash or garbage of the reference is the suite's defect, so FAIL.
Verdict verdict_for_reference(WorkerStatus s) {
  if (s == WorkerStatus::Timeout) return Verdict::Timeout;
  if (s == WorkerStatus::ResourceLimit) return Verdict::ResourceLimit;
  if (s == WorkerStatus::Unsupported) return Verdict::Unsupported;
  return Verdict::Fail;
}

std::string backend_label(const std::string& backend) {
  if (backend.rfind("ref", 0) == 0 || backend.rfind("mutant:", 0) == 0) return backend;
  return parse_backend(backend).label();
}
std::string backend_label_of(const std::string& backend) { return backend_label(backend); }

Verdict verdict_for_worker(WorkerStatus s) {
  switch (s) {
    case WorkerStatus::Ok: return Verdict::Pass;
    case WorkerStatus::Crash: return Verdict::Crash;
    case WorkerStatus::Timeout: return Verdict::Timeout;
    case WorkerStatus::Unsupported: return Verdict::Unsupported;
    case WorkerStatus::BadOutput: return Verdict::BadOutput;
    case WorkerStatus::ResourceLimit: return Verdict::ResourceLimit;
  }
  return Verdict::BadOutput;
}

}  // namespace

std::vector<std::string> discover_cases(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (DiscoveredInput& d : discover_inputs(inputs)) files.push_back(std::move(d.path));
  return files;
}

CaseResult run_one(const std::string& caseFile, const std::string& backend, const RunOptions& opt, bool writeImages) {
  CaseResult c;
  c.file = caseFile;
  c.caseName = scene_name_for(caseFile);
  double t0 = now_seconds();
  try {
    c.backend = backend_label(backend);
  } catch (const std::exception& e) {
    c.backend = backend;
    c.verdict = Verdict::Fail;
    c.message = e.what();
    return c;
  }
  if (std::string why = entry_problem(caseFile); !why.empty()) {
    c.verdict = Verdict::Fail;
    c.message = "input error: " + caseFile + ": " + why;
    return c;
  }
  Scene s;
  try {
    s = parse_case_file(caseFile);
  } catch (const UserError& e) {
    c.verdict = Verdict::Fail;
    c.message = std::string("bad case file: ") + e.what();
    return c;
  }
  c.caseName = s.name;
  c.title = s.title;
  c.tags = s.tags;
  try {
    std::string source;
    RefRun ref;
    WorkerResult rw = run_reference_contained([&](std::string& note) { return reference_for(s, opt, note); },
                                              limits_for(opt), ref, source);
    if (rw.status != WorkerStatus::Ok) {
      c.verdict = verdict_for_reference(rw.status);
      c.message = "reference: " + rw.message;
      c.stderrTail = rw.stderrTail;
      c.seconds = now_seconds() - t0;
      return c;
    }
    c.info["reference"] = source;
    c.bounds = bounds_for(ref.bounds, s);
    WorkerResult w = run_backend(s, backend, opt);
    c.signal = w.signal;
    c.stderrTail = w.stderrTail;
    for (auto& [k, v] : w.out.info) c.info[k] = v;
    if (w.status != WorkerStatus::Ok) {
      c.verdict = verdict_for_worker(w.status);
      c.message = w.message;
    } else {
      for (const std::string& req : s.requires_)
        if (!requirement_met(req, w.out)) {
          c.verdict = Verdict::Unsupported;
          c.message = "@requires " + req + " not met";
          c.seconds = now_seconds() - t0;
          return c;
        }
      c.cmp = compare_outputs(s, ref.out, w.out, c.bounds);
      DeviationList devs = load_deviations(deviations_path(opt.root, c.backend));
      const Deviation* dev = devs.find(s.name);
      if (dev) c.deviation = *dev;
      c.verdict = decide(s, WorkerStatus::Ok, &c.cmp, dev);
      c.message = c.cmp.passed() ? "all layers within bounds" : "";
      if (s.expect.noCrash && c.cmp.nanPixels > 0)   // decide()'s robustness rule, said in words
        c.message = std::to_string(c.cmp.nanPixels) +
                    " NaN pixel(s) in the image: a robustness case must leave defined colours (GL 2.1 §2.14.9 "
                    "converts final colours to fixed point, which has no NaN)";
      for (const LayerResult* l : {&c.cmp.vertices, &c.cmp.coverage, &c.cmp.color, &c.cmp.image})
        if (l->ran && !l->pass) c.message += (c.message.empty() ? "" : "; ") + l->summary;
      if (s.expectFail) c.message = "expect_fail case: " + c.message;
      apply_row_budget(c);
      if (writeImages && c.verdict != Verdict::Pass) {
        fs::path dir = fs::path(opt.outDir) / "images" / c.backend / fs::path(s.name).parent_path();
        write_case_images(ref.out, w.out, dir.string(), fs::path(s.name).filename().string(), c);
      }
    }
  } catch (const std::bad_alloc&) {   // judging in this process: the outputs were too big to compare
    c.verdict = Verdict::ResourceLimit;
    c.message = "out of memory while judging the outputs";
    c.cmp = CompareResult{};
  } catch (const std::exception& e) {   // a defect of the suite, reported as this case's failure
    c.verdict = Verdict::Fail;
    c.message = std::string("internal error: ") + e.what();
  }
  c.seconds = now_seconds() - t0;
  return c;
}

namespace {

std::map<std::string, std::string> run_environment() {
  std::map<std::string, std::string> env;
  struct utsname u{};
  if (uname(&u) == 0) env["host"] = std::string(u.sysname) + " " + u.release + " " + u.machine;
  env["cpus"] = std::to_string(sysconf(_SC_NPROCESSORS_ONLN));
  for (const char* v : {"GALLIUM_DRIVER", "LIBGL_ALWAYS_SOFTWARE", "EGL_PLATFORM", "LP_NUM_THREADS", "LP_PERF",
                        "DRAW_USE_LLVM", "MESA_MVP_DP4", "MESA_GL_VERSION_OVERRIDE"})
    if (const char* x = std::getenv(v)) env[v] = x;
  return env;
}

RunResults run_shard(const std::vector<std::string>& files, const RunOptions& opt, int index, int count,
                     Progress* progress) {
  RunResults r;
  for (size_t i = 0; i < files.size(); ++i) {
    if (static_cast<int>(i % count) != index) continue;
    for (const std::string& b : opt.backends) {
      CaseResult c = run_one(files[i], b, opt, true);
      if (progress) {
        progress->done++;
        if (verdict_is_failure(c.verdict)) progress->failed++;
      }
      if (!opt.quiet && verdict_is_failure(c.verdict))
        std::fprintf(stderr, "\r%-12s %s [%s] %s\n", std::string(verdict_name(c.verdict)).c_str(), c.caseName.c_str(),
                     c.backend.c_str(), c.message.substr(0, 160).c_str());
      r.cases.push_back(std::move(c));
    }
  }
  return r;
}

}  // namespace

std::vector<std::string> backend_disagreements(const RunResults& r) {
  // Two Mesa paths run the same driver code for vertices; their verdicts on a case must match.
  // A verdict that is the same on every real-GL backend agrees; ref:/mutant: backends are not GL.
  std::map<std::string, std::vector<const CaseResult*>> byCase;
  for (const CaseResult& c : r.cases)
    if (c.backend.rfind("ref", 0) != 0 && c.backend.rfind("mutant:", 0) != 0) byCase[c.caseName].push_back(&c);
  std::vector<std::string> out;
  for (auto& [name, rs] : byCase) {
    for (const CaseResult* c : rs)
      if (c->verdict != rs.front()->verdict) {
        std::string d = name + ":";
        for (const CaseResult* x : rs) d += " " + x->backend + "=" + std::string(verdict_name(x->verdict));
        out.push_back(d);
        break;
      }
  }
  return out;
}

int run_cases(const RunOptions& optIn) {
  RunOptions opt = optIn;
  if (opt.inputs.empty()) opt.inputs = {"cases"};
  const std::vector<DiscoveredInput> found = discover_inputs(opt.inputs);
  std::vector<std::string> all;
  for (const DiscoveredInput& d : found) all.push_back(d.path);
  std::vector<std::string> files;   // this shard's share of the catalogue (--shard i/n)
  for (size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % opt.shardCount) == opt.shardIndex) files.push_back(all[i]);
  // Refused before any case runs: results that would collide, an output folder that cannot take them.
  for (const std::string& clash : {duplicate_backends(opt.backends, backend_label_of), duplicate_case_names(found)})
    if (!clash.empty()) {
      std::fprintf(stderr, "ffconform: %s\n", clash.c_str());
      return 2;
    }
  std::optional<OutputDir> outDir;
  try {
    outDir.emplace(opt.outDir, static_cast<long>(files.size() * opt.backends.size()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ffconform: %s\n", e.what());
    return 2;
  }
  HelperGuard helpers;
  const pid_t runPid = getpid();
  double t0 = now_seconds();

  // Shared counters across the job processes.
  void* mem = mmap(nullptr, sizeof(Progress), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  Progress* progress = mem == MAP_FAILED ? nullptr : new (mem) Progress;
  if (progress) { progress->total = static_cast<long>(files.size() * opt.backends.size()); progress->start = t0; }

  RunResults results;
  int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(files.size())));
  if (jobs == 1) {
    pid_t ticker = -1;
    if (!opt.quiet && progress && (ticker = fork()) == 0) {
      die_with_parent(runPid);
      for (;;) { print_progress(*progress, false); usleep(500000); }
    }
    if (ticker > 0) helpers.add(ticker);
    results = run_shard(files, opt, 0, 1, progress);
    WorkerPool::process_pool().stop_all();
    if (ticker > 0) { kill(ticker, SIGKILL); waitpid(ticker, nullptr, 0); helpers.remove(ticker); }
  } else {
    // One process per job, forked before any GL or thread exists; each writes its share to JSON.
    std::vector<pid_t> kids;
    for (int k = 0; k < jobs; ++k) {
      pid_t pid = fork();
      if (pid == 0) {
        die_with_parent(runPid);
        RunResults part = run_shard(files, opt, k, jobs, progress);
        WorkerPool::process_pool().stop_all();
        write_results_json(part, (fs::path(opt.outDir) / (".job-" + std::to_string(k) + ".json")).string());
        _exit(0);
      }
      if (pid > 0) helpers.add(pid);
      kids.push_back(pid);
    }
    for (;;) {
      int alive = 0;
      for (pid_t p : kids) if (p > 0 && waitpid(p, nullptr, WNOHANG) == 0) ++alive;
      if (!opt.quiet && progress) print_progress(*progress, false);
      if (alive == 0) break;
      usleep(300000);
    }
    for (pid_t& p : kids) waitpid(p, nullptr, 0);
    std::vector<RunResults> parts;
    for (int k = 0; k < jobs; ++k) {
      fs::path p = fs::path(opt.outDir) / (".job-" + std::to_string(k) + ".json");
      try {
        parts.push_back(read_results_json(p.string()));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ffconform: job %d lost its results (%s)\n", k, e.what());
      }
      fs::remove(p);
    }
    results = merge_results(parts);
  }
  if (!opt.quiet && progress) print_progress(*progress, true);
  std::sort(results.cases.begin(), results.cases.end(), [](const CaseResult& a, const CaseResult& b) {
    return std::tie(a.caseName, a.backend) < std::tie(b.caseName, b.backend);
  });
  results.environment = run_environment();
  for (const CaseResult& c : results.cases)
    for (const char* k : {"GL_RENDERER", "GL_VERSION", "GL_VENDOR", "GL_SUBPIXEL_BITS"})
      if (auto it = c.info.find(k); it != c.info.end()) results.environment[c.backend + "." + k] = it->second;
  results.seconds = now_seconds() - t0;
  results.command = opt.command;

  std::map<Verdict, long> counts;
  for (const CaseResult& c : results.cases) counts[c.verdict]++;
  // The three files together or none (harness/run/output.h).
  std::vector<OutputFile> outputs = {
      {"results.json", [&](const std::string& p) { write_results_json(results, p); }},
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
    return 1;
  }

  bool ok = true;
  if (opt.requireAgreement) {
    std::vector<std::string> disagreements = backend_disagreements(results);
    for (const std::string& d : disagreements) std::fprintf(stderr, "ffconform: backends disagree: %s\n", d.c_str());
    if (!disagreements.empty()) ok = false;
  }
  std::string line;
  for (auto& [v, n] : counts) {
    line += " " + std::string(verdict_name(v)) + "=" + std::to_string(n);
    if (verdict_is_failure(v)) ok = false;
  }
  if (!opt.quiet || !ok)
    std::fprintf(stderr, "ffconform: %zu results in %.1fs:%s -> %s\n", results.cases.size(), results.seconds,
                 line.c_str(), (fs::path(opt.outDir) / "report.html").string().c_str());
  if (progress) munmap(progress, sizeof(Progress));
  return ok ? 0 : 1;
}

}  // namespace ff
