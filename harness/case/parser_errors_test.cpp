// Parser error tests as data: every testdata/errors/*.case is a bad case whose header comments say
// the error it must raise (the model is piglit's `[config] expect_result`):
//   # expect-error: LINE:COL      where the error points (1-based; the header lines count)
//   # expect-message: TEXT        a substring of the message (any number of these lines)
//   # expect-hint: TEXT           a substring of the hint (any number)
//   # expect-token: TEXT          the offending token, exactly
// The expectations were worked out by hand from each file's text (column = characters before the
// token + 1). Adding an error test means adding a file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/case/parser.h"

namespace ff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kDir = fs::path(FF_SOURCE_DIR) / "harness/case/testdata/errors";

struct Expected {
  int line = -1, column = -1;
  std::vector<std::string> messages, hints;
  std::optional<std::string> token;
};

Expected read_expectations(const fs::path& file) {
  Expected x;
  std::ifstream in(file);
  for (std::string l; std::getline(in, l);) {
    auto value = [&](const std::string& key) -> std::optional<std::string> {
      const std::string k = "# expect-" + key + ": ";
      if (!l.starts_with(k)) return std::nullopt;
      return l.substr(k.size());
    };
    if (auto v = value("error")) std::sscanf(v->c_str(), "%d:%d", &x.line, &x.column);
    if (auto v = value("message")) x.messages.push_back(*v);
    if (auto v = value("hint")) x.hints.push_back(*v);
    if (auto v = value("token")) x.token = *v;
  }
  return x;
}

std::vector<std::string> error_files() {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(kDir))
    if (e.path().extension() == ".case") v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

class ParserErrorFile : public ::testing::TestWithParam<std::string> {};

TEST_P(ParserErrorFile, RaisesTheErrorItsHeaderNames) {
  const fs::path file = kDir / GetParam();
  const Expected x = read_expectations(file);
  ASSERT_GT(x.line, 0) << file << " lacks `# expect-error: LINE:COL`";
  try {
    parse_case_file(file.string());
    FAIL() << file << " parsed without error";
  } catch (const UserError& e) {
    EXPECT_EQ(e.loc.line, x.line) << e.what();
    EXPECT_EQ(e.loc.column, x.column) << e.what();
    EXPECT_EQ(e.loc.file, file.string());
    for (const std::string& m : x.messages) EXPECT_THAT(e.what(), HasSubstr(m));
    for (const std::string& h : x.hints) EXPECT_THAT(e.hint, HasSubstr(h));
    if (x.token) {
      EXPECT_EQ(e.token, *x.token);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Files, ParserErrorFile, ::testing::ValuesIn(error_files()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           return i.param.substr(0, i.param.size() - 5);  // gtest names: no ".case"
                         });

TEST(ParserErrorFile, TheFolderHasFiles) { EXPECT_GE(error_files().size(), 40u); }

}  // namespace
}  // namespace ff
