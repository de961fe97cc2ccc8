// The case-format parser: what well-formed text becomes, and the error tests that are more than
// "this text gives this error" (those are files in testdata/errors, run by parser_errors_test.cpp).
#include "harness/case/parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <cmath>
#include <cstdint>

namespace ff {
namespace {

using ::testing::HasSubstr;

// The UserError a text raises; a sentinel with line -1 when it parses (so every check fails).
UserError error_of(const std::string& text, const std::string& file = "t.case", const ParseLimits& limits = {}) {
  try {
    parse_case_text(text, file, limits);
  } catch (const UserError& e) {
    return e;
  }
  return UserError({file, -1, -1}, "parsed without error");
}

#define EXPECT_ERROR_AT(err, LINE, COL)               \
  do {                                                \
    EXPECT_EQ((err).loc.line, LINE) << (err).what();  \
    EXPECT_EQ((err).loc.column, COL) << (err).what(); \
  } while (0)

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

// ---------------------------------------------------------------- the error format

TEST(ParserError, WhatHasLocationTokenAndHint) {
  const UserError e = error_of("Enable LIGHTING\nEnabel LIGHTING\n");
  EXPECT_STREQ(e.what(), "t.case:2:1: error: unknown command `Enabel`\n  Enabel\n  hint: did you mean `Enable`?");
}

// ---------------------------------------------------------------- unknown command

// ---------------------------------------------------------------- unknown enum

// ---------------------------------------------------------------- enum of the wrong class

// ---------------------------------------------------------------- argument counts

TEST(Parser, ColorTakesThreeOrFourAndAlphaDefaultsToOne) {
  // §2.7: Color3 sets alpha to 1; complete_call fills it, so every call holds four values.
  const Scene s = parse_case_text("Color 1 0 0\nColor 1 0 0 0.5\n", "t.case");
  EXPECT_EQ(s.calls[0].v, (std::vector<float>{1, 0, 0, 1}));
  EXPECT_EQ(s.calls[1].v, (std::vector<float>{1, 0, 0, 0.5f}));
}

// ---------------------------------------------------------------- numbers

TEST(Parser, NanAndInfUnderRobustness) {
  // @robustness may come after the line it permits: it applies to the whole file.
  const Scene s = parse_case_text("Normal nan -inf inf\n@robustness\n", "t.case");
  ASSERT_EQ(s.calls.size(), 1u);
  EXPECT_TRUE(std::isnan(s.calls[0].v[0]));
  EXPECT_EQ(s.calls[0].v[1], -INFINITY);
  EXPECT_EQ(s.calls[0].v[2], INFINITY);
  EXPECT_TRUE(s.expect.noCrash);
  EXPECT_FALSE(s.expect.vertices);  // a robustness case with no @expect expects a defined verdict only
}

TEST(Parser, HexFloatsAreExact) {
  // Hand-written bit patterns: 0x1.fffffep-1 = 0x3F7FFFFF (largest float below 1),
  // -0x1p-149 = 0x80000001 (negative smallest subnormal), 0x1.8p3 = 12 = 0x41400000.
  const Scene s = parse_case_text("Normal 0x1.fffffep-1 -0x1p-149 0x1.8p3\n", "t.case");
  ASSERT_EQ(s.calls[0].v.size(), 3u);
  EXPECT_EQ(bits(s.calls[0].v[0]), 0x3F7FFFFFu);
  EXPECT_EQ(bits(s.calls[0].v[1]), 0x80000001u);
  EXPECT_EQ(bits(s.calls[0].v[2]), 0x41400000u);
}

TEST(Parser, DecimalsRoundToNearestBinary32) {
  // 0.1 lies between 0x1.99999ap-4 (0x3DCCCCCD) and 0x1.999998p-4; round to nearest gives 0x3DCCCCCD.
  // 16777217 = 2^24 + 1 is a tie between 2^24 and 2^24 + 2; ties go to even: 2^24 = 0x4B800000.
  const Scene s = parse_case_text("Normal 0.1 16777217 -2\n", "t.case");
  EXPECT_EQ(bits(s.calls[0].v[0]), 0x3DCCCCCDu);
  EXPECT_EQ(bits(s.calls[0].v[1]), 0x4B800000u);
  EXPECT_EQ(s.calls[0].v[2], -2.0f);
}

// ---------------------------------------------------------------- out-of-range values

struct RangeCase {
  const char* text;
  int line, column;
  const char* hint;
};

class ParserRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(ParserRange, IsAnErrorUnlessRobustness) {
  const RangeCase& c = GetParam();
  const UserError e = error_of(c.text);
  EXPECT_ERROR_AT(e, c.line, c.column);
  EXPECT_THAT(e.hint, HasSubstr(c.hint));
  EXPECT_THAT(e.hint, HasSubstr("allowed in an @robustness case"));
  EXPECT_NO_THROW(parse_case_text(std::string("@robustness\n") + c.text, "t.case"));
}

// Columns by hand: "Material FRONT SHININESS " = 25 columns; "Light LIGHT0 SPOT_CUTOFF " = 25;
// "Light LIGHT0 SPOT_EXPONENT " = 27; "Light LIGHT0 LINEAR_ATTENUATION " = 32; "Viewport 0 0 " = 13.
INSTANTIATE_TEST_SUITE_P(
    Values, ParserRange,
    ::testing::Values(RangeCase{"Material FRONT SHININESS 128.5\n", 1, 26, "[0, 128]"},
                      RangeCase{"Material FRONT SHININESS -1\n", 1, 26, "[0, 128]"},
                      RangeCase{"\nLight LIGHT0 SPOT_CUTOFF 91\n", 2, 26, "INVALID_VALUE"},
                      RangeCase{"Light LIGHT0 SPOT_CUTOFF 179\n", 1, 26, "INVALID_VALUE"},
                      RangeCase{"Light LIGHT0 SPOT_EXPONENT 129\n", 1, 28, "[0, 128]"},
                      RangeCase{"Light LIGHT0 LINEAR_ATTENUATION -0.5\n", 1, 33, "negative attenuation"},
                      RangeCase{"PointSize 0\n", 1, 11, "size <= 0"}, RangeCase{"LineWidth -1\n", 1, 11, "size <= 0"},
                      RangeCase{"Viewport 0 0 -1 64\n", 1, 14, "negative size"},
                      RangeCase{"Scissor 0 0 64 -2\n", 1, 16, "negative size"},
                      RangeCase{"Frustum -1 1 -1 1 0 10\n", 1, 1, "INVALID_VALUE"},
                      RangeCase{"Ortho -1 1 1 1 -1 1\n", 1, 1, "INVALID_VALUE"},
                      RangeCase{"Rotate 90 0 0 0\n", 1, 1, "non-zero"},
                      RangeCase{"PopMatrix\n", 1, 1, "no PushMatrix"}));

TEST(Parser, CutoffAt180And90AreInRange) {
  EXPECT_NO_THROW(parse_case_text("Light LIGHT0 SPOT_CUTOFF 180\nLight LIGHT0 SPOT_CUTOFF 90\n", "t.case"));
}

TEST(Parser, ViewportTakesAnyNumberUnderRobustness) {
  // The player converts to GLint (saturating); the parser passes the floats through unchanged.
  const Scene s = parse_case_text("@robustness\nViewport nan 1e38 1.5 -inf\n", "t.case");
  ASSERT_EQ(s.calls.size(), 1u);
  EXPECT_TRUE(std::isnan(s.calls[0].v[0]));
  EXPECT_EQ(s.calls[0].v[1], 1e38f);
  EXPECT_EQ(s.calls[0].v[2], 1.5f);
  EXPECT_EQ(s.calls[0].v[3], -INFINITY);
}

TEST(Parser, BlendFuncTakesTwoFactorsAndKeepsItsLocation) {
  // §4.1.8: BlendFunc SFACTOR DFACTOR -> e = {sfactor, dfactor}; the call sits at line 2, column 3.
  const Scene s = parse_case_text("Enable BLEND\n  BlendFunc ONE ONE_MINUS_SRC_ALPHA\n", "t.case");
  ASSERT_EQ(s.calls.size(), 2u);
  EXPECT_EQ(s.calls[1].op, Op::BlendFunc);
  EXPECT_EQ(s.calls[1].e, (std::vector<gl::Enum>{gl::ONE, gl::ONE_MINUS_SRC_ALPHA}));
  EXPECT_EQ(s.calls[1].line, 2);
  EXPECT_EQ(s.calls[1].column, 3);
  EXPECT_EQ(parse_case_text("BlendFunc GL_SRC_ALPHA ZERO\n", "t.case").calls[0].e[0], gl::SRC_ALPHA);
}

// ---------------------------------------------------------------- Begin/End structure

TEST(Parser, MaterialIsAllowedInsideBeginEnd) {
  const Scene s = parse_case_text("Begin POINTS\nMaterial FRONT DIFFUSE 1 0 0 1\nVertex 0 0\nEnd\n", "t.case");
  ASSERT_EQ(s.calls.size(), 4u);
  EXPECT_EQ(s.calls[1].op, Op::Material);
}

// ---------------------------------------------------------------- directives

TEST(ParserError, ControlCharacter) {
  const UserError e = error_of("Enable\x01 LIGHTING\n");
  EXPECT_ERROR_AT(e, 1, 7);
  EXPECT_EQ(e.token, "\\x01");
}

// ---------------------------------------------------------------- files

TEST(ParserError, UnreadableFile) {
  try {
    parse_case_file("no/such/dir/x.case");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(e.loc.line, 0);
    EXPECT_EQ(e.loc.file, "no/such/dir/x.case");
    EXPECT_THAT(e.what(), HasSubstr("no/such/dir/x.case: error: no such case file"));
    EXPECT_FALSE(e.hint.empty());
  }
  try {
    parse_case_file(FF_SOURCE_DIR "/harness");  // a directory
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(e.loc.line, 0);
    EXPECT_THAT(e.what(), HasSubstr("not a regular file"));
  }
}

TEST(Parser, ErrorsInAFileNameTheFile) {
  try {
    parse_case_file(FF_SOURCE_DIR "/harness/case/testdata/bad_enum.case");
    FAIL() << "no error";
  } catch (const UserError& e) {
    // The file's line 4 is "Enable LIGHT8": "Enable " is 7 columns.
    EXPECT_THAT(e.what(), HasSubstr("harness/case/testdata/bad_enum.case:4:8: error: unknown enum `LIGHT8`"));
    EXPECT_THAT(e.hint, HasSubstr("did you mean `LIGHT0`?"));
  }
}

TEST(Parser, SceneNames) {
  EXPECT_EQ(scene_name_for("x/cases/lighting/spot_edge.case"), "lighting/spot_edge");
  EXPECT_EQ(scene_name_for("cases/clip/deep/a.case"), "clip/deep/a");
  EXPECT_EQ(scene_name_for("cases/raster/wide.expect_fail.case"), "raster/wide.expect_fail");
  EXPECT_EQ(scene_name_for("somewhere/else/b.case"), "else/b");
  EXPECT_EQ(scene_name_for("c.case"), "c");
}

TEST(Parser, ExpectFailComesFromTheFileName) {
  EXPECT_TRUE(parse_case_text("", "cases/seed/x.expect_fail.case").expectFail);
  EXPECT_FALSE(parse_case_text("", "cases/seed/x.case").expectFail);
}

// ---------------------------------------------------------------- well-formed text

TEST(Parser, GlPrefixIsOptional) {
  const Scene s = parse_case_text("Enable GL_LIGHTING\nLight GL_LIGHT3 GL_POSITION 0 0 1 0\nEnable LIGHT3\n", "t.case");
  ASSERT_EQ(s.calls.size(), 3u);
  EXPECT_EQ(s.calls[0].e, std::vector<gl::Enum>{gl::LIGHTING});
  EXPECT_EQ(s.calls[1].e, (std::vector<gl::Enum>{gl::LIGHT0 + 3, gl::POSITION}));  // LIGHT3 = 0x4003
  EXPECT_EQ(s.calls[2].e, std::vector<gl::Enum>{0x4003u});
}

TEST(Parser, DesignExampleScene) {
  const std::string text =
      "# Spot light with its 90 degree cone edge exactly through a vertex\n"
      "@title   spot cone edge at 90 degrees   # trailing comment\n"
      "@tags    lighting spot edge\n"
      "@size    32 16\n"
      "MatrixMode PROJECTION\n"
      "Ortho -1 1 -1 1 -10 10\n"
      "MatrixMode MODELVIEW\n"
      "Enable LIGHTING\n"
      "Light LIGHT0 SPOT_CUTOFF 90\n"
      "LightModel LIGHT_MODEL_COLOR_CONTROL SEPARATE_SPECULAR_COLOR\n"
      "Begin POINTS\n"
      "\tNormal 0 0 1\n"
      "  Vertex 0 0.5 0\n"
      "End\n"
      "Clear COLOR_BUFFER_BIT|DEPTH_BUFFER_BIT\n"
      "@expect vertices\n"
      "@expect image fuzzy maxDifference=0-1 totalPixels=7\n"
      "@tolerance color 2 llvmpipe lights in float\n"
      "@requires GL 2.1 GL_EXT_secondary_color\n";
  const Scene s = parse_case_text(text, "cases/lighting/spot_edge.case");
  EXPECT_EQ(s.name, "lighting/spot_edge");
  EXPECT_EQ(s.title, "spot cone edge at 90 degrees");
  EXPECT_EQ(s.tags, (std::vector<std::string>{"lighting", "spot", "edge"}));
  EXPECT_EQ(s.width, 32);
  EXPECT_EQ(s.height, 16);
  EXPECT_EQ(s.text, text);
  ASSERT_EQ(s.calls.size(), 11u);
  EXPECT_EQ(s.calls[1].op, Op::Ortho);
  EXPECT_EQ(s.calls[1].v, (std::vector<float>{-1, 1, -1, 1, -10, 10}));
  EXPECT_EQ(s.calls[5].e, (std::vector<gl::Enum>{gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR}));
  EXPECT_EQ(s.calls[7].op, Op::Normal);
  EXPECT_EQ(s.calls[7].line, 12);
  EXPECT_EQ(s.calls[7].column, 2);  // after a tab, which counts as one column
  EXPECT_EQ(s.calls[8].op, Op::Vertex);
  EXPECT_EQ(s.calls[8].v, (std::vector<float>{0, 0.5f, 0, 1}));  // w = 1 filled in (§2.7)
  EXPECT_EQ(s.calls[8].column, 3);
  EXPECT_EQ(s.calls[10].e, std::vector<gl::Enum>{0x4100u});  // 0x4000 | 0x0100
  EXPECT_TRUE(s.expect.vertices);
  EXPECT_FALSE(s.expect.coverage);  // an @expect line replaces the default
  ASSERT_TRUE(s.expect.image.has_value());
  EXPECT_EQ(s.expect.image->maxDiffLo, 0);
  EXPECT_EQ(s.expect.image->maxDiffHi, 1);
  EXPECT_EQ(s.expect.image->pixelsLo, 7);  // N alone means N-N
  EXPECT_EQ(s.expect.image->pixelsHi, 7);
  ASSERT_EQ(s.tolerances.size(), 1u);
  EXPECT_EQ(s.tolerances[0].name, "color");
  EXPECT_EQ(s.tolerances[0].value, 2);
  EXPECT_EQ(s.tolerances[0].reason, "llvmpipe lights in float");
  EXPECT_EQ(s.tolerances[0].line, 18);
  EXPECT_EQ(s.requires_, (std::vector<std::string>{"GL 2.1", "GL_EXT_secondary_color"}));
}

TEST(Parser, DefaultExpectationsAreVerticesCoverageColor) {
  const Scene s = parse_case_text("Enable LIGHTING\n", "t.case");
  EXPECT_TRUE(s.expect.vertices);
  EXPECT_TRUE(s.expect.coverage);
  EXPECT_TRUE(s.expect.color);
  EXPECT_FALSE(s.expect.image.has_value());
  EXPECT_FALSE(s.expect.noCrash);
}

TEST(Parser, CrLfAndCommentsAnywhere) {
  const Scene s =
      parse_case_text("Enable LIGHTING#no space needed\r\n\r\n# only a comment\r\nDisable LIGHTING\r\n", "t.case");
  ASSERT_EQ(s.calls.size(), 2u);
  EXPECT_EQ(s.calls[1].line, 4);
}

TEST(ParserError, ClearMaskUnknownBitColumn) {
  // "Clear COLOR_BUFFER_BIT|" = 23 columns: the second bit starts at column 24.
  const UserError e = error_of("Clear COLOR_BUFFER_BIT|DEPTH_BUFER_BIT\n");
  EXPECT_ERROR_AT(e, 1, 24);
  EXPECT_THAT(e.hint, HasSubstr("did you mean `DEPTH_BUFFER_BIT`?"));
}

// ---------------------------------------------------------------- @mesh errors

TEST(ParserError, MeshUnknownKindKeyAndValue) {
  UserError e = error_of("@mesh spere\n");
  EXPECT_ERROR_AT(e, 1, 7);
  EXPECT_THAT(e.hint, HasSubstr("did you mean `sphere`?"));
  e = error_of("@mesh torus R=1 r=0.5 radius=2\n");  // radius is not a torus key; at column 23
  EXPECT_ERROR_AT(e, 1, 23);
  EXPECT_THAT(e.hint, HasSubstr("keys: normals, mode, slices, stacks, R, r"));
  e = error_of("@mesh sphere normals=gouraud\n");  // the value starts after "normals=" at column 22
  EXPECT_ERROR_AT(e, 1, 22);
  EXPECT_THAT(e.hint, HasSubstr("face, average, gradient"));
  e = error_of("@mesh sphere slices=2\n");
  EXPECT_ERROR_AT(e, 1, 21);
  e = error_of("@mesh torus R=1 r=1\n");
  EXPECT_ERROR_AT(e, 1, 17);
  EXPECT_THAT(e.hint, HasSubstr("spindle"));
  e = error_of("@mesh implicit surface=torus radius=1\n");
  EXPECT_ERROR_AT(e, 1, 30);
}

// Hand counts: a sphere has 2*slices*(stacks-1) triangles (slices=1024 stacks=1024: 2,095,104), a
// torus 2*slices*stacks; "at most" is inclusive.
TEST(ParserError, MeshOverItsSizeLimitNamesTheKeyToLower) {
  UserError e = error_of("@mesh sphere slices=1024 stacks=1024\n");  // default limit 32,768
  EXPECT_ERROR_AT(e, 1, 14);
  EXPECT_THAT(e.what(), HasSubstr("2095104 triangles; at most 32768"));
  EXPECT_THAT(e.hint, HasSubstr("slices= or stacks="));
  ParseLimits small;
  small.maxMeshTriangles = 8;  // sphere 4x2: exactly 8
  EXPECT_NO_THROW(parse_case_text("@mesh sphere slices=4 stacks=2\n", "t.case", small));
  e = error_of("@mesh sphere slices=4 stacks=3\n", "t.case", small);  // 16 triangles
  EXPECT_ERROR_AT(e, 1, 14);
  e = error_of("@mesh torus stacks=3 slices=3\n", "t.case", small);  // 18 triangles; slices= at col 22
  EXPECT_ERROR_AT(e, 1, 22);
  small.maxImplicitCells = 1000;  // grid=10: exactly 1000 cells
  small.maxMeshTriangles = 1L << 18;
  EXPECT_NO_THROW(parse_case_text("@mesh implicit grid=10\n", "t.case", small));
  e = error_of("@mesh implicit grid=11\n", "t.case", small);
  EXPECT_ERROR_AT(e, 1, 16);
  EXPECT_THAT(e.what(), HasSubstr("1331 cells; at most 1000"));
  small.maxMeshTriangles = 10;  // a closed polygonized sphere has more
  e = error_of("@mesh implicit grid=8\n", "t.case", small);
  EXPECT_ERROR_AT(e, 1, 1);
  EXPECT_THAT(e.what(), HasSubstr("triangles; at most 10"));
}

TEST(ParserError, MeshInsideBeginEnd) {
  const UserError e = error_of("Begin POINTS\n@mesh sphere\nEnd\n");
  EXPECT_ERROR_AT(e, 2, 1);
  EXPECT_THAT(e.hint, HasSubstr("line 1"));
}

TEST(Parser, MeshExpandsIntoCallsAtTheDirectivesLocation) {
  // slices=4 stacks=2: 4 triangles per pole cap, 8 triangles, 24 corners -> 1 + 24*2 + 1 calls.
  const Scene s =
      parse_case_text("Enable LIGHTING\n  @mesh sphere slices=4 stacks=2 radius=0.5\nDisable LIGHTING\n", "t.case");
  ASSERT_EQ(s.calls.size(), 1u + 50u + 1u);
  for (std::size_t i = 1; i <= 50; ++i) {
    EXPECT_EQ(s.calls[i].line, 2);
    EXPECT_EQ(s.calls[i].column, 3);
  }
  EXPECT_EQ(s.calls[1].op, Op::Begin);
  EXPECT_EQ(s.calls[1].e, std::vector<gl::Enum>{gl::TRIANGLES});
  EXPECT_EQ(s.calls[2].op, Op::Normal);
  EXPECT_EQ(s.calls[3].op, Op::Vertex);
  EXPECT_EQ(s.calls[50].op, Op::End);
  EXPECT_EQ(s.calls[51].op, Op::Disable);
}

// ---------------------------------------------------------------- robustness of the parser itself

// Deterministic mutation fuzzing of a valid case: every mutant either parses or raises a UserError
// whose location lies inside the text (line 1..lines, column 1..line length + 1). Any other
// exception, or a location outside the text, fails.
TEST(ParserFuzz, MutantsParseOrReportALocatedUserError) {
  const std::string base =
      "@title fuzz\n@size 16 16\nMatrixMode PROJECTION\nOrtho -1 1 -1 1 -1 1\nMatrixMode MODELVIEW\n"
      "Enable LIGHTING\nLight LIGHT0 POSITION 0 0 1 0\nMaterial FRONT SHININESS 0x1p3\n"
      "Clear COLOR_BUFFER_BIT|DEPTH_BUFFER_BIT\nBegin TRIANGLES\n  Normal 0 0 1\n  Vertex 0 0\n"
      "  Vertex 1 0\n  Vertex 0 1\nEnd\n@expect image fuzzy maxDifference=0-1 totalPixels=0-3\n"
      "@tolerance color 1 because\n@mesh sphere slices=3 stacks=2 normals=average\n";
  const std::string alphabet = " \t\n#@=|-.0123456789xpeEAZaz_GL";
  std::mt19937 rng(12345);
  int errors = 0;
  for (int round = 0; round < 4000; ++round) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0: t.erase(at, 1 + rng() % 6); break;
        case 1: t.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        default: t[at] = alphabet[rng() % alphabet.size()];
      }
    }
    try {
      parse_case_text(t, "f.case");
    } catch (const UserError& e) {
      ++errors;
      std::vector<std::size_t> lengths;
      std::size_t start = 0;
      for (std::size_t nl; (nl = t.find('\n', start)) != std::string::npos; start = nl + 1)
        lengths.push_back(nl - start);
      if (start < t.size()) lengths.push_back(t.size() - start);
      ASSERT_GE(e.loc.line, 1) << t;
      ASSERT_LE(static_cast<std::size_t>(e.loc.line), lengths.size()) << t;
      ASSERT_GE(e.loc.column, 1) << t;
      ASSERT_LE(static_cast<std::size_t>(e.loc.column), lengths[e.loc.line - 1] + 1) << e.what() << "\n" << t;
    } catch (const std::exception& e) {
      FAIL() << "non-user error: " << e.what() << "\n" << t;
    }
  }
  EXPECT_GT(errors, 1000);  // the mutations do reach the error paths
}

}  // namespace
}  // namespace ff
