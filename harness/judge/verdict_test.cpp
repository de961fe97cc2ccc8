// Every verdict transition of decide(); expected verdicts are the rules of verdict.h applied by hand.
#include "harness/judge/verdict.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ff {
namespace {

CompareResult passing() { return CompareResult{}; }  // no layer ran: passes

CompareResult failing() {
  CompareResult c;
  c.vertices.ran = true;
  c.vertices.pass = false;
  return c;
}

const Deviation kDev{"clip/x", "2.12", "reason", 3};

TEST(Verdict, Names) {
  EXPECT_EQ(verdict_name(Verdict::Pass), "PASS");
  EXPECT_EQ(verdict_name(Verdict::Fail), "FAIL");
  EXPECT_EQ(verdict_name(Verdict::KnownDeviation), "KNOWN-DEVIATION");
  EXPECT_EQ(verdict_name(Verdict::UnexpectedPass), "UNEXPECTED-PASS");
  EXPECT_EQ(verdict_name(Verdict::Crash), "CRASH");
  EXPECT_EQ(verdict_name(Verdict::Timeout), "TIMEOUT");
  EXPECT_EQ(verdict_name(Verdict::Unsupported), "UNSUPPORTED");
  EXPECT_EQ(verdict_name(Verdict::BadOutput), "BAD-OUTPUT");
  EXPECT_EQ(verdict_from_name("KNOWN-DEVIATION"), Verdict::KnownDeviation);
  EXPECT_EQ(verdict_from_name("pass"), std::nullopt);  // names are exact
}

TEST(Verdict, PassAndFail) {
  Scene s;
  CompareResult p = passing(), f = failing();
  EXPECT_EQ(decide(s, true, &p, nullptr), Verdict::Pass);
  EXPECT_EQ(decide(s, true, &f, nullptr), Verdict::Fail);
}

TEST(Verdict, ListedDeviation) {
  Scene s;
  CompareResult p = passing(), f = failing();
  EXPECT_EQ(decide(s, true, &f, &kDev), Verdict::KnownDeviation);
  EXPECT_EQ(decide(s, true, &p, &kDev), Verdict::UnexpectedPass);
}

TEST(Verdict, ExpectFailInverts) {
  Scene s;
  s.expectFail = true;
  CompareResult p = passing(), f = failing();
  EXPECT_EQ(decide(s, true, &f, nullptr), Verdict::Pass);  // it must fail, and it does
  EXPECT_EQ(decide(s, true, &p, nullptr), Verdict::Fail);  // the checker let a wrong scene through
  EXPECT_EQ(decide(s, true, &p, &kDev), Verdict::KnownDeviation);
  EXPECT_EQ(decide(s, true, &f, &kDev), Verdict::UnexpectedPass);
}

TEST(Verdict, WorkerFatesWinOverEverything) {
  Scene s;
  CompareResult p = passing();
  EXPECT_EQ(decide(s, false, &p, nullptr), Verdict::Crash);
  EXPECT_EQ(decide(s, WorkerStatus::Crash, &p, &kDev), Verdict::Crash);
  EXPECT_EQ(decide(s, WorkerStatus::Timeout, nullptr, nullptr), Verdict::Timeout);
  EXPECT_EQ(decide(s, WorkerStatus::Unsupported, nullptr, nullptr), Verdict::Unsupported);
  EXPECT_EQ(decide(s, WorkerStatus::BadOutput, &p, nullptr), Verdict::BadOutput);
  s.expectFail = true;
  EXPECT_EQ(decide(s, WorkerStatus::Crash, nullptr, nullptr), Verdict::Crash);  // no inversion of a crash
}

TEST(Verdict, NoComparisonIsBadOutput) {
  Scene s;
  EXPECT_EQ(decide(s, true, nullptr, nullptr), Verdict::BadOutput);
}

TEST(Verdict, RobustnessCaseNeedsOkWorkerAndNoNaN) {
  Scene s;
  s.expect.noCrash = true;
  CompareResult clean = passing(), nan = passing();
  nan.nanPixels = 1;
  EXPECT_EQ(decide(s, true, nullptr, nullptr), Verdict::Pass);
  EXPECT_EQ(decide(s, true, &clean, nullptr), Verdict::Pass);
  EXPECT_EQ(decide(s, true, &nan, nullptr), Verdict::Fail);
  EXPECT_EQ(decide(s, false, &clean, nullptr), Verdict::Crash);
  EXPECT_EQ(decide(s, true, &nan, &kDev), Verdict::KnownDeviation);
  // NaN in an ordinary case is judged by its layers only (the image budget sees it there).
  Scene plain;
  EXPECT_EQ(decide(plain, true, &nan, nullptr), Verdict::Pass);
}

TEST(Verdict, WhichCountAsCIFailures) {
  EXPECT_FALSE(verdict_is_failure(Verdict::Pass));
  EXPECT_FALSE(verdict_is_failure(Verdict::KnownDeviation));
  EXPECT_FALSE(verdict_is_failure(Verdict::Unsupported));
  EXPECT_TRUE(verdict_is_failure(Verdict::Fail));
  EXPECT_TRUE(verdict_is_failure(Verdict::UnexpectedPass));
  EXPECT_TRUE(verdict_is_failure(Verdict::Crash));
  EXPECT_TRUE(verdict_is_failure(Verdict::Timeout));
  EXPECT_TRUE(verdict_is_failure(Verdict::BadOutput));
}

}  // namespace
}  // namespace ff
