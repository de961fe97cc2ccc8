// The @probe layer on hand-built outputs: expected verdicts by hand.
#include "harness/judge/probe.h"

#include <gtest/gtest.h>

namespace ff {
namespace {

Outputs one_pixel(float r, float g, float b, float a) {
  Outputs o;
  o.image.width = 2, o.image.height = 1;
  o.image.rgba = {0, 0, 0, 0, r, g, b, a};
  OutPrimitive p;
  p.v.resize(1);
  p.v[0].color[0] = r, p.v[0].color[1] = g, p.v[0].color[2] = b, p.v[0].color[3] = a;
  o.primitives.push_back(p);
  return o;
}

Scene probe_scene(bool vertex, float r) {
  Scene s;
  Probe p;
  p.vertex = vertex, p.x = vertex ? 0 : 1, p.y = 0;
  p.rgba[0] = r, p.rgba[3] = 1;
  p.tolerance = 0.01, p.reason = "hand", p.line = 3;
  s.probes.push_back(p);
  return s;
}

TEST(Probe, BothSidesMeetIt) {
  CompareResult out;
  compare_probes(probe_scene(false, 0.5f), one_pixel(0.5f, 0, 0, 1), one_pixel(0.505f, 0, 0, 1), out);
  EXPECT_TRUE(out.probe.ran);
  EXPECT_TRUE(out.probe.pass) << out.probe.summary;
}

TEST(Probe, GLMissingItFailsTheLayer) {
  CompareResult out;
  compare_probes(probe_scene(false, 0.5f), one_pixel(0.5f, 0, 0, 1), one_pixel(0.6f, 0, 0, 1), out);
  EXPECT_FALSE(out.probe.pass);
  EXPECT_EQ(out.probe.failures, 1);
  EXPECT_NE(out.probe.summary.find("missed by GL"), std::string::npos) << out.probe.summary;
  EXPECT_EQ(out.probe.summary.find("reference FAIL"), std::string::npos) << out.probe.summary;
}

TEST(Probe, TheReferenceMissingItIsAReferenceFailure) {
  CompareResult out;  // reference and GL agree with each other (0.7), not with the case (0.5)
  compare_probes(probe_scene(true, 0.5f), one_pixel(0.7f, 0, 0, 1), one_pixel(0.7f, 0, 0, 1), out);
  EXPECT_FALSE(out.probe.pass);
  EXPECT_FALSE(out.passed());
  EXPECT_NE(out.probe.summary.find("reference FAIL"), std::string::npos) << out.probe.summary;
}

TEST(Probe, AMissingVertexFails) {
  Scene s = probe_scene(true, 0.5f);
  s.probes[0].x = 5;
  EXPECT_NE(probe_mismatch(s.probes[0], one_pixel(0.5f, 0, 0, 1)).find("no vertex 5"), std::string::npos);
}

TEST(Probe, NaNNeverMeetsIt) {
  Scene s = probe_scene(false, 0.5f);
  EXPECT_FALSE(probe_mismatch(s.probes[0], one_pixel(std::nanf(""), 0, 0, 1)).empty());
}

}  // namespace
}  // namespace ff
