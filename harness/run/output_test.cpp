// The output folder is checked before the first case (issue 15 item 8): not writable or too full is
// an error up front; the three files are published together or not at all; stale temporaries go.
#include "harness/run/output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ff {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const char* name) {
  fs::path d = fs::temp_directory_path() / ("ff_output_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string error_of(const std::string& dir, long results) {
  try {
    OutputDir o(dir, results);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(OutputDir, AFolderThatCannotBeWrittenIsRefusedUpFront) {
  // sysfs refuses new files even to root, so this holds for every user.
  const std::string e = error_of("/sys/kernel", 10);
  EXPECT_NE(e.find("output folder /sys/kernel: not writable"), std::string::npos) << e;
  fs::path d = scratch("file");
  std::ofstream(d / "plain") << "x";
  EXPECT_NE(error_of((d / "plain").string(), 1).find("not a folder"), std::string::npos);
  EXPECT_NE(error_of((d / "plain" / "sub").string(), 1).find("cannot create it"), std::string::npos);
}

TEST(OutputDir, FreeSpaceIsCheckedAgainstTheEstimate) {
  // 256 KiB per result plus 16 MiB (output.h): 100 results need 41 MiB.
  EXPECT_EQ(estimated_output_bytes(100), 100u * 256 * 1024 + 16u * 1024 * 1024);
  EXPECT_EQ(space_problem("out", 41u << 20, 100), "");
  const std::string e = space_problem("out", 40u << 20, 100);
  EXPECT_NE(e.find("40 MiB free, but 100 results need about 41 MiB"), std::string::npos) << e;
}

TEST(OutputDir, OneRunAtATimeAndStaleTemporariesAreRemoved) {
  fs::path d = scratch("stale");
  fs::create_directories(d / "images" / "osmesa");
  for (const char* n : {".results.json.tmp.AbC123", ".junit.xml.tmp.x1", ".job-0.json", ".staged-77.report.html"})
    std::ofstream(d / n) << "partial";
  std::ofstream(d / "images" / "osmesa" / ".a.ref.png.tmp.Q1w2e3.png") << "partial";
  std::ofstream(d / "results.json") << "{}";  // the previous run's outputs stay
  std::ofstream(d / ".hidden-but-not-ours") << "keep";
  {
    OutputDir o(d.string(), 1);
    EXPECT_EQ(o.removed(), 5);
    EXPECT_NE(error_of(d.string(), 1).find("another ffconform run is writing there"), std::string::npos);
  }
  EXPECT_TRUE(fs::exists(d / "results.json"));
  EXPECT_TRUE(fs::exists(d / ".hidden-but-not-ours"));
  EXPECT_FALSE(fs::exists(d / ".job-0.json"));
  EXPECT_FALSE(fs::exists(d / "images" / "osmesa" / ".a.ref.png.tmp.Q1w2e3.png"));
  EXPECT_EQ(error_of(d.string(), 1), "");  // the lock went with the first OutputDir
}

TEST(PublishTogether, AllOrNothing) {
  fs::path d = scratch("publish");
  for (const char* n : {"results.json", "junit.xml", "report.html"}) std::ofstream(d / n) << "old";
  auto writer = [](const std::string& text) { return [text](const std::string& p) { std::ofstream(p) << text; }; };
  // The report fails (a full disk while writing it): nothing is published, no staged file is left.
  const std::vector<OutputFile> failing = {
      {"results.json", writer("new")},
      {"junit.xml", writer("new")},
      {"report.html", [](const std::string&) { throw std::runtime_error("No space left on device"); }}};
  try {
    publish_together(d.string(), failing);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write report.html (No space left on device); nothing published"),
              std::string::npos)
        << e.what();
  }
  for (const char* n : {"results.json", "junit.xml", "report.html"}) EXPECT_EQ(slurp(d / n), "old") << n;
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 3);
  publish_together(d.string(),
                   {{"results.json", writer("new")}, {"junit.xml", writer("new")}, {"report.html", writer("new")}});
  for (const char* n : {"results.json", "junit.xml", "report.html"}) EXPECT_EQ(slurp(d / n), "new") << n;
}

}  // namespace
}  // namespace ff
