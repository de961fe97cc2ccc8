// Parsing of golden/deviations/<backend>.txt; expected fields and line numbers read off the texts below.
#include "harness/judge/deviations.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace ff {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_deviations(text, "dev.txt");
  } catch (const DeviationFileError& e) {
    return e.what();
  }
  return "";
}

TEST(Deviations, ParsesRulesCommentsAndBlankLines) {
  const std::string text =
      "# llvmpipe\n"
      "\n"
      "spot-edge | spot-edge-unlit | 2.14.1 | Mesa compares the spot cone with '>' (# not a comment)\n"
      "   # indented comment\n"
      "  flat|feedback-not-flat|5.3|feedback | not flat\n";
  DeviationList l = parse_deviations(text, "dev.txt");
  ASSERT_EQ(l.rules.size(), 2u);
  const Deviation* d = l.find("spot-edge");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->predicate, "spot-edge-unlit");
  EXPECT_EQ(d->section, "2.14.1");
  EXPECT_EQ(d->reason, "Mesa compares the spot cone with '>' (# not a comment)");
  EXPECT_EQ(d->line, 3);
  const Deviation* e = l.find("flat");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->reason, "feedback | not flat");  // everything after the third '|'
  EXPECT_EQ(e->line, 5);
  EXPECT_EQ(l.find("other"), nullptr);
}

TEST(Deviations, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(error_of("# c\nlighting/a\n").substr(0, 15), "dev.txt:2: 0 '|");
  EXPECT_EQ(error_of("\n\nx | feedback-not-flat | 2.14\n").substr(0, 15), "dev.txt:3: 2 '|");
  EXPECT_EQ(error_of("x | feedback-not-flat | | why\n").substr(0, 32), "dev.txt:1: empty spec section fo");
  EXPECT_EQ(error_of("x | feedback-not-flat | 2.14 |   \n").substr(0, 27), "dev.txt:1: empty reason for");
  EXPECT_EQ(error_of("Bad_Id | feedback-not-flat | 1 | x\n").substr(0, 27), "dev.txt:1: rule id 'Bad_Id'");
  EXPECT_EQ(error_of("a | feedback-not-flat | 1 | x\n#\na | feedback-not-flat | 2 | z\n"),
            "dev.txt:3: rule 'a' is already defined at line 1");
  // A predicate is code: a misspelt one is an error with a hint, not a rule that never matches.
  const std::string e = error_of("a | feedback-not-flt | 1 | x\n");
  EXPECT_EQ(e.substr(0, 39), "dev.txt:1: unknown predicate 'feedback-");
  EXPECT_NE(e.find("did you mean 'feedback-not-flat'?"), std::string::npos) << e;
}

TEST(Deviations, MissingFileIsAnEmptyListAndAFolderIsAnError) {
  DeviationList l = load_deviations("/nonexistent/ffconform/golden/deviations/none.txt");
  EXPECT_TRUE(l.rules.empty());
  EXPECT_THROW(load_deviations(std::filesystem::temp_directory_path().string()), DeviationFileError);
}

TEST(Deviations, LoadsFromDiskWithASizeLimit) {
  auto dir = std::filesystem::temp_directory_path() / ("ff_dev_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "golden" / "deviations");
  const std::string path = deviations_path(dir.string(), "osmesa");
  EXPECT_EQ(path, dir.string() + "/golden/deviations/osmesa.txt");
  std::ofstream(path) << "x | line-graze-fragment | 3.4.1 | diamond exit\nbroken line\n";
  try {
    load_deviations(path);
    ADD_FAILURE() << "no error for line 2";
  } catch (const DeviationFileError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, path.size() + 3), path + ":2:");
  }
  std::ofstream(path) << "x | line-graze-fragment | 3.4.1 | diamond exit\n";
  EXPECT_EQ(load_deviations(path).find("x")->section, "3.4.1");
  std::ofstream(path) << std::string(kMaxDeviationFileBytes + 1, '#');
  EXPECT_THROW(load_deviations(path), DeviationFileError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ff
