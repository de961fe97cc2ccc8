// Discovery goes on past every entry it cannot read and names each (issue 15 item 7), lists one file
// once however it is reached, and refuses colliding results (item 11).
#include "harness/run/discover.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "harness/run/runner.h"

namespace ff {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const char* name) {
  fs::path d = fs::temp_directory_path() / ("ff_discover_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text = "@title t\n") { std::ofstream(p) << text; }

std::string problem_of(const std::vector<DiscoveredInput>& found, const fs::path& p) {
  for (const DiscoveredInput& d : found)
    if (d.path == p.lexically_normal().string()) return d.problem.empty() ? "<readable>" : d.problem;
  return "<not listed>";
}

TEST(Discover, EveryUnreadableEntryIsListedWithItsReasonAndTheRestIsFound) {
  fs::path d = scratch("hostile");
  fs::create_directories(d / "sub");
  write(d / "a.case");
  write(d / "sub" / "b.case");
  write(d / "notes.txt");
  fs::create_symlink("loop.case", d / "loop.case");  // a link to itself
  fs::create_symlink("absent.case", d / "dangling.case");
  fs::create_symlink("/dev/zero", d / "zero.case");
  ASSERT_EQ(mkfifo((d / "fifo.case").c_str(), 0600), 0);
  fs::create_directory_symlink(d, d / "sub" / "up");  // a folder loop: not followed
  std::vector<DiscoveredInput> found;
  ASSERT_NO_THROW(found = discover_inputs({d.string()}));
  EXPECT_EQ(problem_of(found, d / "a.case"), "<readable>");
  EXPECT_EQ(problem_of(found, d / "sub" / "b.case"), "<readable>");
  EXPECT_EQ(problem_of(found, d / "notes.txt"), "<not listed>");
  EXPECT_NE(problem_of(found, d / "loop.case").find("symbolic link loop"), std::string::npos);
  EXPECT_EQ(problem_of(found, d / "dangling.case"), "dangling symbolic link to 'absent.case'");
  EXPECT_EQ(problem_of(found, d / "zero.case"), "symbolic link to a character device, not a regular file");
  EXPECT_EQ(problem_of(found, d / "fifo.case"), "a FIFO, not a regular file");
  EXPECT_EQ(found.size(), 6u);
  // discover_cases (run, list, check) lists them too, so each becomes that entry's error.
  EXPECT_EQ(discover_cases({d.string()}).size(), 6u);
}

TEST(Discover, ALoopOnTheCommandLineIsALoopNotAMissingFile) {
  fs::path d = scratch("argv");
  fs::create_symlink("me.case", d / "me.case");
  const std::vector<DiscoveredInput> found = discover_inputs({(d / "me.case").string(), (d / "gone.case").string()});
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].problem, "no such file");
  EXPECT_NE(found[1].problem.find("symbolic link loop"), std::string::npos);
}

TEST(Discover, OneFileByTwoPathsIsListedOnce) {
  fs::path d = scratch("twice");
  write(d / "x.case");
  fs::create_symlink(d / "x.case", d / "y.case");
  const std::string a = (d / "x.case").string(), b = (d / "." / "x.case").string();
  EXPECT_EQ(discover_inputs({a, b}).size(), 1u);
  EXPECT_EQ(discover_inputs({d.string(), a}).size(), 1u);  // y.case is x.case
}

TEST(Discover, CollidingCaseNamesAndBackendsAreRefused) {
  fs::path d = scratch("collide");
  fs::create_directories(d / "one" / "cases" / "f");
  fs::create_directories(d / "two" / "cases" / "f");
  write(d / "one" / "cases" / "f" / "k.case");
  write(d / "two" / "cases" / "f" / "k.case", "@title other\n");
  const std::string why = duplicate_case_names(discover_inputs({(d / "one").string(), (d / "two").string()}));
  EXPECT_NE(why.find("are both case 'f/k'"), std::string::npos) << why;
  // A stand-in for the runner's labels: "osmesa:llvmpipe" is labelled as plain "osmesa".
  std::string (*label)(const std::string&) = [](const std::string& b) {
    return b == "osmesa:llvmpipe" ? std::string("osmesa") : b;
  };
  EXPECT_NE(duplicate_backends({"ref:double", "ref:double"}, label).find("'ref:double' is given twice"),
            std::string::npos);
  EXPECT_NE(duplicate_backends({"osmesa", "osmesa:llvmpipe"}, label).find("as 'osmesa' and 'osmesa:llvmpipe'"),
            std::string::npos);
  EXPECT_EQ(duplicate_backends({"ref:double", "ref:float"}, label), "");
}

}  // namespace
}  // namespace ff
