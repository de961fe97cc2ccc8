#include "harness/explore/reducer.h"

#include <gtest/gtest.h>

#include <string>

#include "harness/case/parser.h"

namespace ff::explore {
namespace {

bool parses(const std::string& t) {
  try {
    parse_case_text(t, "explore/r.case");
    return true;
  } catch (const UserError&) {
    return false;
  }
}

const char* kScene = R"(# a comment
@title something
@size 32 32
MatrixMode PROJECTION
Ortho 0 32 0 32 -100 100
MatrixMode MODELVIEW
Enable LIGHTING
Enable LIGHT0
Light LIGHT0 POSITION 1 0 0 0
Light LIGHT0 DIFFUSE 0.5 0.25 1 1
Material FRONT_AND_BACK DIFFUSE 1 1 1 1
ShadeModel FLAT
PointSize 2.5
LineWidth 3
Begin TRIANGLES
  Normal 0 0 1
  Vertex 1.5 2.25
  Vertex 30.5 2.25
  Vertex 16.5 28.75
End
Begin POINTS
  Color 1 0 0
  Vertex 4.5 4.5
  Vertex 7.25 9.5
End
Begin LINES
  Vertex 2.5 20.5
  Vertex 29.5 22.75
End
)";

bool has_line(const std::string& text, const std::string& line) {
  return ("\n" + text).find("\n" + line + "\n") != std::string::npos;
}

// A fake oracle: the "difference" is planted in one call; the reducer must keep it and drop the rest.
TEST(ExploreReducer, ShrinksPlantedDifferenceToThePlantedCall) {
  ReduceStats st;
  auto planted = [](const std::string& t) { return has_line(t, "LineWidth 3"); };
  std::string out = reduce_case(kScene, parses, planted, {}, &st);
  EXPECT_EQ(out, "@size 4 4\nLineWidth 3\n");  // by hand: every other call dropped, the target shrunk
  EXPECT_EQ(st.callsBefore, 26);
  EXPECT_EQ(st.callsAfter, 1);
  EXPECT_FALSE(st.budgetHit);
}

// A planted difference needing a point vertex with x > 5: only "Vertex 7.25 9.5" has it. Expected by
// hand: 7.25 -> 7 (0, 1, -1 fail; trunc 7 holds), 9.5 -> 0; Begin/End stay (a Vertex needs them).
TEST(ExploreReducer, KeepsSignatureWhileSimplifyingNumbers) {
  auto sig = [](const std::string& t) {
    if (!has_line(t, "Begin POINTS")) return false;
    Scene s = parse_case_text(t, "explore/r.case");
    for (const Call& c : s.calls)
      if (c.op == Op::Vertex && c.v[0] > 5) return true;
    return false;
  };
  ReduceStats st;
  std::string out = reduce_case(kScene, parses, sig, {}, &st);
  EXPECT_TRUE(sig(out));
  EXPECT_EQ(out, "@size 4 4\nBegin POINTS\nVertex 7 0\nEnd\n");
  EXPECT_EQ(st.callsAfter, 3);
}

TEST(ExploreReducer, TerminatesWhenEverythingIsInteresting) {
  ReduceStats st;
  std::string out = reduce_case(
      kScene, parses, [](const std::string&) { return true; }, {}, &st);
  EXPECT_EQ(out, "@size 4 4\n");
  EXPECT_EQ(st.callsAfter, 0);
  EXPECT_LT(st.tests, 100);
}

TEST(ExploreReducer, StopsAtTheTestBudget) {
  int calls = 0;
  ReduceStats st;
  ReduceOptions o;
  o.maxTests = 5;
  reduce_case(
      kScene, parses,
      [&](const std::string&) {
        ++calls;
        return false;
      },
      o, &st);
  EXPECT_LE(calls, 6);  // five budgeted tests, and the one check of the comment-free original
  EXPECT_TRUE(st.budgetHit);
}

TEST(ExploreReducer, NeverReturnsAnInvalidCase) {
  // Interesting only while a Begin is present: removing End alone would be invalid and must not win.
  std::string out =
      reduce_case(kScene, parses, [](const std::string& t) { return t.find("Begin LINES") != std::string::npos; });
  EXPECT_TRUE(parses(out));
  EXPECT_EQ(out, "@size 4 4\nBegin LINES\nEnd\n");
}

// Simplest first: 0, 1, -1, then fewer characters (by hand for 0.7531 and -12.5).
TEST(ExploreReducer, SimplerNumbers) {
  EXPECT_EQ(simpler_numbers("0.7531"), (std::vector<std::string>{"0", "1", "-1", "0.8", "0.75", "0.753"}));
  EXPECT_EQ(simpler_numbers("-12.5"), (std::vector<std::string>{"0", "1", "-1", "-12", "-13"}));
  EXPECT_TRUE(simpler_numbers("0").empty());
  EXPECT_TRUE(simpler_numbers("LIGHT0").empty());
}

}  // namespace
}  // namespace ff::explore
