// The CI gate cannot go green by accident: the ffconform binary's exit status and output under a killed
// job, concurrent runs, stale job files, another working directory, bad flag values, an absent GPU and
// --quiet. Expected exit statuses are the documented ones (harness/run/exit_status.h); expected verdicts
// are those the catalogue documents (golden/deviations/*.txt, docs/catalogue.md).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const std::string kBin = std::string(FF_BINARY_DIR) + "/tools/ffconform";
const std::string kSrc = FF_SOURCE_DIR;

struct Ran {
  int status = -1;  // exit status, or 128 + signal
  std::string output;
};

// Runs a shell command, capturing stdout and stderr together.
Ran sh(const std::string& cmd) {
  Ran r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

fs::path temp_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() / ("ff_gate_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}

std::string cases(std::initializer_list<const char*> names) {
  std::string s;
  for (const char* n : names) s += " " + kSrc + "/cases/" + n + ".case";
  return s;
}

// Children of `pid` (Linux /proc).
std::vector<pid_t> children_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> out;
  for (pid_t c; in >> c;) out.push_back(c);
  return out;
}

// Enough cases on a real-GL backend (a worker process per case) that a job is still running when the
// test kills it.
const std::string kSlowCases = kSrc + "/cases/clip " + kSrc + "/cases/raster";

// Starts `ffconform run` in the background; returns its pid. Output goes to `log`.
pid_t spawn_run(const std::string& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = "exec " + kBin + " run " + args + " > " + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_status(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A SIGKILLed job: the run exits 3 (incomplete), names the results it lacks, and never merges the job
// files an earlier run left in the same --out.
TEST(Gate, KilledJobMakesTheRunIncompleteAndNamesTheMissingCases) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  const fs::path out = temp_dir("killed");
  // Files an earlier, killed run could have left: neither name may be read by this run.
  for (const char* stale : {".job-0.json", ".job-1.json"}) {
    std::ofstream(out / stale) << R"({"cases":[{"case":"stale/from_another_run","backend":"osmesa-llvmpipe",)"
                               << R"("verdict":"PASS","file":"x.case"}],"environment":{},"seconds":0,"command":""})";
  }
  const pid_t run =
      spawn_run("--backend osmesa -j 2 --quiet --no-report --out " + out.string() + " " + kSlowCases, out / "log.txt");
  std::vector<pid_t> jobs;
  for (int i = 0; i < 200 && jobs.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    jobs = children_of(run);
  }
  ASSERT_GE(jobs.size(), 2u) << "the run never forked its jobs";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(jobs[1], SIGKILL);
  const int status = wait_status(run);
  const std::string log = slurp(out / "log.txt");
  EXPECT_EQ(status, 3) << log;
  EXPECT_NE(log.find("killed by signal 9"), std::string::npos) << log;
  EXPECT_NE(log.find("no result"), std::string::npos) << log;
  ASSERT_TRUE(fs::exists(out / "results.json")) << log;
  const json r = read_json(out / "results.json");
  long missing = 0;
  for (const json& c : r["cases"]) {
    EXPECT_NE(c["case"], "stale/from_another_run");
    if (c["message"].get<std::string>().rfind("no result", 0) == 0) {
      ++missing;
      EXPECT_NE(log.find(c["case"].get<std::string>()), std::string::npos) << "missing case not named";
    }
  }
  EXPECT_GT(missing, 0);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string().rfind(".run-", 0), 0u) << "job folder left behind: " << e.path();
  fs::remove_all(out);
}

// Two runs into one --out at the same time: each either succeeds with its full results or refuses with a
// lock error; neither exits 0 with an empty or partial results.json.
TEST(Gate, ConcurrentRunsIntoOneOutNeverGiveAnEmptyGreenRun) {
  const fs::path out = temp_dir("concurrent");
  const std::string args =
      "--backend ref:float -j 2 --quiet --no-report --out " + out.string() + " " + kSrc + "/cases/clip";
  const pid_t a = spawn_run(args, out / "a.txt");
  const pid_t b = spawn_run(args, out / "b.txt");
  const int sa = wait_status(a), sb = wait_status(b);
  const std::string la = slurp(out / "a.txt"), lb = slurp(out / "b.txt");
  for (auto [s, l] : {std::pair{sa, la}, std::pair{sb, lb}}) {
    if (s == 0) {
      EXPECT_EQ(l.find("another ffconform run"), std::string::npos) << l;
    } else {
      EXPECT_EQ(s, 2) << l;
      EXPECT_NE(l.find("another ffconform run"), std::string::npos) << l;
    }
  }
  EXPECT_TRUE(sa == 0 || sb == 0) << la << lb;
  const json r = read_json(out / "results.json");
  EXPECT_GT(r["cases"].size(), 20u);  // cases/clip has more than 20 cases, one backend
  fs::remove_all(out);
}

// The main job's command from another folder, with absolute paths, judges as it does from the root
// (the root is found from the case files): same verdicts, the same deviation rules and goldens.
TEST(Gate, VerdictsDoNotDependOnTheWorkingDirectory) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  const fs::path out = temp_dir("cwd");
  const std::string list = cases({"extreme/spot_cutoff0_aligned", "raster/line_flat_shading", "clip/line_in_to_out",
                                  "lighting/material_back_per_vertex"});
  const Ran fromRoot = sh("cd " + kSrc + " && " + kBin + " run --backend osmesa,egl --require-agreement -j 2 --out " +
                          (out / "root").string() + list);
  const Ran fromTmp = sh("cd " + out.string() + " && " + kBin +
                         " run --backend osmesa,egl --require-agreement -j 2 --out " + (out / "tmp").string() + list);
  EXPECT_EQ(fromRoot.status, 0) << fromRoot.output;
  EXPECT_EQ(fromTmp.status, fromRoot.status) << fromTmp.output;
  auto verdicts = [](const fs::path& p) {
    std::vector<std::string> v;
    const json r = read_json(p);
    for (const json& c : r["cases"])
      v.push_back(c["case"].get<std::string>() + " " + c["backend"].get<std::string>() + " " +
                  c["verdict"].get<std::string>());
    return v;
  };
  const auto a = verdicts(out / "root" / "results.json"), b = verdicts(out / "tmp" / "results.json");
  EXPECT_EQ(a, b);
  EXPECT_NE(std::find(a.begin(), a.end(), "extreme/spot_cutoff0_aligned osmesa-llvmpipe KNOWN-DEVIATION"), a.end())
      << testing::PrintToString(a);
  EXPECT_NE(fromTmp.output.find("golden/deviations/osmesa-llvmpipe.txt"), std::string::npos) << fromTmp.output;
  fs::remove_all(out);
}

