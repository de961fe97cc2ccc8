// Every verdict transition of judge(); expected verdicts are the rules of verdict.h applied by hand.
#include "harness/judge/verdict.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/judge/deviation_rules.h"

namespace ff {
namespace {

CompareResult passing() { return CompareResult{}; }  // no layer ran: passes

// A vertex layer failing by one colour row (ref 1, GL 0.5) of a bound 0.01.
CompareResult failing_colour() {
  CompareResult c;
  c.vertices.ran = true;
  c.vertices.pass = false;
  c.vertices.failures = 1;
  c.vertices.summary = "1 colour off";
  c.rows.push_back(VertexRow{0, 0, "g", 1.0, 0.5, -0.5, 0.01, 0.01 - 0.5, false});
  return c;
}

Scene flat_scene() {
  Scene s;
  s.calls.push_back(Call{Op::ShadeModel, {gl::FLAT}, {}, 1, 1});
  return s;
}

const Outputs kNoOutputs;

Verdict verdict_of(const Scene& s, WorkerStatus w, const CompareResult* cmp, const DeviationList* rules = nullptr) {
  JudgeContext jc;
  jc.ref = &kNoOutputs;
  jc.rules = rules;
  return judge(s, WorkerOutcome{w, "worker says", &kNoOutputs}, cmp, jc).verdict;
}

TEST(Verdict, NamesComeFromTheList) {
  EXPECT_EQ(verdict_name(Verdict::Pass), "PASS");
  EXPECT_EQ(verdict_name(Verdict::KnownDeviation), "KNOWN-DEVIATION");
  EXPECT_EQ(verdict_name(Verdict::QualityWarning), "QUALITY-WARNING");
  EXPECT_EQ(verdict_name(Verdict::BadOutput), "BAD-OUTPUT");
  for (Verdict v : kAllVerdicts) EXPECT_EQ(verdict_from_name(verdict_name(v)), v);
  EXPECT_EQ(verdict_from_name("pass"), std::nullopt);  // names are exact
}

TEST(Verdict, PassAndFail) {
  Scene s;
  CompareResult p = passing(), f = failing_colour();
  EXPECT_EQ(verdict_of(s, WorkerStatus::Ok, &p), Verdict::Pass);
  EXPECT_EQ(verdict_of(s, WorkerStatus::Ok, &f), Verdict::Fail);
}

TEST(Verdict, RuleExplainsOnlyScenesThatShowItsBehaviour) {
  const DeviationList rules = parse_deviations("flat | feedback-not-flat | §2.14.7 | feedback not flat\n", "d.txt");
  CompareResult f = failing_colour();
  EXPECT_EQ(verdict_of(flat_scene(), WorkerStatus::Ok, &f, &rules), Verdict::KnownDeviation);
  EXPECT_EQ(verdict_of(Scene{}, WorkerStatus::Ok, &f, &rules), Verdict::Fail);  // no ShadeModel FLAT
  CompareResult p = passing();
  EXPECT_EQ(verdict_of(flat_scene(), WorkerStatus::Ok, &p, &rules), Verdict::Pass);
}

TEST(Verdict, ExpectFailInverts) {
  Scene s;
  s.expectFail = true;
  CompareResult p = passing(), f = failing_colour();
  EXPECT_EQ(verdict_of(s, WorkerStatus::Ok, &f), Verdict::Pass);            // it must fail, and it does
  EXPECT_EQ(verdict_of(s, WorkerStatus::Ok, &p), Verdict::UnexpectedPass);  // the checker let a wrong scene through
}

TEST(Verdict, WorkerFatesWinOverEverything) {
  Scene s;
  CompareResult p = passing();
  EXPECT_EQ(verdict_of(s, WorkerStatus::Crash, &p), Verdict::Crash);
  EXPECT_EQ(verdict_of(s, WorkerStatus::Timeout, nullptr), Verdict::Timeout);
  EXPECT_EQ(verdict_of(s, WorkerStatus::Unsupported, nullptr), Verdict::Unsupported);
  EXPECT_EQ(verdict_of(s, WorkerStatus::BadOutput, &p), Verdict::BadOutput);
  s.expectFail = true;
  EXPECT_EQ(verdict_of(s, WorkerStatus::Crash, nullptr), Verdict::Crash);  // no inversion of a crash
  JudgeContext jc;
  EXPECT_EQ(judge(s, WorkerOutcome{WorkerStatus::Crash, "killed by SIGSEGV", nullptr}, nullptr, jc).message,
            "killed by SIGSEGV");
}

TEST(Verdict, RequiresNotMetIsUnsupported) {
  Scene s;
  s.requires_ = {"GL_ARB_x"};
  Outputs gl;
  gl.info = {{"GL_VERSION", "4.5"}, {"GL_EXTENSIONS", "GL_ARB_x_y GL_EXT_z"}};
  CompareResult p = passing();
  JudgeContext jc;
  const Judgement j = judge(s, WorkerOutcome{WorkerStatus::Ok, "", &gl}, &p, jc);
  EXPECT_EQ(j.verdict, Verdict::Unsupported);  // GL_ARB_x_y is another extension
  EXPECT_EQ(j.message, "@requires GL_ARB_x not met");
  s.requires_ = {"GL 2.1", "GL_EXT_z"};
  EXPECT_EQ(judge(s, WorkerOutcome{WorkerStatus::Ok, "", &gl}, &p, jc).verdict, Verdict::Pass);
}

TEST(Verdict, NoComparisonIsBadOutput) {
  Scene s;
  EXPECT_EQ(verdict_of(s, WorkerStatus::Ok, nullptr), Verdict::BadOutput);
}

TEST(Verdict, RobustnessCaseNeedsNoNaNAndSaysWhy) {
  Scene s;
  s.expect.noCrash = true;
  CompareResult clean = passing(), nan = passing();
  nan.nanPixels = 3;
  EXPECT_EQ(verdict_of(s, WorkerStatus::Ok, nullptr), Verdict::Pass);
  EXPECT_EQ(verdict_of(s, WorkerStatus::Ok, &clean), Verdict::Pass);
  JudgeContext jc;
  const Judgement j = judge(s, WorkerOutcome{WorkerStatus::Ok, "", &kNoOutputs}, &nan, jc);
  EXPECT_EQ(j.verdict, Verdict::Fail);
  EXPECT_EQ(j.message.rfind("3 NaN pixel(s) in the image", 0), 0u) << j.message;
  Scene plain;  // NaN in an ordinary case is judged by its layers only (the image budget sees it there)
  EXPECT_EQ(verdict_of(plain, WorkerStatus::Ok, &nan), Verdict::Pass);
}

TEST(Verdict, WithinTheLooseBoundIsAQualityWarning) {
  // A position row 0.2 px off against a tight bound of 0.01 px; loose bounds of 1 px and 0.1 px.
  CompareResult c;
  c.vertices.ran = true;
  c.vertices.pass = false;
  c.vertices.failures = 1;
  c.rows.push_back(VertexRow{0, 1, "y", 22.0, 22.2, 0.2, 0.01, 0.01 - 0.2, false});
  CompareBounds tight;
  tight.position = 0.01;
  ref::LooseBounds loose{0.002, 1.0, 0.001, "test"};
  Scene s;
  JudgeContext jc;
  jc.bounds = &tight;
  jc.loose = loose;
  EXPECT_EQ(judge(s, WorkerOutcome{WorkerStatus::Ok, "", &kNoOutputs}, &c, jc).verdict, Verdict::QualityWarning);
  jc.loose->position = 0.1;
  EXPECT_EQ(judge(s, WorkerOutcome{WorkerStatus::Ok, "", &kNoOutputs}, &c, jc).verdict, Verdict::Fail);
  // A structural failure (a missing primitive) is never precision, however loose the bound.
  jc.loose->position = 1e9;
  c.vertices.failures = 2;
  EXPECT_EQ(judge(s, WorkerOutcome{WorkerStatus::Ok, "", &kNoOutputs}, &c, jc).verdict, Verdict::Fail);
}

TEST(Verdict, WhichCountAsCIFailures) {
  EXPECT_FALSE(verdict_is_failure(Verdict::Pass));
  EXPECT_FALSE(verdict_is_failure(Verdict::KnownDeviation));
  EXPECT_FALSE(verdict_is_failure(Verdict::QualityWarning));
  EXPECT_FALSE(verdict_is_failure(Verdict::Unsupported));
  EXPECT_TRUE(verdict_is_failure(Verdict::Fail));
  EXPECT_TRUE(verdict_is_failure(Verdict::UnexpectedPass));
  EXPECT_TRUE(verdict_is_failure(Verdict::Crash));
  EXPECT_TRUE(verdict_is_failure(Verdict::Timeout));
  EXPECT_TRUE(verdict_is_failure(Verdict::BadOutput));
}

}  // namespace
}  // namespace ff
