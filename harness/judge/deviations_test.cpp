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

TEST(Deviations, ParsesEntriesCommentsAndBlankLines) {
  const std::string text =
      "# llvmpipe\n"
      "\n"
      "lighting/spot_edge | 2.14.1 | Mesa compares the spot cone with '>' (# not a comment)\n"
      "   # indented comment\n"
      "  clip/long_line|2.12|guard band | no x/y clip\n";
  DeviationList l = parse_deviations(text, "dev.txt");
  ASSERT_EQ(l.byCase.size(), 2u);
  const Deviation* d = l.find("lighting/spot_edge");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->section, "2.14.1");
  EXPECT_EQ(d->reason, "Mesa compares the spot cone with '>' (# not a comment)");
  EXPECT_EQ(d->line, 3);
  const Deviation* e = l.find("clip/long_line");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->section, "2.12");
  EXPECT_EQ(e->reason, "guard band | no x/y clip");  // everything after the second '|'
  EXPECT_EQ(e->line, 5);
  EXPECT_EQ(l.find("clip/other"), nullptr);
}

TEST(Deviations, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(error_of("# c\nlighting/a\n").substr(0, 18), "dev.txt:2: no '|':");
  EXPECT_EQ(error_of("\n\nlighting/a | 2.14\n").substr(0, 27), "dev.txt:3: only one '|' (se");
  EXPECT_EQ(error_of("lighting/a | | why\n").substr(0, 34), "dev.txt:1: empty spec section for ");
  EXPECT_EQ(error_of("lighting/a | 2.14 |   \n").substr(0, 27), "dev.txt:1: empty reason for");
  EXPECT_EQ(error_of(" | 2.14 | why\n").substr(0, 26), "dev.txt:1: empty case name");
  EXPECT_EQ(error_of("a | 1 | x\n#\nb | 1 | y\na | 2 | z\n"), "dev.txt:4: 'a' is already listed at line 1");
}

TEST(Deviations, MissingFileIsAnEmptyList) {
  DeviationList l = load_deviations("/nonexistent/ffconform/golden/deviations/none.txt");
  EXPECT_TRUE(l.byCase.empty());
}

TEST(Deviations, LoadsFromDiskAndReportsItsPath) {
  auto dir = std::filesystem::temp_directory_path() / ("ff_dev_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "golden" / "deviations");
  const std::string path = deviations_path(dir.string(), "osmesa");
  EXPECT_EQ(path, dir.string() + "/golden/deviations/osmesa.txt");
  std::ofstream(path) << "raster/x | 3.4.1 | diamond exit\nbroken line\n";
  try {
    load_deviations(path);
    ADD_FAILURE() << "no error for line 2";
  } catch (const DeviationFileError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, path.size() + 3), path + ":2:");
  }
  std::ofstream(path) << "raster/x | 3.4.1 | diamond exit\n";
  EXPECT_EQ(load_deviations(path).find("raster/x")->section, "3.4.1");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ff
