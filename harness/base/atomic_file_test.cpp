#include "harness/base/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ff {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ff_atomic_file_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string error_of(const std::string& path, std::size_t limit = std::size_t{1} << 30) {
  try {
    read_text_file(path, limit);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ReadTextFile, ReadsWhatWriteFileAtomicWrote) {
  const std::string p = scratch("round_trip.txt").string();
  const std::string bytes = std::string("a\0b\nc", 5);  // a NUL inside survives
  write_file_atomic(p, bytes);
  EXPECT_EQ(read_text_file(p), bytes);
}

TEST(ReadTextFile, RefusesAFifoWithoutWaitingForAWriter) {
  const fs::path p = scratch("fifo");
  fs::remove(p);
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  EXPECT_NE(error_of(p.string()).find("not a regular file"), std::string::npos);
}

TEST(ReadTextFile, RefusesADirectoryAndAMissingFileNamingThePath) {
  const fs::path dir = scratch("a_dir");
  fs::create_directories(dir);
  EXPECT_NE(error_of(dir.string()).find("not a regular file"), std::string::npos);
  const std::string missing = scratch("missing.txt").string();
  EXPECT_NE(error_of(missing).find(missing), std::string::npos);
}

TEST(ReadTextFile, RefusesAFileOverTheLimit) {
  const std::string p = scratch("ten.txt").string();
  write_file_atomic(p, "0123456789");
  EXPECT_EQ(read_text_file(p, 10), "0123456789");  // the limit is inclusive
  EXPECT_NE(error_of(p, 9).find("10 bytes, more than the 9 allowed"), std::string::npos);
}

}  // namespace
}  // namespace ff
