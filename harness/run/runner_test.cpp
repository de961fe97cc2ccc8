// Tests of the runner's pieces that need no GL: case discovery and the backend-agreement check.
// Expected values are by construction of the inputs (hand-built results).
#include "harness/run/runner.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace ff {
namespace {

CaseResult result(const std::string& name, const std::string& backend, Verdict v) {
  CaseResult c;
  c.caseName = name;
  c.backend = backend;
  c.verdict = v;
  return c;
}

TEST(BackendAgreement, SameVerdictsAgree) {
  RunResults r;
  r.cases = {result("a", "osmesa-llvmpipe", Verdict::Pass), result("a", "egl-llvmpipe", Verdict::Pass),
             result("b", "osmesa-llvmpipe", Verdict::KnownDeviation), result("b", "egl-llvmpipe", Verdict::KnownDeviation)};
  EXPECT_TRUE(backend_disagreements(r).empty());
}

TEST(BackendAgreement, DifferentVerdictsAreReportedWithEveryBackend) {
  RunResults r;
  r.cases = {result("a", "osmesa-llvmpipe", Verdict::Pass), result("a", "egl-llvmpipe", Verdict::Fail),
             result("b", "osmesa-llvmpipe", Verdict::Pass), result("b", "egl-llvmpipe", Verdict::Pass)};
  auto d = backend_disagreements(r);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "a: osmesa-llvmpipe=PASS egl-llvmpipe=FAIL");
}

TEST(BackendAgreement, ReferenceAndMutantBackendsAreNotCompared) {
  RunResults r;
  r.cases = {result("a", "osmesa-llvmpipe", Verdict::Pass), result("a", "ref:float", Verdict::Fail),
             result("a", "mutant:no-normalize", Verdict::Fail)};
  EXPECT_TRUE(backend_disagreements(r).empty());
}

// A robustness case whose output holds NaN fails by decide()'s rule, and the message must say so
// (it said "all layers within bounds"). The reference as the implementation keeps NaN: in this case
// att = 1/0 = inf and inf * 0 = NaN where n.L = 0 (the case's own hand derivation).
TEST(RunOne, RobustnessFailureForNaNPixelsSaysWhy) {
  RunOptions opt;
  opt.root = FF_SOURCE_DIR;
  const CaseResult c = run_one(std::string(FF_SOURCE_DIR) + "/cases/extreme/attenuation_all_zero.case", "ref:double", opt, false);
  EXPECT_EQ(c.verdict, Verdict::Fail);
  EXPECT_GT(c.cmp.nanPixels, 0);
  EXPECT_NE(c.message.find("NaN pixel(s) in the image"), std::string::npos) << c.message;
}

TEST(Discovery, FindsCaseFilesRecursivelySortedAndKeepsExplicitFiles) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "ff_runner_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "b");
  for (const char* f : {"b/z.case", "a.case", "b/notes.txt"}) std::ofstream(dir / f) << "# x\n";
  auto files = discover_cases({dir.string(), (dir / "missing.case").string()});
  ASSERT_EQ(files.size(), 3u);   // a.case, b/z.case, and the named missing file (reported later as its error)
  EXPECT_NE(files[0].find("a.case"), std::string::npos);
  EXPECT_NE(files[1].find("b/z.case"), std::string::npos);
  EXPECT_NE(files[2].find("missing.case"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ff
