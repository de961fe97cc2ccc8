#include "harness/explore/features.h"

#include <array>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ff::explore {
namespace {

constexpr const char* kNames[] = {
#define FF_X(bit, name, prim) name,
    FF_EXPLORE_FEATURES(FF_X)
#undef FF_X
};
constexpr bool kIsPrimitive[] = {
#define FF_X(bit, name, prim) prim,
    FF_EXPLORE_FEATURES(FF_X)
#undef FF_X
};

using V4 = std::array<double, 4>;

// GL's initial values (§2.14.1, table 6.9-6.10): LIGHT0 has white diffuse and specular, the others
// black; lights point down -z from (0,0,1,0); cutoff 180; attenuation (1,0,0).
struct Light {
  bool on = false;
  V4 specular{0, 0, 0, 1}, position{0, 0, 1, 0};
  double cutoff = 180, k0 = 1, k1 = 0, k2 = 0;
};

struct State {
  bool lighting = false, localViewer = false, twoSide = false, separate = false, normalize = false, rescale = false,
       colorMaterial = false, flat = false, blend = false, cull = false;
  int cmFace = 2, cmMode = 0;  // FRONT_AND_BACK, AMBIENT_AND_DIFFUSE (table 6.10)
  unsigned clipPlanes = 0;
  double pointSize = 1, lineWidth = 1;
  std::array<Light, 8> light;
  std::array<V4, 2> matSpecular{V4{0, 0, 0, 1}, V4{0, 0, 0, 1}};
  State() { light[0].specular = {1, 1, 1, 1}; }
};

std::vector<std::string> tokens(const std::string& line) {
  std::string s = line.substr(0, line.find('#'));
  std::istringstream in(s);
  std::vector<std::string> t;
  for (std::string w; in >> w;) t.push_back(w);
  return t;
}

std::string strip_gl(const std::string& e) { return e.rfind("GL_", 0) == 0 ? e.substr(3) : e; }

double num(const std::vector<std::string>& t, size_t i) {
  if (i >= t.size()) return 0;
  try {
    return std::stod(t[i], nullptr);
  } catch (const std::exception&) {
    return 0;
  }  // nan/inf: strtod reads them
}

int light_index(const std::string& e) {
  std::string s = strip_gl(e);
  return s.rfind("LIGHT", 0) == 0 && s.size() == 6 && s[5] >= '0' && s[5] <= '7' ? s[5] - '0' : -1;
}

bool nonzero_rgb(const V4& a, const V4& b) { return a[0] * b[0] != 0 || a[1] * b[1] != 0 || a[2] * b[2] != 0; }

// What one draw uses, from the state at its Begin (the lighting part as ref::derive_features).
FeatureSet draw_features(const State& s) {
  FeatureSet f = 0;
  if (s.lighting) {
    f |= bit(kLighting);
    if (s.localViewer) f |= bit(kLocalViewer);
    if (s.twoSide) f |= bit(kTwoSide);
    if (s.separate) f |= bit(kSeparateSpecular);
    if (s.normalize) f |= bit(kNormalize);
    if (s.rescale) f |= bit(kRescale);
    if (s.colorMaterial) f |= bit(kColorMaterial);
    if (s.colorMaterial && s.cmFace != 0) f |= bit(kBackMaterial);
    bool cmSpecular = s.colorMaterial && s.cmMode == 3;
    for (const Light& l : s.light) {
      if (!l.on) continue;
      bool positional = l.position[3] != 0;
      if (positional) f |= bit(kPositional);
      if (positional && !(l.k0 == 1 && l.k1 == 0 && l.k2 == 0)) f |= bit(kAttenuated);
      if (l.cutoff != 180) f |= bit(kSpot);
      if (cmSpecular || nonzero_rgb(s.matSpecular[0], l.specular) ||
          (s.twoSide && nonzero_rgb(s.matSpecular[1], l.specular)))
        f |= bit(kSpecular);
    }
  }
  if (s.flat) f |= bit(kFlat);
  if (s.clipPlanes) f |= bit(kClipPlane);
  if (s.blend) f |= bit(kBlend);
  if (s.cull) f |= bit(kCull);
  return f;
}

void set_cap(State& s, const std::string& capIn, bool on) {
  const std::string cap = strip_gl(capIn);
  if (cap == "LIGHTING")
    s.lighting = on;
  else if (int i = light_index(cap); i >= 0)
    s.light[i].on = on;
  else if (cap == "NORMALIZE")
    s.normalize = on;
  else if (cap == "RESCALE_NORMAL")
    s.rescale = on;
  else if (cap == "COLOR_MATERIAL")
    s.colorMaterial = on;
  else if (cap == "BLEND")
    s.blend = on;
  else if (cap == "CULL_FACE")
    s.cull = on;
  else if (cap.rfind("CLIP_PLANE", 0) == 0 && cap.size() == 11 && cap[10] >= '0' && cap[10] <= '5') {
    unsigned b = 1u << (cap[10] - '0');
    s.clipPlanes = on ? (s.clipPlanes | b) : (s.clipPlanes & ~b);
  }
}

}  // namespace

