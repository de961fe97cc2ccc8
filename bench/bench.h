// `ffconform bench`: speed against accuracy per precision tier, side by side with Mesa (docs/bench.md).
// The lighting workloads ("rigs") are defined once here and turned both into reference state (for the
// kernel timings, also used by ref/lighting_bench.cpp) and into case text (for the whole-pipeline
// reference runs and the Mesa worker), so every figure of one run comes from the same scenes.
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ref/lighting.h"
#include "ref/state.h"

namespace ff {

enum class LightScenario { DiffuseDirectional, FullSpecular, SpotAttenuated };
std::string_view scenario_name(LightScenario s);

struct LightRig {
  LightScenario scenario = LightScenario::DiffuseDirectional;
  int lights = 1;  // 1..8
};

// One light's parameters as the float values GL would store (binary32, exact in every tier).
struct RigLight {
  float position[4], spotDirection[3], diffuse[4], specular[4], ambient[4];
  float cutoff = 180, exponent = 0, k0 = 1, k1 = 0, k2 = 0;
};
struct RigMaterial {
  float ambient[4] = {0.2f, 0.2f, 0.2f, 1}, diffuse[4] = {0.8f, 0.7f, 0.6f, 1}, specular[4] = {0, 0, 0, 1},
        emission[4] = {0, 0, 0, 1};
  float shininess = 0;
};
RigLight rig_light(const LightRig& r, int i);
RigMaterial rig_material(const LightRig& r);

// The rig's lighting state in tier S, as glLight/glMaterial with an identity modelview would set it.
template <class S>
ref::LightingState<S> rig_state(const LightRig& r) {
  auto v4 = [](const float* f) { return ref::Vec4<S>(S(f[0]), S(f[1]), S(f[2]), S(f[3])); };
  ref::LightingState<S> st;
  st.enabled = true;
  st.normalize = true;
  for (int i = 0; i < r.lights; ++i) {
    RigLight l = rig_light(r, i);
    ref::LightState<S>& s = st.lights[i];
    s.enabled = true;
    s.position = v4(l.position);
    s.spotDirection = ref::Vec3<S>(S(l.spotDirection[0]), S(l.spotDirection[1]), S(l.spotDirection[2]));
    s.ambient = v4(l.ambient);
    s.diffuse = v4(l.diffuse);
    s.specular = v4(l.specular);
    s.spotCutoff = S(l.cutoff);
    s.spotExponent = S(l.exponent);
    s.constantAtt = S(l.k0);
    s.linearAtt = S(l.k1);
    s.quadraticAtt = S(l.k2);
  }
  RigMaterial m = rig_material(r);
  for (auto& f : st.material) {
    f.ambient = v4(m.ambient);
    f.diffuse = v4(m.diffuse);
    f.specular = v4(m.specular);
    f.emission = v4(m.emission);
    f.shininess = S(m.shininess);
  }
  return st;
}

// Vertex i of the rig's point cloud (object = eye coordinates: the modelview is the identity):
// positions in [-1,1]²×[-1,0], unit-ish normals facing +z, from a fixed seed. Floats, exact in every tier.
struct RigVertex {
  float pos[3], normal[3];
};
std::vector<RigVertex> rig_vertices(int n, std::uint32_t seed = 7);

// Kernel inputs in tier S for rig_vertices (normals normalised in S, as NORMALIZE does, §2.11.3).
template <class S>
std::vector<ref::LightingInput<S>> rig_inputs(const std::vector<RigVertex>& vs, const ref::LightingState<S>& st) {
  std::vector<ref::LightingInput<S>> in(vs.size());
  for (size_t i = 0; i < vs.size(); ++i) {
    in[i].eyePos = ref::Vec3<S>(S(vs[i].pos[0]), S(vs[i].pos[1]), S(vs[i].pos[2]));
    in[i].normal = ref::normalize(ref::Vec3<S>(S(vs[i].normal[0]), S(vs[i].normal[1]), S(vs[i].normal[2])));
    in[i].material[0] = &st.material[0];
    in[i].material[1] = &st.material[1];
  }
  return in;
}

// The same rig as a case file (POINTS, one Normal + Vertex per point, NORMALIZE on), for the reference
// pipeline and for Mesa. Vertex count n; image size px × px.
std::string rig_case_text(const LightRig& r, int n, int px = 64);

// What `ffconform bench` measures (tools/cli.cpp parses the command line).
struct BenchOptions {
  std::string out = "out/bench";
  bool quick = false, mesa = true;
  double minTime() const { return quick ? 0.01 : 0.2; }  // seconds per timing
};
// Runs every section, writes <out>/bench.json and bench.svg and prints the tables.
void run_bench(const BenchOptions& o);

}  // namespace ff
