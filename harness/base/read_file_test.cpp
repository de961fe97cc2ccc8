#include "harness/base/read_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace ff {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const char* name) {
  fs::path d = fs::temp_directory_path() / ("ff_read_file_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::string& path, std::size_t limit) {
  try {
    read_regular_file(path, limit);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ReadRegularFile, ReadsARegularFileWhole) {
  fs::path d = scratch("ok");
  std::ofstream(d / "a.txt", std::ios::binary) << std::string("a\0b\n", 4);
  EXPECT_EQ(read_regular_file((d / "a.txt").string(), 4), std::string("a\0b\n", 4));
  fs::create_symlink(d / "a.txt", d / "link.txt");  // a link to a regular file is that file
  EXPECT_EQ(read_regular_file((d / "link.txt").string(), 100).size(), 4u);
}

TEST(ReadRegularFile, RefusesWhatIsNotARegularFile) {
  fs::path d = scratch("kinds");
  ASSERT_EQ(mkfifo((d / "fifo").c_str(), 0600), 0);
  // Each refusal names the kind; the FIFO is refused at once instead of waiting for a writer.
  EXPECT_NE(error_of((d / "fifo").string(), 100).find("not a regular file (a FIFO)"), std::string::npos);
  EXPECT_NE(error_of("/dev/zero", 100).find("not a regular file (a character device)"), std::string::npos);
  EXPECT_NE(error_of(d.string(), 100).find("not a regular file (a directory)"), std::string::npos);
  fs::create_symlink(d / "absent", d / "dangling");
  EXPECT_NE(error_of((d / "dangling").string(), 100).find("cannot open"), std::string::npos);
  fs::create_symlink(d / "loop", d / "loop");
  EXPECT_NE(error_of((d / "loop").string(), 100).find("symbolic links"), std::string::npos);
  EXPECT_EQ(file_kind((d / "fifo").string()), "FIFO");
  EXPECT_EQ(file_kind((d / "loop").string()), "");
}

TEST(ReadRegularFile, RefusesAFileOverTheLimit) {
  fs::path d = scratch("big");
  std::ofstream(d / "b.txt") << std::string(101, 'x');
  const std::string e = error_of((d / "b.txt").string(), 100);
  EXPECT_NE(e.find("101 bytes, over the limit of 100 bytes"), std::string::npos) << e;
}

}  // namespace
}  // namespace ff