// Bad flag values are usage errors (exit 2) with a hint at the valid value.
TEST(Gate, BadFlagValuesExitTwoWithASuggestion) {
  const std::string c = cases({"clip/line_in_to_out"});
  const Ran backend = sh(kBin + " run --backend osmsea" + c);
  EXPECT_EQ(backend.status, 2) << backend.output;
  EXPECT_NE(backend.output.find("did you mean 'osmesa'"), std::string::npos) << backend.output;
  const Ran tier = sh(kBin + " run --backend ref:flaot" + c);
  EXPECT_EQ(tier.status, 2) << tier.output;
  EXPECT_NE(tier.output.find("did you mean 'ref:float'"), std::string::npos) << tier.output;
  const Ran timeout = sh(kBin + " run --timeout abc" + c);
  EXPECT_EQ(timeout.status, 2) << timeout.output;
  EXPECT_NE(timeout.output.find("e.g. 60"), std::string::npos) << timeout.output;
  for (const char* t : {"nan", "-1", "inf"}) EXPECT_EQ(sh(kBin + " run --timeout " + t + c).status, 2) << t;
  const Ran jobs = sh(kBin + " run -j abc" + c);
  EXPECT_EQ(jobs.status, 2) << jobs.output;
  EXPECT_NE(jobs.output.find("e.g. 2"), std::string::npos) << jobs.output;
  const Ran option = sh(kBin + " run --qiuet" + c);
  EXPECT_EQ(option.status, 2) << option.output;
  EXPECT_NE(option.output.find("did you mean '--quiet'"), std::string::npos) << option.output;
  for (const char* s : {"0/2x", "0/2/3", "0/99999999999", "2/2"})
    EXPECT_EQ(sh(kBin + " run --shard " + std::string(s) + c).status, 2) << s;
  EXPECT_EQ(sh("GTEST_SHARD_INDEX=5 GTEST_TOTAL_SHARDS=2 " + kBin + " run" + c).status, 2);
  EXPECT_EQ(sh(kBin + " run /nonexistent/x.case").status, 2);
  EXPECT_EQ(sh(kBin + " bless").status, 2);  // a path or --all
  for (const char* sub : {"run", "check", "bless", "bench", "report", "mutants", "list"})
    EXPECT_EQ(sh(kBin + " " + sub + " --help").status, 0) << sub;
  const Ran version = sh(kBin + " --version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("ffconform "), std::string::npos);
}

// No case selected is an incomplete run, not a green one.
TEST(Gate, NoCaseSelectedIsIncomplete) {
  const fs::path d = temp_dir("empty");
  fs::create_directories(d / "x.case");
  EXPECT_EQ(sh(kBin + " run --backend ref:float --out " + (d / "out").string() + " " + d.string()).status, 3);
  EXPECT_EQ(sh(kBin + " run --backend ref:float --out " + (d / "out").string() + " " + (d / "x.case").string()).status,
            3);
  fs::remove_all(d);
}

// A backend that cannot run (egl-device without a GPU) is an incomplete run unless --allow-unsupported.
TEST(Gate, UnavailableBackendIsNotGreenUnlessAllowed) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  const fs::path out = temp_dir("device");
  const std::string c = cases({"clip/line_in_to_out"});
  const Ran plain = sh(kBin + " run --backend egl-device --quiet --out " + out.string() + c);
  const json r = read_json(out / "results.json");
  ASSERT_EQ(r["cases"].size(), 1u);
  if (r["cases"][0]["verdict"] != "UNSUPPORTED") GTEST_SKIP() << "this machine has a GPU: " << plain.output;
  EXPECT_EQ(plain.status, 3) << plain.output;
  EXPECT_NE(plain.output.find("--allow-unsupported"), std::string::npos) << plain.output;
  EXPECT_EQ(sh(kBin + " run --backend egl-device --allow-unsupported --quiet --out " + out.string() + c).status, 0);
  fs::remove_all(out);
}

