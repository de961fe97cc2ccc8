// Tests of the runner's pieces that need no GL: case discovery, the root, backends, the agreement check.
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
             result("b", "osmesa-llvmpipe", Verdict::KnownDeviation),
             result("b", "egl-llvmpipe", Verdict::KnownDeviation)};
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

// A deviation one path's list documents and the other's does not (OSMesa's float buffer, say) is an
// asymmetry the lists explain; the same verdicts with the rule in both lists are a disagreement.
TEST(BackendAgreement, OnePathsListedDeviationAgainstPassIsDocumented) {
  CaseResult known = result("a", "osmesa-llvmpipe", Verdict::KnownDeviation);
  known.deviation = Deviation("color-sum-unclamped", "GL 2.1 §3.10", "sum unclamped");
  RunResults r;
  r.cases = {known, result("a", "egl-llvmpipe", Verdict::Pass)};
  std::map<std::string, DeviationList> rules;
  rules["osmesa-llvmpipe"].rules = {*known.deviation};
  rules["egl-llvmpipe"].rules = {};
  EXPECT_TRUE(backend_disagreements(r, rules).empty());
  rules["egl-llvmpipe"].rules = {*known.deviation};  // EGL lists it too, yet passes: a disagreement
  EXPECT_EQ(backend_disagreements(r, rules).size(), 1u);
  EXPECT_EQ(backend_disagreements(r).size(), 1u);  // no lists given: nothing documents it
}

TEST(BackendAgreement, FailAgainstKnownDeviationIsNeverDocumented) {
  CaseResult known = result("a", "osmesa-llvmpipe", Verdict::KnownDeviation);
  known.deviation = Deviation("r", "§", "why");
  RunResults r;
  r.cases = {known, result("a", "egl-llvmpipe", Verdict::Fail)};
  std::map<std::string, DeviationList> rules;
  rules["osmesa-llvmpipe"].rules = {*known.deviation};
  rules["egl-llvmpipe"].rules = {};
  EXPECT_EQ(backend_disagreements(r, rules).size(), 1u);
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
  CaseContext ctx;
  ctx.root = FF_SOURCE_DIR;
  const CaseResult c = run_one(std::string(FF_SOURCE_DIR) + "/cases/extreme/attenuation_all_zero.case",
                               parse_any_backend("ref:double"), ctx);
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
  ASSERT_EQ(files.size(), 3u);  // a.case, b/z.case, and the named missing file (reported later as its error)
  EXPECT_NE(files[0].find("a.case"), std::string::npos);
  EXPECT_NE(files[1].find("b/z.case"), std::string::npos);
  EXPECT_NE(files[2].find("missing.case"), std::string::npos);
  fs::remove_all(dir);
}

// The root is the nearest folder above the case files with cases/ and golden/, wherever ffconform runs.
TEST(Root, FoundAboveTheCaseFilesAndCheckedWhenGiven) {
  namespace fs = std::filesystem;
  const std::string src = fs::weakly_canonical(FF_SOURCE_DIR).string();
  EXPECT_EQ(find_project_root({src + "/cases/clip/line_in_to_out.case"}, ""), src);
  EXPECT_EQ(find_project_root({"/nonexistent/x.case"}, ""), "");
  EXPECT_THROW(find_project_root({}, "/nonexistent"), std::invalid_argument);
  fs::path other = fs::temp_directory_path() / "ff_root_test";
  fs::create_directories(other / "cases");
  fs::create_directories(other / "golden");
  EXPECT_THROW(find_project_root({src + "/cases/a.case", (other / "cases/b.case").string()}, ""),
               std::invalid_argument);
  fs::remove_all(other);
}

// Backends are parsed once, into the variant, with a hint for a misspelling.
TEST(Backends, ParsedOnceWithAHint) {
  EXPECT_EQ(parse_any_backend("egl").label(), "egl-llvmpipe");
  EXPECT_EQ(parse_any_backend("ref").label(), "ref:double");
  EXPECT_EQ(parse_any_backend("ref:long-double").label(), "ref:long-double");
  EXPECT_EQ(parse_any_backend("mutant:no-normalize").label(), "mutant:no-normalize");
  EXPECT_TRUE(parse_any_backend("osmesa:softpipe").is_gl());
  for (auto [bad, hint] : {std::pair{"osmsea", "'osmesa'"}, std::pair{"ref:flaot", "'ref:float'"},
                           std::pair{"mutant:no-normalise", "'mutant:no-normalize'"}}) {
    try {
      parse_any_backend(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("did you mean ") + hint), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ff
