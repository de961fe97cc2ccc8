// JSON read with a depth limit: a hostile file is an input error naming the file, never a crash.
#include "harness/report/json_input.h"

#include <gtest/gtest.h>

#include <string>

#include "harness/report/results.h"

namespace ff {
namespace {

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonInput, DeepNestingIsAnInputErrorNamingTheFile) {
  try {
    parse_json_bounded(nested(100000), "shard/results.json");
    ADD_FAILURE() << "100,000 levels accepted";
  } catch (const InputFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("shard/results.json:1: JSON nests deeper than 64", 0), 0u) << e.what();
  }
  EXPECT_NO_THROW(parse_json_bounded(nested(64), "f"));
  EXPECT_THROW(parse_json_bounded(nested(65), "f"), InputFileError);
  // The same through the results reader (it used to overflow the stack formatting the value).
  EXPECT_THROW(results_from_json("{\"cases\":[{\"case\":" + nested(100000) + "}]}", "r.json"), InputFileError);
}

TEST(JsonInput, BracketsInStringsAreNotStructure) {
  const std::string s = "{\"a\":\"" + std::string(200, '[') + "\\\"]\"}";
  EXPECT_EQ(parse_json_bounded(s, "f")["a"].get<std::string>().size(), 202u);
}

TEST(JsonInput, MalformedIsAnInputError) {
  EXPECT_THROW(parse_json_bounded("{\"a\":", "f"), InputFileError);
  EXPECT_THROW(parse_json_bounded("", "f"), InputFileError);
  EXPECT_THROW(read_input_file("/nonexistent/ffconform/x.json"), InputFileError);
}

// Found by results_fuzz (fuzz/regressions/results/): a number beyond binary64's range is nlohmann's
// out_of_range.406, not a parse_error; it must be the same input error, not an escaping exception.
TEST(JsonInput, NumberOutOfRangeIsAnInputError) {
  try {
    parse_json_bounded("{\"depth\": 1.0e37254903}", "shard.json");
    FAIL() << "no error";
  } catch (const InputFileError& e) {
    EXPECT_NE(std::string(e.what()).find("shard.json: not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ff