// --quiet still names every result that is not PASS, with its message (ctest --output-on-failure
// shows it). The mutant's strict spot edge fails spot_cutoff0_aligned (docs/mutants.md).
TEST(Gate, QuietShowsTheFailingCaseAndItsMessage) {
  const fs::path out = temp_dir("quiet");
  const Ran r = sh(kBin + " run --backend mutant:spot-strict-edge --quiet --no-report --out " + out.string() +
                   cases({"extreme/spot_cutoff0_aligned", "clip/line_in_to_out"}));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL             extreme/spot_cutoff0_aligned [mutant:spot-strict-edge]"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("values within bounds"), std::string::npos) << r.output;  // the vertex layer's summary
  EXPECT_EQ(r.output.find("clip/line_in_to_out"), std::string::npos) << r.output;   // a PASS stays quiet
  fs::remove_all(out);
}

// llvmpipe's clipped vertex from 1e6 w is 0.047 px off: beyond the tight bound, within the loose one
// (docs/error-model.md §6). QUALITY-WARNING is green unless --warnings-fail, and JUnit shows it.
TEST(Gate, QualityWarningIsShownAndFailsOnlyWhenAsked) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  const fs::path out = temp_dir("qw");
  const std::string c =
      " --backend osmesa --quiet --no-report --out " + out.string() + cases({"clip/line_far_endpoint_1e6"});
  const Ran plain = sh(kBin + " run" + c);
  EXPECT_EQ(plain.status, 0) << plain.output;
  EXPECT_NE(plain.output.find("QUALITY-WARNING  clip/line_far_endpoint_1e6 [osmesa-llvmpipe]"), std::string::npos)
      << plain.output;
  EXPECT_NE(slurp(out / "junit.xml").find("QUALITY-WARNING"), std::string::npos);
  EXPECT_EQ(sh(kBin + " run --warnings-fail" + c).status, 1);
  fs::remove_all(out);
}

// A stale golden is an error unless --live-reference says otherwise (the root is a copy of the
// project's cases and goldens for one case, with the case text edited).
TEST(Gate, StaleGoldenIsAnInputError) {
  const fs::path root = temp_dir("stale");
  fs::create_directories(root / "cases" / "clip");
  fs::create_directories(root / "golden" / "cases" / "clip");
  fs::copy_file(kSrc + "/golden/cases/clip/line_in_to_out.golden", root / "golden/cases/clip/line_in_to_out.golden");
  std::ofstream(root / "cases/clip/line_in_to_out.case")
      << slurp(kSrc + "/cases/clip/line_in_to_out.case") << "# edit\n";
  const std::string c = " --backend ref:double --quiet --no-report --out " + (root / "out").string() + " " +
                        (root / "cases/clip/line_in_to_out.case").string();
  const Ran stale = sh(kBin + " run" + c);
  EXPECT_EQ(stale.status, 2) << stale.output;
  EXPECT_NE(stale.output.find("is stale"), std::string::npos) << stale.output;
  EXPECT_EQ(sh(kBin + " run --live-reference" + c).status, 0);
  fs::remove(root / "golden/cases/clip/line_in_to_out.golden");
  const Ran missing = sh(kBin + " run" + c);
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("no golden"), std::string::npos) << missing.output;
  fs::remove_all(root);
}

}  // namespace
