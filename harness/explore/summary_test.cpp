#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "harness/explore/explore.h"

namespace ff::explore {
namespace {

ExploreSummary sample() {
  ExploreSummary s;
  s.scenes = 10;
  s.searchSeconds = 4;
  s.knownClasses.push_back({"extreme/spot_cutoff0_aligned",
                            "GL 2.1 §2.14.1",
                            "strict",
                            {"osmesa-llvmpipe", "vertices-color-low", bit(kLighting) | bit(kSpot)}});
  Found f;
  f.sig = {"osmesa-llvmpipe", "vertices-color-low", bit(kLighting) | bit(kSpot)};
  f.first = f.sig;
  f.firstScene = 3;
  f.firstSeconds = 1.5;
  f.count = 2;
  f.message = "ref <b>1</b> & GL 0";
  f.text = "@size 4 4\n# </pre><script>x</script>\n";
  s.found.push_back(f);
  s.found.back().known = &s.knownClasses[0];
  Found g = f;
  g.sig.kind = "coverage-extra";
  g.known = nullptr;
  s.found.push_back(g);
  return s;
}

TEST(ExploreSummary, HtmlIsEscaped) {
  ExploreSummary s = sample();
  std::string h = summary_html(s, ExploreOptions{});
  EXPECT_EQ(h.find("<script>"), std::string::npos);
  EXPECT_EQ(h.find("<b>1</b>"), std::string::npos);
  EXPECT_NE(h.find("ref &lt;b&gt;1&lt;/b&gt; &amp; GL 0"), std::string::npos);
  EXPECT_NE(h.find("after 1.5 s (scene 3)"), std::string::npos);
}

// Figures by hand from sample(): 10 scenes in 4 s; one signature known (the spot class), one new.
TEST(ExploreSummary, JsonCountsNewAndKnown) {
  ExploreSummary s = sample();
  nlohmann::json j = nlohmann::json::parse(summary_json(s, ExploreOptions{}));
  EXPECT_EQ(j["scenes"], 10);
  EXPECT_DOUBLE_EQ(j["scenesPerSecond"].get<double>(), 2.5);
  ASSERT_EQ(j["signaturesKnown"].size(), 1u);
  ASSERT_EQ(j["signaturesNew"].size(), 1u);
  EXPECT_EQ(j["signaturesNew"][0]["signature"], "osmesa-llvmpipe.coverage-extra.lighting+spot");
  EXPECT_EQ(j["knownClasses"][0]["rediscovered"], true);
  EXPECT_DOUBLE_EQ(j["knownClasses"][0]["afterSeconds"].get<double>(), 1.5);
}

}  // namespace
}  // namespace ff::explore
