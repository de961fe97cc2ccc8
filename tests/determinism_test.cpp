// Determinism: the same cases give byte-identical results.json whatever the job count, once the
// fields that are allowed to vary are removed (timing: keys named "seconds" or "elapsed*"; the host
// and the command line: "environment", "command"; the output folder in any string).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "harness/run/runner.h"

namespace ff {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// Removes the keys allowed to differ between runs, recursively; replaces `outDir` in strings.
void strip_volatile(json& j, const std::string& outDir) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      const std::string& k = it.key();
      if (k == "seconds" || k.rfind("elapsed", 0) == 0 || k == "environment" || k == "command")
        it = j.erase(it);
      else
        strip_volatile(*it++, outDir);
    }
  } else if (j.is_array()) {
    for (json& e : j) strip_volatile(e, outDir);
  } else if (j.is_string()) {
    std::string s = j.get<std::string>();
    for (size_t p; (p = s.find(outDir)) != std::string::npos;) s.replace(p, outDir.size(), "OUT");
    j = s;
  }
}

// The first `n` case files of the catalogue (sorted), from three folders so every stage is exercised.
std::vector<std::string> subset(size_t perFolder) {
  std::vector<std::string> out;
  for (const char* folder : {"cases/clip", "cases/raster", "cases/lighting"}) {
    const auto all = discover_cases({std::string(FF_SOURCE_DIR) + "/" + folder});
    for (size_t i = 0; i < all.size() && i < perFolder; ++i) out.push_back(all[i]);
  }
  return out;
}

std::string run_stripped(const std::vector<std::string>& cases, const std::string& backend, int jobs,
                         const fs::path& out) {
  std::string cmd = std::string(FF_BINARY_DIR) + "/tools/ffconform run --quiet --no-report --backend " + backend +
                    " -j " + std::to_string(jobs) + " --out " + out.string();
  for (const auto& c : cases) cmd += " " + c;
  cmd += " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, -1);
  EXPECT_TRUE(fs::exists(out / "results.json")) << cmd;
  json j = json::parse(read_all(out / "results.json"));
  strip_volatile(j, out.string());
  return j.dump(1);
}

TEST(Determinism, SameResultsJsonWithOneAndTwoJobs) {
  const auto cases = subset(8);
  ASSERT_GE(cases.size(), 20u);
  const fs::path base = fs::temp_directory_path() / ("ffconform_det_" + std::to_string(::getpid()));
  const std::string a = run_stripped(cases, "ref:float", 1, base / "j1");
  const std::string b = run_stripped(cases, "ref:float", 2, base / "j2");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);  // byte-identical apart from timing and host fields
  fs::remove_all(base);
}

// The same with a real-GL backend (OSMesa llvmpipe pinned to one thread): Mesa's answer is the same too.
TEST(Determinism, SameResultsJsonOnOSMesa) {
#ifndef FFCONFORM_WITH_GL
  GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF";
#endif
  const auto cases = subset(7);
  ASSERT_GE(cases.size(), 20u);
  const fs::path base = fs::temp_directory_path() / ("ffconform_detgl_" + std::to_string(::getpid()));
  EXPECT_EQ(run_stripped(cases, "osmesa", 1, base / "j1"), run_stripped(cases, "osmesa", 2, base / "j2"));
  fs::remove_all(base);
}

}  // namespace
}  // namespace ff
