// "Did you mean" hints: Levenshtein distance and the nearest-name choice. Expected values are hand
// counts of edits.
#include "harness/case/enum_names.h"

#include <gtest/gtest.h>

#include <string_view>

namespace ff {
namespace {

TEST(EditDistance, HandCountedPairs) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("LIGHT0", "LIGHT0"), 0u);
  EXPECT_EQ(edit_distance("LIHGT0", "LIGHT0"), 2u);  // a transposition is two substitutions
}

TEST(NearestName, CaseInsensitiveClosestWithinHalfTheWord) {
  static constexpr std::string_view names[] = {"LIGHT1", "LIGHT0", "AMBIENT", "DIFFUSE", "SPECULAR", "SPOT_EXPONENT"};
  EXPECT_EQ(nearest_name("light0", names), "LIGHT0");   // 0 edits beats LIGHT1's 1
  EXPECT_EQ(nearest_name("LIHGT0", names), "LIGHT0");   // 2 edits (LIGHT1: 3); limit max(2, 6/2) = 3
  EXPECT_EQ(nearest_name("DIFUSE", names), "DIFFUSE");  // 1 edit
  EXPECT_EQ(nearest_name("XYZZY", names), "");          // nothing within 2
  EXPECT_EQ(nearest_name("SPEC", names), "SPECULAR");   // an abbreviation counts as 1
  EXPECT_EQ(nearest_name("LIGHT", names), "LIGHT1");    // abbreviation of both: the earlier wins ties
}

// The length-gap shortcut must not change answers: a long candidate is skipped only when its length
// alone puts it no nearer than the best so far.
TEST(NearestName, LengthGapShortcutKeepsTheAnswer) {
  static constexpr std::string_view names[] = {"ABCDEFGH", "AC", "ABX"};
  EXPECT_EQ(nearest_name("AB", names), "AC");  // AC: 1, ABX: 1 (later), ABCDEFGH: 6
  static constexpr std::string_view far_first[] = {"POSITIONX", "POSITION"};
  EXPECT_EQ(nearest_name("POSITON", far_first), "POSITION");  // POSITIONX: 2, POSITION: 1
}

}  // namespace
}  // namespace ff
