// One case on one backend: parse -> reference -> run -> compare -> judge -> record.
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "harness/base/clock.h"
#include "harness/case/error.h"
#include "harness/case/parser.h"
#include "harness/golden/golden.h"
#include "harness/judge/sensitivity.h"
#include "harness/report/variant_image.h"
#include "harness/run/budget.h"
#include "harness/run/discover.h"
#include "harness/worker/contained_reference.h"
#include "harness/worker/worker_pool.h"
#include "harness/judge/compare.h"
#include "harness/judge/deviation_rules.h"
#include "harness/judge/verdict.h"
#include "harness/run/runner.h"
#include "harness/worker/worker.h"

namespace fs = std::filesystem;

namespace ff {
namespace {

// A problem with the inputs (case text, golden), not with the backend: the run exits 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

CompareBounds bounds_for(const ref::ErrorBounds& e, const Scene& s) {
  CompareBounds b;
  b.color = e.color;
  b.position = e.position;
  b.depth = e.depth;
  b.clipW = e.clipW;
  // The colour layer compares only pixels one primitive may write, with §3.4.1's t (and §3.5.1's
  // barycentrics) at the fragment's own centre. 1.5 pixels of colour gradient stays as slack because
  // §3.4.2 "replicates" wide-line fragments, which may mean each replica carries its column's data
  // while the reference evaluates t at every replica's centre; which reading the spec takes is open
  // (without the slack llvmpipe fails 64 results over 33 line cases by up to 0.043).
  b.pixelColor = e.color + 1.5 * e.gradient;
  b.derivation = e.derivation;
  b.colorTieDraws = e.colorTieDraws;
  for (const ToleranceOverride& t : s.tolerances) {
    if (t.name == "color") {
      b.color = t.value;
      b.pixelColor = std::max(b.pixelColor, t.value);
    }
    if (t.name == "position") b.position = t.value;
    if (t.name == "depth") b.depth = t.value;
    b.derivation += "; @tolerance " + t.name + " (" + t.reason + ")";
  }
  return b;
}

// The reference the backend is judged against: the oracle's fresh golden, or (with --live-reference)
// the live tier. A missing or stale golden is an input error, never a silent fallback.
RefRun reference_for(const Scene& s, const CaseContext& ctx, std::string& source) {
  if (ctx.liveReference) {
    source = "live reference, " + std::string(tier_name(ctx.liveTier));
    return run_reference(s, RefOptions{ctx.liveTier, {}, true});
  }
  if (ctx.root.empty())
    throw InputError("no project root (a folder with cases/ and golden/) above " + s.file +
                     ", so no golden; pass --root DIR, or --live-reference to compare against a live tier");
  std::optional<Golden> g = load_golden(ctx.root, s);
  const std::string path = golden_path(ctx.root, s);
  if (!g)
    throw InputError("no golden " + path + "; bless it (ffconform bless " + s.file +
                     "), or pass --live-reference to compare against a live tier");
  if (golden_is_stale(*g, s))
    throw InputError("golden " + path + " is stale: " + golden_staleness(*g, s) + "; re-bless it (ffconform bless " +
                     s.file + "), or pass --live-reference");
  source = "golden (" + g->tier + " oracle) " + path;
  return RefRun{std::move(g->out), g->bounds, {}, {}};
}

WorkerLimits limits_for(const CaseContext& ctx) {
  return WorkerLimits{ctx.timeoutSeconds, ctx.maxMemoryBytes ? ctx.maxMemoryBytes : default_max_memory(1)};
}

// The reference's own fate, when it did not answer, as this case's verdict: its timeout and memory
// limit are the case's; a crash or garbage of the reference is the suite's defect, so FAIL.
Verdict verdict_for_reference(WorkerStatus s) {
  if (s == WorkerStatus::Timeout) return Verdict::Timeout;
  if (s == WorkerStatus::ResourceLimit) return Verdict::ResourceLimit;
  if (s == WorkerStatus::Unsupported) return Verdict::Unsupported;
  return Verdict::Fail;
}

// Plays the implementation under test: a real-GL worker (kept alive across cases unless --isolate), or
// a reference tier or mutant in a contained child of its own.
WorkerResult run_backend(const Scene& s, const Backend& backend, const CaseContext& ctx) {
  if (const auto* gl = std::get_if<GlBackend>(&backend.kind))
    return ctx.isolate ? run_in_worker(s, *gl, limits_for(ctx))
                       : WorkerPool::process_pool().run(s, *gl, limits_for(ctx));
  RefOptions ro;
  if (const auto* t = std::get_if<RefTierBackend>(&backend.kind)) ro.tier = t->tier;
  if (const auto* m = std::get_if<MutantBackend>(&backend.kind)) {  // a mutant plays a float32 implementation
    ro.tier = Tier::Float;
    ro.variants.mutant = m->mutant;
  }
  RefRun run;
  std::string note;
  WorkerResult w =
      run_reference_contained([&](std::string&) { return run_reference(s, ro); }, limits_for(ctx), run, note);
  w.out = std::move(run.out);
  if (w.status != WorkerStatus::Ok) return w;
  w.out.info.push_back({"GL_RENDERER", "ffconform reference (" + std::string(tier_name(ro.tier)) + ")"});
  // The reference models every state a case may name, so it meets every @requires by construction.
  w.out.info.push_back({"ffconform.models-every-requirement", "1"});
  if (s.expect.feedbackType) {  // its typed feedback pass, as a conforming GL would return it
    w.out.feedbackType = s.expect.feedbackType;
    w.out.feedback = feedback_stream(s, w.out);
  }
  // A sensitivity mutant is the correct reference with its outputs moved afterwards (sensitivity.h).
  if (is_sensitivity_mutant(ro.variants.mutant))
    w.out.info.push_back({"sensitivity", apply_sensitivity(ro.variants.mutant, s, w.out)});
  return w;
}

const DeviationList* rules_for(const std::string& label, const CaseContext& ctx, DeviationList& local) {
  if (ctx.rules)
    if (auto it = ctx.rules->find(label); it != ctx.rules->end()) return &it->second;
  if (ctx.root.empty()) return nullptr;
  local = load_deviations(deviations_path(ctx.root, label));
  return &local;
}

}  // namespace

CaseResult run_scene(const Scene& s, const Backend& backend, const CaseContext& ctx) {
  CaseResult c;
  c.file = s.file;
  c.caseName = s.name;
  c.title = s.title;
  c.tags = s.tags;
  c.backend = backend.label();
  const double t0 = now_seconds();
  try {
    // reference
    std::string source;
    RefRun ref;
    // A golden is read here (bounded by kMaxGoldenBytes; its problems are input errors, exit 2); a live
    // reference is computed in a contained child, under the case's timeout and memory limit.
    WorkerResult rw;
    rw.status = WorkerStatus::Ok;
    if (ctx.liveReference)
      rw = run_reference_contained([&](std::string& note) { return reference_for(s, ctx, note); }, limits_for(ctx), ref,
                                   source);
    else
      ref = reference_for(s, ctx, source);
    if (rw.status != WorkerStatus::Ok) {
      c.verdict = verdict_for_reference(rw.status);
      c.message = "reference: " + rw.message;
      c.stderrTail = rw.stderrTail;
      c.seconds = now_seconds() - t0;
      return c;
    }
    c.info["reference"] = source;
    c.bounds = bounds_for(ref.bounds, s);
    // run
    WorkerResult w = run_backend(s, backend, ctx);
    c.signal = w.signal;
    c.stderrTail = w.stderrTail;
    for (auto& [k, v] : w.out.info)  // GL_EXTENSIONS served @requires in judge(); kilobytes, not kept
      if (k != "GL_EXTENSIONS") c.info[k] = v;
    if (w.status == WorkerStatus::Unsupported) c.info["ffconform.unsupported"] = "backend";
    // compare
    const bool ok = w.status == WorkerStatus::Ok;
    if (ok) c.cmp = compare_outputs(s, ref.out, w.out, c.bounds);
    // judge: the magnitudes (a live double run when the reference came from a golden) only matter for
    // a failure, where they give the loose bound and the rules' clip magnitude.
    JudgeContext jc;
    DeviationList local;
    jc.ref = &ref.out;
    jc.bounds = &c.bounds;
    if (ok && !c.cmp.passed()) {
      if (ref.magnitudes.extent == 0) {  // a golden holds no magnitudes: a live double run, contained too
        RefRun live;
        std::string note;
        if (run_reference_contained(
                [&](std::string&) {
                  return run_reference(s, RefOptions{Tier::Double, {}, true});
                },
                limits_for(ctx), live, note)
                .status == WorkerStatus::Ok)
          ref.magnitudes = live.magnitudes;
      }
      jc.loose = ref::loose_bounds(ref.bounds, ref.magnitudes);
      jc.clipMagnitude = ref.magnitudes.clip;
      jc.rules = rules_for(c.backend, ctx, local);
      c.info["loose bound"] = jc.loose->derivation;
    }
    const Judgement j = judge(s, WorkerOutcome{w.status, w.message, ok ? &w.out : nullptr}, ok ? &c.cmp : nullptr, jc);
    c.verdict = j.verdict;
    c.message = j.message;
    c.deviation = j.deviation;
    apply_row_budget(c);  // PASS keeps summaries and worst margins, not every row
    // record
    // With a variant every case keeps its pictures, so the variant has the two to stand beside.
    if (!ctx.imagesDir.empty() && ok && (c.verdict != Verdict::Pass || !ctx.variant.empty())) {
      fs::path dir = fs::path(ctx.imagesDir) / c.backend / fs::path(s.name).parent_path();
      write_case_images(ref.out, w.out, dir.string(), fs::path(s.name).filename().string(), c);
      if (!ctx.variant.empty())
        write_variant_image(s, parse_named_variant(ctx.variant), ctx.variantTier, dir.string(),
                            fs::path(s.name).filename().string(), c);
    }
  } catch (const std::bad_alloc&) {  // judging in this process: the outputs were too big to compare
    c.verdict = Verdict::ResourceLimit;
    c.message = "out of memory while judging the outputs";
    c.cmp = CompareResult{};
  } catch (const InputError& e) {
    c.verdict = Verdict::Fail;
    c.message = std::string("input error: ") + e.what();
    c.info["ffconform.error"] = "input";
  } catch (const DeviationFileError& e) {
    c.verdict = Verdict::Fail;
    c.message = std::string("input error: ") + e.what();
    c.info["ffconform.error"] = "input";
  } catch (const std::exception& e) {  // a defect of the suite, reported as this case's failure
    c.verdict = Verdict::Fail;
    c.message = std::string("internal error: ") + e.what();
  }
  c.seconds = now_seconds() - t0;
  return c;
}

CaseResult run_one(const std::string& caseFile, const Backend& backend, const CaseContext& ctx) {
  if (std::string why = entry_problem(caseFile); !why.empty()) {  // a FIFO, a device, a link loop
    CaseResult c;
    c.file = caseFile;
    c.caseName = scene_name_for(caseFile);
    c.backend = backend.label();
    c.verdict = Verdict::Fail;
    c.message = "input error: " + caseFile + ": " + why;
    c.info["ffconform.error"] = "input";
    return c;
  }
  Scene s;
  try {
    s = parse_case_file(caseFile);  // parse
  } catch (const UserError& e) {
    CaseResult c;
    c.file = caseFile;
    c.caseName = scene_name_for(caseFile);
    c.backend = backend.label();
    c.verdict = Verdict::Fail;
    c.message = std::string("input error: bad case file: ") + e.what();
    c.info["ffconform.error"] = "input";
    return c;
  }
  return run_scene(s, backend, ctx);
}

std::string result_signature(const CaseResult& c) {
  std::string sig(verdict_name(c.verdict));
  if (c.verdict == Verdict::KnownDeviation && c.deviation) return sig + ":" + c.deviation->rule;
  if (c.verdict == Verdict::Pass) return sig;
  Scene none;
  const std::string parts = describe_parts(failing_parts(none, c.cmp));
  return parts.empty() ? sig : sig + ":" + parts;
}

}  // namespace ff
