// Display lists, buffer objects and the client attribute stack through the reference. The
// metamorphic set cases/metamorphic/paths_*: §2.8, §2.9.1 and §5.4 define every path as the
// immediate-mode calls it stands for, so each twin must give paths_begin_end's outputs bit for bit
// (the expected value is the other path's output, not this code's). The error tests' expected
// errors come from §5.4 and §6.1.14.
#include <gtest/gtest.h>

#include <filesystem>

#include "harness/case/parser.h"
#include "harness/play/ref_context.h"
#include "harness/play/ref_testing.h"

namespace ff {
namespace {

namespace fs = std::filesystem;

RefRun run(const Scene& s) {
  RefOptions o;
  o.tier = Tier::Double;
  return run_reference(s, o);
}
RefRun run_file(const std::string& file) { return run(parse_case_file(file)); }
RefRun run_text(const std::string& text) { return run(parse_case_text(text, "t.case")); }

TEST(PathsMetamorphic, EveryPathTwinEqualsImmediateMode) {
  const fs::path dir = fs::path(FF_SOURCE_DIR) / "cases/metamorphic";
  const RefRun base = run_file((dir / "paths_begin_end.case").string());
  ASSERT_GE(base.out.primitives.size(), 3u);  // clipped triangles and the line
  int twins = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("paths_") || name == "paths_begin_end.case") continue;
    ++twins;
    expect_same_outputs(run_file(e.path().string()), base, name);
  }
  EXPECT_GE(twins, 6);
}

TEST(ArraysMetamorphic, BufferTwinsEqualImmediateMode) {
  const fs::path dir = fs::path(FF_SOURCE_DIR) / "cases/arrays";
  const RefRun base = run_file((dir / "fan_begin_end.case").string());
  int twins = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("buffer_fan_")) continue;
    ++twins;
    expect_same_outputs(run_file(e.path().string()), base, name);
  }
  EXPECT_GE(twins, 2);
}

constexpr const char* kHead = "@size 8 8\n@robustness\n";

TEST(DisplayLists, ErrorsOfListDefinition) {
  // §5.4: EndList without NewList and NewList inside NewList are INVALID_OPERATION, NewList 0 is
  // INVALID_VALUE; a CallList of no list does nothing and raises nothing.
  const RefRun r = run_text(std::string(kHead) +
                            "EndList\nNewList 0 COMPILE\nNewList 1 COMPILE\nNewList 2 COMPILE\nEndList\nCallList 7\n");
  EXPECT_EQ(r.out.glErrors,
            (std::vector<std::uint32_t>{gl::INVALID_OPERATION, gl::INVALID_VALUE, gl::INVALID_OPERATION}));
}

TEST(DisplayLists, CompileExecutesNothingAndErrorsComeAtCallList) {
  // COMPILE stores the calls: the bad PointSize raises INVALID_VALUE when the list runs, once per call.
  const RefRun r = run_text(std::string(kHead) + "NewList 1 COMPILE\nPointSize -1\nEndList\nCallList 1\nCallList 1\n");
  EXPECT_EQ(r.out.glErrors, (std::vector<std::uint32_t>{gl::INVALID_VALUE, gl::INVALID_VALUE}));
}

TEST(DisplayLists, NestingStopsAtMaxListNesting) {
  // A list that calls itself: CallList runs at most MAX_LIST_NESTING (64) levels deep (§5.4), so the
  // point inside is drawn 64 times (hand count: the top-level call is level 1).
  const RefRun r =
      run_text("@size 8 8\nNewList 1 COMPILE\nCallList 1\nBegin POINTS\nVertex 0 0\nEnd\nEndList\nCallList 1\n");
  EXPECT_EQ(r.out.primitives.size(), 64u);
}

TEST(ClientAttribStack, OverflowAndUnderflow) {
  // §6.1.14: 16 PushClientAttrib fit (MAX_CLIENT_ATTRIB_STACK_DEPTH minimum), the 17th overflows;
  // 16 pops empty it and the 17th underflows.
  std::string t = kHead;
  for (int i = 0; i < 17; ++i) t += "PushClientAttrib CLIENT_VERTEX_ARRAY_BIT\n";
  for (int i = 0; i < 17; ++i) t += "PopClientAttrib\n";
  EXPECT_EQ(run_text(t).out.glErrors, (std::vector<std::uint32_t>{gl::STACK_OVERFLOW, gl::STACK_UNDERFLOW}));
}

TEST(BufferObjects, BufferDataWithoutABufferIsInvalidOperation) {
  // §2.9: BufferData on target with buffer 0 bound is INVALID_OPERATION — the parser refuses it, so
  // the case format cannot even write it (a clear error, not a silent no-op).
  EXPECT_ANY_THROW(parse_case_text("@size 8 8\n@array a FLOAT 1\nBufferData ARRAY_BUFFER a STATIC_DRAW\n", "t.case"));
}

}  // namespace
}  // namespace ff
