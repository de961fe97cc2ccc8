// The @ lines of a case file (docs/case-format.md, "Directives").
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <map>

#include "harness/case/mesh.h"
#include "harness/case/parser_impl.h"
#include "harness/case/suggest.h"

namespace ff::parse {

constexpr std::string_view kDirectiveNames[] = {"@title",    "@tags",       "@size", "@expect", "@tolerance",
                                                "@requires", "@robustness", "@mesh", "@array",
                                                "@probe"};

void Parser::directive(const Line& L) {
  const std::string& d = L.tokens[0].text;
  if (d == "@title") return dir_title(L);
  if (d == "@tags") return dir_tags(L);
  if (d == "@size") return dir_size(L);
  if (d == "@expect") return dir_expect(L);
  if (d == "@tolerance") return dir_tolerance(L);
  if (d == "@requires") return dir_requires(L);
  if (d == "@robustness") return dir_robustness(L);
  if (d == "@mesh") return dir_mesh(L);
  if (d == "@array") return dir_array(L);
  if (d == "@probe") return dir_probe(L);
  const std::string near = trim(suggest(d, kDirectiveNames));
  fail(L.number, L.tokens[0], "unknown directive `" + d + "`",
       near.empty() ? "directives: " + join(kDirectiveNames) : near);
}

int Parser::directive_int(const Line& L, const Token& t, const std::string& what) const {
  if (t.text.empty() || t.text.find_first_not_of("0123456789") != std::string::npos || t.text.size() > 9)
    fail(L.number, t, "`" + t.text + "` is not a whole number", what);
  return std::stoi(t.text);
}

void Parser::dir_title(const Line& L) {
  if (titleLine_)
    fail(L.number, L.tokens[0], "second `@title`", "the title is set at line " + std::to_string(titleLine_));
  const std::string title = trim(std::string_view(L.body).substr(static_cast<std::size_t>(L.tokens[0].end() - 1)));
  if (title.empty())
    fail(L.number, L.tokens[0].end(), "`@title` without text", "@title", "write `@title what the case shows`");
  s_.title = title;
  titleLine_ = L.number;
}

void Parser::dir_tags(const Line& L) {
  if (L.tokens.size() < 2)
    fail(L.number, L.tokens[0].end(), "`@tags` without tags", "@tags", "write `@tags lighting spot`");
  for (std::size_t i = 1; i < L.tokens.size(); ++i) s_.tags.push_back(L.tokens[i].text);
}

void Parser::dir_size(const Line& L) {
  const std::string hint = "write `@size W H` with 1 <= W, H <= 4096";
  if (sizeLine_) fail(L.number, L.tokens[0], "second `@size`", "the size is set at line " + std::to_string(sizeLine_));
  if (L.tokens.size() < 3) fail(L.number, L.tokens.back().end(), "`@size` needs a width and a height", "@size", hint);
  if (L.tokens.size() > 3) fail(L.number, L.tokens[3], "too many arguments to `@size`", hint);
  const int w = directive_int(L, L.tokens[1], hint), h = directive_int(L, L.tokens[2], hint);
  if (w < 1 || w > 4096) fail(L.number, L.tokens[1], "width " + L.tokens[1].text + " is out of range", hint);
  if (h < 1 || h > 4096) fail(L.number, L.tokens[2], "height " + L.tokens[2].text + " is out of range", hint);
  s_.width = w, s_.height = h;
  sizeLine_ = L.number;
}

constexpr std::string_view kExpectNames[] = {"vertices", "coverage",  "color",   "image",
                                             "defined",  "rasterpos", "feedback"};
// §5.3 Table 5.2's feedback types, as @expect feedback spells them.
constexpr std::pair<std::string_view, gl::Enum> kFeedbackTypes[] = {{"2D", gl::FB_2D},
                                                                    {"3D", gl::FB_3D},
                                                                    {"3D_COLOR", gl::FB_3D_COLOR},
                                                                    {"3D_COLOR_TEXTURE", gl::FB_3D_COLOR_TEXTURE},
                                                                    {"4D_COLOR_TEXTURE", gl::FB_4D_COLOR_TEXTURE}};

void Parser::dir_expect(const Line& L) {
  if (L.tokens.size() < 2)
    fail(L.number, L.tokens[0].end(), "`@expect` without a layer", "@expect", "expected one of: " + join(kExpectNames));
  sawExpect_ = true;
  for (std::size_t i = 1; i < L.tokens.size(); ++i) {
    const Token& t = L.tokens[i];
    if (t.text == "vertices")
      s_.expect.vertices = true;
    else if (t.text == "coverage")
      s_.expect.coverage = true;
    else if (t.text == "color")
      s_.expect.color = true;
    else if (t.text == "defined")
      s_.expect.noCrash = true;
    else if (t.text == "rasterpos")
      s_.expect.rasterPos = true;
    else if (t.text == "feedback") {
      std::vector<std::string_view> types;
      for (const auto& [name, e] : kFeedbackTypes) types.push_back(name);
      const std::string usage = "expected: @expect feedback " + join(types, "|");
      if (s_.expect.feedbackType) fail(L.number, t, "second `@expect feedback`", "one feedback type per case");
      if (i + 1 >= L.tokens.size()) fail(L.number, t.end(), "`@expect feedback` without a type", "feedback", usage);
      const Token& ty = L.tokens[++i];
      for (const auto& [name, e] : kFeedbackTypes)
        if (ty.text == name) s_.expect.feedbackType = e;
      if (!s_.expect.feedbackType)
        fail(L.number, ty, "unknown feedback type `" + ty.text + "`", suggest(ty.text, types) + usage);
    } else if (t.text == "image")
      return dir_expect_image(L, i + 1);
    else {
      fail(L.number, t, "unknown expectation `" + t.text + "`",
           suggest(t.text, kExpectNames) + "expected one of: " + join(kExpectNames));
    }
  }
}

// image fuzzy maxDifference=a-b totalPixels=c-d (WPT reftest fuzzy syntax; N alone means N-N).
void Parser::dir_expect_image(const Line& L, std::size_t i) {
  const std::string usage = "expected: @expect image fuzzy maxDifference=a-b totalPixels=c-d";
  if (s_.expect.image) fail(L.number, L.tokens[i - 1], "second `@expect image`", "one image budget per case");
  if (i >= L.tokens.size()) fail(L.number, L.tokens[i - 1].end(), "`@expect image` without `fuzzy`", "image", usage);
  if (L.tokens[i].text != "fuzzy") fail(L.number, L.tokens[i], "expected `fuzzy`", usage);
  FuzzyBudget b;
  bool haveDiff = false, havePixels = false;
  for (++i; i < L.tokens.size(); ++i) {
    const Token& t = L.tokens[i];
    const std::size_t eq = t.text.find('=');
    const std::string key = t.text.substr(0, eq);
    if (eq == std::string::npos || (key != "maxDifference" && key != "totalPixels")) {
      const std::string_view keys[] = {"maxDifference", "totalPixels"};
      fail(L.number, t, "unknown fuzzy budget `" + t.text + "`", suggest(key, keys, "=...") + usage);
    }
    bool& have = key == "maxDifference" ? haveDiff : havePixels;
    if (have) fail(L.number, t, "`" + key + "` given twice", usage);
    have = true;
    const std::string range = t.text.substr(eq + 1);
    const int col = t.col + static_cast<int>(eq) + 1;
    const std::size_t dash = range.find('-');
    const std::string lo = range.substr(0, dash), hi = dash == std::string::npos ? lo : range.substr(dash + 1);
    auto bad = [&](const std::string& why) {
      fail(L.number, col, "bad " + key + " range `" + range + "`: " + why, range,
           key == "maxDifference" ? "maxDifference=lo-hi in units of 1/255, 0 <= lo <= hi <= 255"
                                  : "totalPixels=lo-hi, whole pixel counts with lo <= hi");
    };
    auto value = [&](const std::string& s) -> double {
      if (s.empty() || s.find_first_not_of("0123456789.") != std::string::npos ||
          classify_number(s) != NumKind::Decimal)
        bad("`" + s + "` is not a non-negative number");
      if (key == "totalPixels" && s.find('.') != std::string::npos) bad("pixel counts are whole numbers");
      return std::strtod(s.c_str(), nullptr);
    };
    const double vlo = value(lo), vhi = value(hi);
    if (vlo > vhi) bad("the low end is above the high end");
    if (key == "maxDifference") {
      if (vhi > 255) bad("a channel differs by at most 255");
      b.maxDiffLo = vlo, b.maxDiffHi = vhi;
    } else {
      if (vhi > 4096.0 * 4096.0) bad("more pixels than the largest image");
      b.pixelsLo = static_cast<long>(vlo), b.pixelsHi = static_cast<long>(vhi);
    }
  }
  if (!haveDiff || !havePixels)
    fail(L.number, L.tokens.back().end(),
         std::string("fuzzy budget lacks `") + (haveDiff ? "totalPixels" : "maxDifference") + "`", L.tokens.back().text,
         usage);
  s_.expect.image = b;
}

constexpr std::string_view kToleranceNames[] = {"color", "position", "depth"};

void Parser::dir_tolerance(const Line& L) {
  const std::string usage = "expected: @tolerance color|position|depth VALUE reason text";
  if (L.tokens.size() < 2) fail(L.number, L.tokens[0].end(), "`@tolerance` without a name", "@tolerance", usage);
  const Token& name = L.tokens[1];
  if (std::find(std::begin(kToleranceNames), std::end(kToleranceNames), name.text) == std::end(kToleranceNames)) {
    fail(L.number, name, "unknown tolerance `" + name.text + "`", suggest(name.text, kToleranceNames) + usage);
  }
  if (tolNames_.count(name.text))
    fail(L.number, name, "tolerance `" + name.text + "` set twice", "one override per name");
  if (L.tokens.size() < 3)
    fail(L.number, name.end(), "`@tolerance " + name.text + "` without a value", "@tolerance", usage);
  const Token& val = L.tokens[2];
  const NumKind kind = classify_number(val.text);
  if (kind == NumKind::Special) fail(L.number, val, "a tolerance must be finite", usage);
  const float v = parse_number(L.number, val.col, val.text);
  if (v < 0) fail(L.number, val, "a tolerance must not be negative", usage);
  const std::string reason = trim(std::string_view(L.body).substr(static_cast<std::size_t>(val.end() - 1)));
  if (reason.empty())
    fail(L.number, val.end(), "`@tolerance` without a reason", "@tolerance",
         "say why the error model's bound is not enough, e.g. `@tolerance color 2 llvmpipe lights in float`");
  tolNames_.insert(name.text);
  s_.tolerances.push_back({name.text, v, reason, L.number});
}

bool is_version(const std::string& s) {
  const std::size_t dot = s.find('.');
  return dot != std::string::npos && dot > 0 && dot + 1 < s.size() &&
         s.find_first_not_of("0123456789.") == std::string::npos && s.find('.', dot + 1) == std::string::npos;
}

bool is_extension(const std::string& s) {
  if (!s.starts_with("GL_")) return false;
  const std::size_t us = s.find('_', 3);
  if (us == std::string::npos || us == 3 || us + 1 >= s.size()) return false;
  return std::all_of(s.begin() + 3, s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

void Parser::dir_requires(const Line& L) {
  const std::string usage = "expected: @requires GL 2.1   or   @requires GL_EXT_name [GL_ARB_name ...]";
  if (L.tokens.size() < 2) fail(L.number, L.tokens[0].end(), "`@requires` without a requirement", "@requires", usage);
  for (std::size_t i = 1; i < L.tokens.size(); ++i) {
    const Token& t = L.tokens[i];
    if (t.text == "GL") {
      if (i + 1 >= L.tokens.size()) fail(L.number, t.end(), "`GL` without a version", "GL", usage);
      const Token& ver = L.tokens[++i];
      if (!is_version(ver.text))
        fail(L.number, ver, "`" + ver.text + "` is not a GL version", "write MAJOR.MINOR, e.g. 2.1");
      s_.requires_.push_back("GL " + ver.text);
    } else if (is_extension(t.text)) {
      s_.requires_.push_back(t.text);
    } else {
      fail(L.number, t, "`" + t.text + "` is neither `GL X.Y` nor an extension name", usage);
    }
  }
}

// @probe x y r g b a TOLERANCE REASON | @probe vertex N r g b a TOLERANCE REASON (harness/judge/probe.h).
void Parser::dir_probe(const Line& L) {
  const std::string usage =
      "expected: @probe x y r g b a tolerance REASON, or @probe vertex N r g b a tolerance REASON "
      "(REASON: one word naming where the value comes from)";
  Probe p;
  p.line = L.number;
  std::size_t i = 1;
  if (i < L.tokens.size() && L.tokens[i].text == "vertex") p.vertex = true, ++i;
  const std::size_t need = i + (p.vertex ? 1 : 2) + 4 + 1 + 1;
  if (L.tokens.size() < need) fail(L.number, L.tokens.back().end(), "too few values for `@probe`", "@probe", usage);
  if (L.tokens.size() > need)
    fail(L.number, L.tokens[need], "`@probe` takes one REASON word; `" + L.tokens[need].text + "` is extra", usage);
  const std::string place = p.vertex ? "a vertex index: a whole number" : "pixel coordinates: whole numbers";
  p.x = directive_int(L, L.tokens[i++], usage + "; " + place);
  if (!p.vertex) p.y = directive_int(L, L.tokens[i++], usage + "; " + place);
  if (!p.vertex && (p.x >= s_.width || p.y >= s_.height))
    fail(L.number, L.tokens[i - 2], "pixel (" + std::to_string(p.x) + "," + std::to_string(p.y) + ") is outside the " +
         std::to_string(s_.width) + "x" + std::to_string(s_.height) + " image", "put @size before @probe, or probe inside");
  for (int c = 0; c < 4; ++c, ++i) p.rgba[c] = parse_number(L.number, L.tokens[i].col, L.tokens[i].text);
  const Token& tol = L.tokens[i++];
  p.tolerance = parse_number(L.number, tol.col, tol.text);
  if (!(p.tolerance >= 0) || std::isinf(p.tolerance))
    fail(L.number, tol, "a probe tolerance must be finite and not negative", usage);
  p.reason = L.tokens[i].text;
  if (classify_number(p.reason) != NumKind::Bad)
    fail(L.number, L.tokens[i], "the REASON `" + p.reason + "` is a number", usage);
  s_.probes.push_back(p);
}

void Parser::dir_robustness(const Line& L) {
  if (robustLine_) fail(L.number, L.tokens[0], "second `@robustness`", "set at line " + std::to_string(robustLine_));
  if (L.tokens.size() > 1) fail(L.number, L.tokens[1], "`@robustness` takes no arguments", "write `@robustness` alone");
  robustLine_ = L.number;
  s_.expect.noCrash = true;
}

void Parser::dir_mesh(const Line& L) {
  const std::string usage = "expected: @mesh sphere|ellipsoid|torus|implicit key=value... (see docs/case-format.md)";
  if (openBegin)
    fail(L.number, L.tokens[0], "`@mesh` between Begin and End",
         "@mesh emits its own Begin/End; close the `Begin` at line " + std::to_string(beginLine) + " first");
  if (L.tokens.size() < 2) fail(L.number, L.tokens[0].end(), "`@mesh` without a kind", "@mesh", usage);
  const Token& kindTok = L.tokens[1];
  const auto kinds = mesh_kind_names();
  const auto kindAt = std::find(kinds.begin(), kinds.end(), kindTok.text);
  if (kindAt == kinds.end())
    fail(L.number, kindTok, "unknown mesh kind `" + kindTok.text + "`", suggest(kindTok.text, kinds) + usage);
  MeshSpec spec;
  spec.kind = static_cast<MeshKind>(kindAt - kinds.begin());
  if (spec.kind == MeshKind::Torus) spec.stacks = 8;
  std::map<std::string, const Token*> given;
  const std::vector<std::string_view> allowed = mesh_keys_of(spec.kind);
  for (std::size_t i = 2; i < L.tokens.size(); ++i) {
    const Token& t = L.tokens[i];
    const std::size_t eq = t.text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.text.size())
      fail(L.number, t, "expected key=value, found `" + t.text + "`", usage);
    const std::string key = t.text.substr(0, eq), val = t.text.substr(eq + 1);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      fail(L.number, t, "`" + key + "` is not a key of @mesh " + kindTok.text,
           suggest(key, allowed) + "keys: " + join(allowed));
    }
    if (!given.emplace(key, &t).second) fail(L.number, t, "`" + key + "` given twice", usage);
    set_mesh_key(spec, key, val, {s_.file, L.number, t.col + static_cast<int>(eq) + 1});
  }
  if (spec.kind == MeshKind::Implicit) {  // keys of a different surface are a mistake, not a no-op
    const MeshKind surf = spec.surface;
    for (const auto& [key, tok] : given) {
      const bool ok = (key != "radius" || surf == MeshKind::Sphere) &&
                      ((key != "a" && key != "b" && key != "c") || surf == MeshKind::Ellipsoid) &&
                      ((key != "R" && key != "r") || surf == MeshKind::Torus);
      if (!ok)
        fail(L.number, *tok, "`" + key + "` does not apply to surface=" + std::string(kinds[int(surf)]),
             "sphere takes radius=, ellipsoid a= b= c=, torus R= r=");
    }
  }
  const bool torus =
      spec.kind == MeshKind::Torus || (spec.kind == MeshKind::Implicit && spec.surface == MeshKind::Torus);
  if (torus && !(spec.r < spec.R)) {
    const Token* at = given.count("r") ? given["r"] : given.count("R") ? given["R"] : &kindTok;
    fail(L.number, *at, "the tube radius r must be smaller than the ring radius R",
         "r >= R makes a self-intersecting spindle torus");
  }
  auto at = [&](const char* key) { return given.count(key) ? *given.at(key) : L.tokens[1]; };
  if (spec.kind == MeshKind::Implicit) {
    const long cells = static_cast<long>(spec.grid) * spec.grid * spec.grid;
    if (cells > limits_.maxImplicitCells)
      fail(L.number, at("grid"),
           "@mesh implicit grid=" + std::to_string(spec.grid) + " has " + std::to_string(cells) + " cells; at most " +
               std::to_string(limits_.maxImplicitCells),
           "lower grid=");
  } else if (const long triangles = mesh_triangle_count(spec); triangles > limits_.maxMeshTriangles) {
    fail(L.number, at(given.count("slices") ? "slices" : "stacks"),
         "@mesh makes " + std::to_string(triangles) + " triangles; at most " + std::to_string(limits_.maxMeshTriangles),
         "lower slices= or stacks=");
  }
  std::vector<Call> generated = mesh_calls(spec, L.number, L.tokens[0].col);
  if (spec.kind == MeshKind::Implicit && static_cast<long>(generated.size() - 2) / 6 > limits_.maxMeshTriangles)
    fail(L.number, L.tokens[0],
         "@mesh implicit made " + std::to_string((generated.size() - 2) / 6) + " triangles; at most " +
             std::to_string(limits_.maxMeshTriangles),
         "lower grid=");
  // A range insert grows the vector once (geometrically), not call by call.
  s_.calls.insert(s_.calls.end(), std::make_move_iterator(generated.begin()), std::make_move_iterator(generated.end()));
}

}  // namespace ff::parse