FeatureSet primitive_bits() {
  FeatureSet f = 0;
  for (int i = 0; i < static_cast<int>(kFeatureCount); ++i)
    if (kIsPrimitive[i]) f |= FeatureSet{1} << i;
  return f;
}

FeatureSet scan_features(const std::string& text) {
  State s;
  FeatureSet all = 0, pending = 0;
  bool inBegin = false, drawn = false;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    std::vector<std::string> t = tokens(l);
    if (!t.empty() && t[0] == "@mesh") {  // expands to one TRIANGLES draw under the current state
      all |= draw_features(s) | bit(kPolygons);
      continue;
    }
    if (t.empty() || t[0][0] == '@') continue;
    const std::string& op = t[0];
    auto e = [&](size_t i) { return i < t.size() ? strip_gl(t[i]) : std::string(); };
    if (op == "Enable" || op == "Disable")
      set_cap(s, e(1), op == "Enable");
    else if (op == "LightModel") {
      bool v = num(t, 2) != 0;
      if (e(1) == "LIGHT_MODEL_LOCAL_VIEWER") s.localViewer = v;
      if (e(1) == "LIGHT_MODEL_TWO_SIDE") s.twoSide = v;
      if (e(1) == "LIGHT_MODEL_COLOR_CONTROL") s.separate = e(2) == "SEPARATE_SPECULAR_COLOR";
    } else if (op == "Light" && light_index(e(1)) >= 0) {
      Light& L = s.light[light_index(e(1))];
      const std::string p = e(2);
      if (p == "SPECULAR") L.specular = {num(t, 3), num(t, 4), num(t, 5), num(t, 6)};
      if (p == "POSITION") L.position = {num(t, 3), num(t, 4), num(t, 5), num(t, 6)};
      if (p == "SPOT_CUTOFF") L.cutoff = num(t, 3);
      if (p == "CONSTANT_ATTENUATION") L.k0 = num(t, 3);
      if (p == "LINEAR_ATTENUATION") L.k1 = num(t, 3);
      if (p == "QUADRATIC_ATTENUATION") L.k2 = num(t, 3);
    } else if (op == "Material") {
      const std::string face = e(1);
      if (inBegin && face != "FRONT") pending |= bit(kBackMaterial);
      if (e(2) == "SPECULAR") {
        V4 v{num(t, 3), num(t, 4), num(t, 5), num(t, 6)};
        if (face != "BACK") s.matSpecular[0] = v;
        if (face != "FRONT") s.matSpecular[1] = v;
      }
    } else if (op == "ColorMaterial") {
      s.cmFace = e(1) == "FRONT" ? 0 : e(1) == "BACK" ? 1 : 2;
      static const char* modes[] = {"AMBIENT_AND_DIFFUSE", "EMISSION", "AMBIENT", "SPECULAR", "DIFFUSE"};
      for (int i = 0; i < 5; ++i)
        if (e(2) == modes[i]) s.cmMode = i;
    } else if (op == "ShadeModel") {
      s.flat = e(1) == "FLAT";
    } else if (op == "PointSize") {
      s.pointSize = num(t, 1);
    } else if (op == "LineWidth") {
      s.lineWidth = num(t, 1);
    } else if (op == "Begin") {
      inBegin = true;
      drawn = false;
      const std::string m = e(1);
      pending = draw_features(s);
      if (m == "POINTS")
        pending |= bit(kPoints) | (s.pointSize != 1 ? bit(kWidePoint) : 0);
      else if (m == "LINES" || m == "LINE_STRIP" || m == "LINE_LOOP")
        pending |= bit(kLines) | (s.lineWidth != 1 ? bit(kWideLine) : 0);
      else
        pending |= bit(kPolygons);
    } else if (op == "Vertex" && inBegin) {
      drawn = true;
      if (t.size() >= 5) pending |= bit(kClipW);
    } else if (op == "End") {
      if (drawn) all |= pending;
      inBegin = false;
    }
  }
  return all;
}

std::string describe(FeatureSet f) {
  std::string s;
  for (int i = 0; i < static_cast<int>(kFeatureCount); ++i)
    if ((f >> i) & 1u) s += (s.empty() ? "" : "+") + std::string(kNames[i]);
  return s.empty() ? "none" : s;
}

FeatureSet parse_features(const std::string& s) {
  if (s == "none") return 0;
  FeatureSet f = 0;
  size_t p = 0;
  while (p <= s.size()) {
    size_t q = s.find('+', p);
    if (q == std::string::npos) q = s.size();
    std::string w = s.substr(p, q - p);
    bool found = false;
    for (int i = 0; i < static_cast<int>(kFeatureCount); ++i)
      if (w == kNames[i]) {
        f |= FeatureSet{1} << i;
        found = true;
      }
    if (!found) throw std::invalid_argument("unknown feature '" + w + "'");
    p = q + 1;
  }
  return f;
}

}  // namespace ff::explore
