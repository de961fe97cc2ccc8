// The command table (expanded from FF_COMMANDS, harness/case/commands.h) and each command's
// argument grammar and GL-side checks; complete_call, the one place that knows the defaults.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "harness/case/commands.h"
#include "harness/case/parser_impl.h"
#include "harness/case/refused.h"
#include "harness/case/suggest.h"

namespace ff {
namespace parse {
namespace {

const EnumClass kCap{"capability", gl::arg::Cap};
const EnumClass kLight{"light", gl::arg::Light};
const EnumClass kLightParam{"Light parameter", gl::arg::LightParam};
const EnumClass kLightModel{"LightModel parameter", gl::arg::LightModel};
const EnumClass kColorControl{"LIGHT_MODEL_COLOR_CONTROL value", gl::arg::ColorControl};
const EnumClass kFace{"face", gl::arg::Face};
const EnumClass kMaterial{"Material parameter", gl::arg::Material};
const EnumClass kColorMaterialMode{"ColorMaterial mode", gl::arg::ColorMaterial};
const EnumClass kOrientation{"FrontFace orientation", gl::arg::Orientation};
const EnumClass kShade{"ShadeModel mode", gl::arg::Shade};
const EnumClass kBeginMode{"Begin mode", gl::arg::BeginMode};
const EnumClass kMatrixMode{"matrix mode", gl::arg::MatrixMode};
const EnumClass kClipPlane{"clip plane", gl::arg::ClipPlane};
const EnumClass kClearBit{"Clear mask bit", gl::arg::ClearBit};
const EnumClass kBlendFactor{"blend factor", gl::arg::BlendFactor};
const EnumClass kDepthFunc{"depth function", gl::arg::DepthFunc};
const EnumClass kPointParam{"PointParameter parameter", gl::arg::PointParam};
const EnumClass kProvoking{"provoking-vertex convention", gl::arg::Provoking};
const EnumClass kPolygonMode{"polygon mode", gl::arg::PolygonModeValue};

}  // namespace

// ----- Args -----

void Args::missing() {
  std::vector<std::string> words;
  std::istringstream in(usage_);
  for (std::string w; in >> w;) words.push_back(w);
  std::string name = i_ < words.size() ? words[i_] : "argument";
  name.erase(std::remove(name.begin(), name.end(), '['), name.end());
  name.erase(std::remove(name.begin(), name.end(), ']'), name.end());
  const Token& lastTok = L_.tokens.back();
  p_.fail(L_.number, lastTok.end(), "too few arguments to `" + command().text + "`: missing `" + name + "`",
          command().text, "expected: " + usage_);
}

void Args::done() {
  if (!more()) return;
  const Token& t = L_.tokens[i_];
  p_.fail(L_.number, t, "too many arguments to `" + command().text + "`: `" + t.text + "` is extra",
          "expected: " + usage_);
}

float Args::number() {
  const Token& t = next();
  return p_.parse_number(L_.number, t.col, t.text);
}

// GLint arguments (Viewport, Scissor): decimal integers, exact in binary32 (|n| <= 2^24).
// Under @robustness any number is taken (nan, 1e38, 1.5): the player converts it to GLint.
float Args::integer() {
  if (p_.robust()) return number();
  const Token& t = next();
  std::size_t i = (t.text[0] == '+' || t.text[0] == '-') ? 1 : 0;
  const bool digits = i < t.text.size() && t.text.find_first_not_of("0123456789", i) == std::string::npos;
  if (!digits) {
    if (classify_number(t.text) != NumKind::Bad)
      p_.fail(L_.number, t, "`" + t.text + "` is not an integer",
              "`" + command().text + "` takes GLint arguments: whole numbers of pixels");
    p_.fail(L_.number, t, "`" + t.text + "` is not an integer", "expected: " + usage_);
  }
  const long long n = t.text.size() - i > 9 ? (1LL << 25) : std::llabs(std::stoll(t.text));
  if (n > (1LL << 24))
    p_.fail(L_.number, t, "`" + t.text + "` is too large", "integer arguments are limited to |n| <= 16777216");
  return static_cast<float>(std::stoll(t.text));
}

gl::Enum Args::enum_arg(const EnumClass& cls) {
  const Token& t = next();
  const std::string_view name = strip_gl_prefix(t.text);
  const std::vector<std::string_view> names = enum_names_of(cls.kind);
  for (std::string_view n : names)
    if (n == name) return *enum_value(n);
  const std::string expected = "expected one of: " + join(names);
  for (std::string_view n : names)
    if (upper(name) == n)
      p_.fail(L_.number, t, "`" + t.text + "` is not spelled as GL spells it",
              "enums are upper case: write `" + std::string(n) + "`");
  if (classify_number(t.text) != NumKind::Bad)
    p_.fail(L_.number, t, "expected a " + std::string(cls.what) + ", found the number `" + t.text + "`", expected);
  if (const auto where = refused_enum(name))
    p_.fail(L_.number, t,
            "`" + std::string(name) + "` is not modelled by the reference (GL 2.1 " + std::string(*where) + ")",
            "the suite refuses state the reference would ignore; docs/case-format.md lists what is modelled");
  if (enum_value(name))
    p_.fail(L_.number, t,
            "`" + t.text + "` is a GL enum but not a " + std::string(cls.what) + " for `" + command().text + "`",
            suggest(name, names) + expected);
  p_.fail(L_.number, t, "unknown enum `" + t.text + "`", suggest(name, names) + expected);
}

// MASK: one bit or several joined by '|', each of the class `cls`.
gl::Enum bit_mask(Parser& p, Args& a, const EnumClass& cls, const char* example) {
  const Token whole = a.raw();
  gl::Enum mask = 0;
  for (std::size_t start = 0; start <= whole.text.size();) {
    const std::size_t bar = std::min(whole.text.find('|', start), whole.text.size());
    const int col = whole.col + static_cast<int>(start);
    if (bar == start)
      p.fail(a.line().number, col, "empty bit in the mask", whole.text,
             std::string("join bits with `|` and no spaces: ") + example);
    Line part;
    part.number = a.line().number;
    part.tokens = {a.command(), {whole.text.substr(start, bar - start), col}};
    Args bit(p, part);
    bit.usage(a.usage());
    mask |= bit.enum_arg(cls);
    start = bar + 1;
  }
  return mask;
}

namespace {

// ----- commands -----

constexpr std::string_view rgba = "r g b a";

void parse_enable(Parser&, Args& a, Call& c) {
  a.usage(a.command().text + " CAP");
  c.e = {a.enum_arg(kCap)};
}

// Light values: count and checks by parameter (§2.14.1, Table 2.10; glLight: INVALID_VALUE cases).
void parse_light(Parser& p, Args& a, Call& c) {
  a.usage("Light LIGHTi PNAME values...");
  c.e.push_back(a.enum_arg(kLight));
  const gl::Enum pname = a.enum_arg(kLightParam);
  const std::string pn = a.last().text;
  c.e.push_back(pname);
  const int line = a.line().number;
  switch (pname) {
    case gl::AMBIENT:
    case gl::DIFFUSE:
    case gl::SPECULAR:
      a.usage("Light LIGHTi " + pn + " r g b a");
      c.v = a.numbers(4);
      break;
    case gl::POSITION:
      a.usage("Light LIGHTi POSITION x y z w");
      c.v = a.numbers(4);
      break;
    case gl::SPOT_DIRECTION:
      a.usage("Light LIGHTi SPOT_DIRECTION x y z");
      c.v = a.numbers(3);
      break;
    case gl::SPOT_EXPONENT:
      a.usage("Light LIGHTi SPOT_EXPONENT exponent");
      c.v = a.numbers(1);
      p.require(c.v[0] >= 0 && c.v[0] <= 128, line, a.last(), "SPOT_EXPONENT must be in [0, 128]",
                "GL gives INVALID_VALUE outside [0, 128]");
      break;
    case gl::SPOT_CUTOFF:
      a.usage("Light LIGHTi SPOT_CUTOFF degrees");
      c.v = a.numbers(1);
      p.require((c.v[0] >= 0 && c.v[0] <= 90) || c.v[0] == 180, line, a.last(),
                "SPOT_CUTOFF must be in [0, 90] or exactly 180", "GL gives INVALID_VALUE for other angles");
      break;
    default:  // the three attenuation factors
      a.usage("Light LIGHTi " + pn + " factor");
      c.v = a.numbers(1);
      p.require(c.v[0] >= 0, line, a.last(), pn + " must not be negative",
                "GL gives INVALID_VALUE for a negative attenuation factor");
  }
}

void parse_light_model(Parser&, Args& a, Call& c) {
  a.usage("LightModel PNAME values...");
  const gl::Enum pname = a.enum_arg(kLightModel);
  c.e.push_back(pname);
  if (pname == gl::LIGHT_MODEL_AMBIENT) {
    a.usage("LightModel LIGHT_MODEL_AMBIENT r g b a");
    c.v = a.numbers(4);
  } else if (pname == gl::LIGHT_MODEL_COLOR_CONTROL) {
    a.usage("LightModel LIGHT_MODEL_COLOR_CONTROL SINGLE_COLOR|SEPARATE_SPECULAR_COLOR");
    c.e.push_back(a.enum_arg(kColorControl));
  } else {  // LOCAL_VIEWER, TWO_SIDE: one number, non-zero means true
    a.usage("LightModel " + a.last().text + " value");
    c.v = a.numbers(1);
  }
}

void parse_material(Parser& p, Args& a, Call& c) {
  a.usage("Material FACE PNAME values...");
  c.e.push_back(a.enum_arg(kFace));
  const gl::Enum pname = a.enum_arg(kMaterial);
  c.e.push_back(pname);
  if (pname != gl::SHININESS) {
    a.usage("Material FACE " + a.last().text + " " + std::string(rgba));
    c.v = a.numbers(4);
    return;
  }
  a.usage("Material FACE SHININESS exponent");
  c.v = a.numbers(1);
  p.require(c.v[0] >= 0 && c.v[0] <= 128, a.line().number, a.last(), "SHININESS must be in [0, 128]",
            "GL gives INVALID_VALUE outside [0, 128]");
}

void parse_color_material(Parser&, Args& a, Call& c) {
  a.usage("ColorMaterial FACE MODE");
  c.e = {a.enum_arg(kFace), a.enum_arg(kColorMaterialMode)};
}
void parse_front_face(Parser&, Args& a, Call& c) { a.usage("FrontFace CW|CCW"), c.e = {a.enum_arg(kOrientation)}; }
void parse_cull_face(Parser&, Args& a, Call& c) { a.usage("CullFace FACE"), c.e = {a.enum_arg(kFace)}; }
void parse_shade_model(Parser&, Args& a, Call& c) { a.usage("ShadeModel FLAT|SMOOTH"), c.e = {a.enum_arg(kShade)}; }
// ProvokingVertex (GL 3.2 §2.19, EXT_provoking_vertex): a case using it says `@requires`.
void parse_provoking_vertex(Parser&, Args& a, Call& c) {
  a.usage("ProvokingVertex FIRST_VERTEX_CONVENTION|LAST_VERTEX_CONVENTION");
  c.e = {a.enum_arg(kProvoking)};
}
void parse_polygon_mode(Parser&, Args& a, Call& c) {
  a.usage("PolygonMode FRONT|BACK|FRONT_AND_BACK POINT|LINE|FILL");
  c.e = {a.enum_arg(kFace), a.enum_arg(kPolygonMode)};
}
// EdgeFlag TRUE|FALSE (§2.6.2): v = {1} or {0}.
void parse_edge_flag(Parser& p, Args& a, Call& c) {
  a.usage("EdgeFlag TRUE|FALSE");
  const Token& t = a.raw();
  const std::string_view w = strip_gl_prefix(t.text);
  if (w != "TRUE" && w != "FALSE")
    p.fail(a.line().number, t, "`" + t.text + "` is not TRUE or FALSE", "expected: " + a.usage());
  c.v = {w == "TRUE" ? 1.0f : 0.0f};
}
// LineStipple factor pattern (§3.4.2): factor a GLint (GL clamps it to [1, 256], so 0 or 1000 are
// legal and test the clamp); pattern a GLushort, decimal or 0x hexadecimal, at most 0xFFFF.
void parse_line_stipple(Parser& p, Args& a, Call& c) {
  a.usage("LineStipple factor pattern   (pattern: 0..65535 or 0x0000..0xFFFF)");
  c.v.push_back(a.integer());
  const Token& t = a.raw();
  const bool hex = t.text.size() > 2 && (t.text.starts_with("0x") || t.text.starts_with("0X"));
  const std::string digits = hex ? t.text.substr(2) : t.text;
  const bool ok = !digits.empty() && digits.size() <= 5 &&
                  digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") == std::string::npos;
  const unsigned long v = ok ? std::stoul(digits, nullptr, hex ? 16 : 10) : 0;
  if (!ok || v > 0xFFFF)
    p.fail(a.line().number, t, "`" + t.text + "` is not a 16-bit pattern", "write 0..65535 or 0x0000..0xFFFF");
  c.v.push_back(static_cast<float>(v));
}
void parse_normal(Parser&, Args& a, Call& c) { a.usage("Normal nx ny nz"), c.v = a.numbers(3); }
void parse_secondary(Parser&, Args& a, Call& c) { a.usage("SecondaryColor r g b"), c.v = a.numbers(3); }

void parse_color(Parser&, Args& a, Call& c) {
  a.usage("Color r g b [a]");
  c.v = a.numbers(3);
  if (a.more()) c.v.push_back(a.number());
}

// Vertex outside Begin/End is undefined in GL (§2.6.3); the suite rejects it.
void parse_vertex(Parser& p, Args& a, Call& c) {
  a.usage("Vertex x y [z [w]]");
  if (!p.openBegin)
    p.fail(a.line().number, a.command(), "`Vertex` outside Begin/End", "put it between `Begin MODE` and `End`");
  c.v = a.numbers(2);
  if (a.more()) c.v.push_back(a.number());
  if (a.more()) c.v.push_back(a.number());
}

// Begin inside Begin is INVALID_OPERATION (§2.6.3); the suite rejects it.
void parse_begin(Parser& p, Args& a, Call& c) {
  a.usage("Begin MODE");
  if (p.openBegin)
    p.fail(a.line().number, a.command(), "nested `Begin`",
           "the `Begin` at line " + std::to_string(p.beginLine) + " has no `End` yet; add `End` before this line");
  c.e = {a.enum_arg(kBeginMode)};
  p.openBegin = a.command();
  p.beginLine = a.line().number;
}

// §2.13: RasterPos is not allowed between Begin and End (the table's INSIDE_BEGIN says so).
void parse_raster_pos(Parser&, Args& a, Call& c) {
  a.usage("RasterPos x y [z [w]]");
  c.v = a.numbers(2);
  if (a.more()) c.v.push_back(a.number());
  if (a.more()) c.v.push_back(a.number());
}

void parse_end(Parser& p, Args& a, Call&) {
  a.usage("End");
  if (!p.openBegin)
    p.fail(a.line().number, a.command(), "`End` without `Begin`", "remove it, or add `Begin MODE` before it");
  p.openBegin.reset();
}

void parse_matrix_mode(Parser& p, Args& a, Call& c) {
  a.usage("MatrixMode MODELVIEW|PROJECTION");
  c.e = {a.enum_arg(kMatrixMode)};
  p.matrixMode = c.e[0];
}

void parse_no_args(Parser&, Args& a, Call&) { a.usage(a.command().text); }

void parse_matrix16(Parser&, Args& a, Call& c) {
  std::string u = a.command().text;
  for (int k = 0; k < 16; ++k) u += " m" + std::to_string(k);
  a.usage(u + "   (column-major, as GL)");
  c.v = a.numbers(16);
}

void parse_xyz(Parser&, Args& a, Call& c) { a.usage(a.command().text + " x y z"), c.v = a.numbers(3); }

void parse_rotate(Parser& p, Args& a, Call& c) {
  a.usage("Rotate angle x y z");
  c.v = a.numbers(4);
  p.require(c.v[1] != 0 || c.v[2] != 0 || c.v[3] != 0, a.line().number, a.command(), "rotation axis is (0, 0, 0)",
            "glRotate normalizes the axis; give a non-zero one");
}

// glOrtho / glFrustum: INVALID_VALUE if left = right, bottom = top, near = far; Frustum also if
// near or far is not positive.
void parse_ortho(Parser& p, Args& a, Call& c) {
  const bool frustum = a.command().text == "Frustum";
  a.usage(a.command().text + " left right bottom top near far");
  c.v = a.numbers(6);
  const int line = a.line().number;
  p.require(c.v[0] != c.v[1], line, a.command(), "left equals right", "GL gives INVALID_VALUE");
  p.require(c.v[2] != c.v[3], line, a.command(), "bottom equals top", "GL gives INVALID_VALUE");
  p.require(c.v[4] != c.v[5], line, a.command(), "near equals far", "GL gives INVALID_VALUE");
  if (frustum)
    p.require(c.v[4] > 0 && c.v[5] > 0, line, a.command(), "Frustum near and far must be positive",
              "GL gives INVALID_VALUE");
}

// gluLookAt: the view direction is center - eye; a zero one, or an up vector parallel to it,
// makes the basis degenerate (0/0).
void parse_look_at(Parser& p, Args& a, Call& c) {
  a.usage("LookAt eyeX eyeY eyeZ centerX centerY centerZ upX upY upZ");
  c.v = a.numbers(9);
  const double f[3] = {double(c.v[3]) - c.v[0], double(c.v[4]) - c.v[1], double(c.v[5]) - c.v[2]};
  const double up[3] = {c.v[6], c.v[7], c.v[8]};
  const double s[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  p.require(f[0] != 0 || f[1] != 0 || f[2] != 0, a.line().number, a.command(), "eye equals center",
            "gluLookAt needs a view direction");
  p.require(s[0] != 0 || s[1] != 0 || s[2] != 0, a.line().number, a.command(),
            "up is parallel to the view direction (or zero)", "choose an up vector not along center - eye");
}

// §2.10.2: stack overflow / underflow are GL errors; the suite rejects them outside @robustness.
void parse_push(Parser& p, Args& a, Call&) {
  a.usage("PushMatrix");
  if (p.deferred()) return;  // compiled into a list: checked when it runs
  int& depth = p.matrixMode == gl::MODELVIEW ? p.modelviewDepth : p.projectionDepth;
  const int max = p.matrixMode == gl::MODELVIEW ? gl::kModelviewStackDepth : gl::kProjectionStackDepth;
  p.require(depth < max, a.line().number, a.command(), "matrix stack overflow",
            "the " + enum_name(p.matrixMode) + " stack holds " + std::to_string(max) + " matrices");
  depth = std::min(depth + 1, max);
}

void parse_pop(Parser& p, Args& a, Call&) {
  a.usage("PopMatrix");
  if (p.deferred()) return;
  int& depth = p.matrixMode == gl::MODELVIEW ? p.modelviewDepth : p.projectionDepth;
  p.require(depth > 1, a.line().number, a.command(), "matrix stack underflow",
            "no PushMatrix on the " + enum_name(p.matrixMode) + " stack to pop");
  depth = std::max(depth - 1, 1);
}

// Viewport/Scissor: GLint x y, GLsizei w h; negative sizes are INVALID_VALUE.
void parse_rect(Parser& p, Args& a, Call& c) {
  a.usage(a.command().text + " x y width height");
  for (int k = 0; k < 4; ++k) {
    c.v.push_back(a.integer());
    if (k >= 2)
      p.require(c.v[k] >= 0, a.line().number, a.last(), "negative " + std::string(k == 2 ? "width" : "height"),
                "GL gives INVALID_VALUE for a negative size");
  }
}

void parse_depth_range(Parser&, Args& a, Call& c) { a.usage("DepthRange near far"), c.v = a.numbers(2); }

void parse_clip_plane(Parser&, Args& a, Call& c) {
  a.usage("ClipPlane CLIP_PLANEi a b c d");
  c.e = {a.enum_arg(kClipPlane)};
  c.v = a.numbers(4);
}

// PointSize / LineWidth: INVALID_VALUE if <= 0.
void parse_size(Parser& p, Args& a, Call& c) {
  const bool point = a.command().text == "PointSize";
  a.usage(point ? "PointSize size" : "LineWidth width");
  c.v = a.numbers(1);
  p.require(c.v[0] > 0, a.line().number, a.last(), a.command().text + " must be positive",
            "GL gives INVALID_VALUE for a size <= 0");
}

void parse_clear_color(Parser&, Args& a, Call& c) { a.usage("ClearColor r g b a"), c.v = a.numbers(4); }

// Clear MASK: one bit or several joined by '|' (COLOR_BUFFER_BIT|DEPTH_BUFFER_BIT); e = {mask}.

void parse_clear(Parser& p, Args& a, Call& c) {
  a.usage("Clear COLOR_BUFFER_BIT[|DEPTH_BUFFER_BIT]");
  c.e = {bit_mask(p, a, kClearBit, "COLOR_BUFFER_BIT|DEPTH_BUFFER_BIT")};
}

// BlendFunc SFACTOR DFACTOR (§4.1.8): the factors the reference models; equation FUNC_ADD.
void parse_blend_func(Parser&, Args& a, Call& c) {
  a.usage("BlendFunc SFACTOR DFACTOR   (ZERO, ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA)");
  c.e = {a.enum_arg(kBlendFactor), a.enum_arg(kBlendFactor)};
}

// DepthFunc FUNC (§4.1.6): NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS.
void parse_depth_func(Parser&, Args& a, Call& c) {
  a.usage("DepthFunc NEVER|LESS|EQUAL|LEQUAL|GREATER|NOTEQUAL|GEQUAL|ALWAYS");
  c.e = {a.enum_arg(kDepthFunc)};
}

// DepthMask TRUE|FALSE (§4.2.2): a GLboolean, held as 1 or 0 in v.
void parse_depth_mask(Parser& p, Args& a, Call& c) {
  a.usage("DepthMask TRUE|FALSE");
  const Token t = a.raw();
  const std::string_view name = strip_gl_prefix(t.text);
  if (name != "TRUE" && name != "FALSE")
    p.fail(a.line().number, t, "`" + t.text + "` is not a GLboolean", "write `DepthMask TRUE` or `DepthMask FALSE`");
  c.v = {name == "TRUE" ? 1.0f : 0.0f};
}

// ClearDepth depth (§4.2.3): any value; GL clamps it to [0, 1].
void parse_clear_depth(Parser&, Args& a, Call& c) { a.usage("ClearDepth depth"), c.v = a.numbers(1); }

// PointParameter PNAME values (§3.3): one value, or a b c for POINT_DISTANCE_ATTENUATION; a negative
// size bound or fade threshold is INVALID_VALUE.
void parse_point_param(Parser& p, Args& a, Call& c) {
  a.usage("PointParameter PNAME values...");
  c.e = {a.enum_arg(kPointParam)};
  const std::string pn = a.last().text;
  if (c.e[0] == gl::POINT_DISTANCE_ATTENUATION) {
    a.usage("PointParameter POINT_DISTANCE_ATTENUATION a b c");
    c.v = a.numbers(3);
    return;
  }
  a.usage("PointParameter " + pn + " value");
  c.v = a.numbers(1);
  p.require(c.v[0] >= 0, a.line().number, a.last(), pn + " must not be negative",
            "GL gives INVALID_VALUE for a negative " + pn);
}

struct CommandDef {
  std::string_view name;
  Op op;
  bool insideBegin;  // allowed between Begin and End (§2.6.3)
  void (*parse)(Parser&, Args&, Call&);
};

#define FF_COMMAND_DEF(name, inside, parse, ...) {#name, Op::name, inside, parse},
constexpr CommandDef kCommands[] = {FF_COMMANDS(FF_COMMAND_DEF)};
#undef FF_COMMAND_DEF

std::vector<std::string_view> command_names() {
  std::vector<std::string_view> v;
  for (const CommandDef& d : kCommands) v.push_back(d.name);
  return v;
}

const CommandDef* find_command(std::string_view name) {
  for (const CommandDef& d : kCommands)
    if (d.name == name) return &d;
  return nullptr;
}

// "glVertex3fv" -> "Vertex", "Lightf" -> "Light": the C name without prefix and type suffix.
std::string strip_c_spelling(std::string_view name) {
  if (name.starts_with("gl") && name.size() > 2 && std::isupper(static_cast<unsigned char>(name[2])))
    name.remove_prefix(2);
  if (name.ends_with("v")) name.remove_suffix(1);
  for (std::string_view suffix : {"ub", "us", "ui", "b", "s", "i", "f", "d"})
    if (name.ends_with(suffix)) {
      name.remove_suffix(suffix.size());
      break;
    }
  if (!name.empty() && name.back() >= '1' && name.back() <= '4') name.remove_suffix(1);
  return std::string(name);
}

// "Material, Normal, Color, SecondaryColor and Vertex": the table's per-vertex commands (End aside).
std::string inside_begin_names() {
  std::vector<std::string_view> v;
  for (const CommandDef& d : kCommands)
    if (d.insideBegin && d.op != Op::End) v.push_back(d.name);
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i)
    s += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + std::string(v[i]);
  return s;
}

}  // namespace

void Parser::unknown_command(const Line& L) const {
  const Token& t = L.tokens[0];
  for (const CommandDef& d : kCommands)
    if (upper(d.name) == upper(t.text))
      fail(L.number, t, "unknown command `" + t.text + "`",
           "commands are case-sensitive: write `" + std::string(d.name) + "`");
  const std::string plain = strip_c_spelling(t.text);
  for (const std::string& n : {t.text, plain})
    if (const auto where = refused_command(n))
      fail(L.number, t, "`" + n + "` is not modelled by the reference (GL 2.1 " + std::string(*where) + ")",
           "the suite refuses what the reference would ignore; docs/case-format.md lists what is modelled");
  if (plain != t.text && find_command(plain))
    fail(L.number, t, "unknown command `" + t.text + "`",
         "write `" + plain + "`: commands drop the gl prefix and the type suffix");
  const auto names = command_names();
  const std::string near = trim(suggest(t.text, names));
  fail(L.number, t, "unknown command `" + t.text + "`", near.empty() ? "known commands: " + join(names) : near);
}

void Parser::command(const Line& L) {
  const Token& t = L.tokens[0];
  const CommandDef* def = find_command(t.text);
  if (!def) unknown_command(L);
  // §2.6.3: only per-vertex commands (and Material) may come between Begin and End.
  if (openBegin && !def->insideBegin)
    fail(L.number, t, "`" + t.text + "` is not allowed between Begin and End",
         "only " + inside_begin_names() + " may come between the `Begin` at line " + std::to_string(beginLine) +
             " and its `End`; move it before the `Begin`");
  Call c;
  c.op = def->op;
  c.line = L.number;
  c.column = t.col;
  Args a(*this, L);
  def->parse(*this, a, c);
  a.done();
  complete_call(c);
  // A list body keeps the lines whose checks depend on the stacks at the time it runs (lists.cpp).
  const bool stackLine = c.op == Op::PushMatrix || c.op == Op::PopMatrix || c.op == Op::MatrixMode ||
                         c.op == Op::PushAttrib || c.op == Op::PopAttrib || c.op == Op::CallList;
  if (list.name != 0 && stackLine) list.body.push_back(L);
  s_.calls.push_back(std::move(c));
}

void Parser::reparse(const Line& L) {
  const CommandDef* def = find_command(L.tokens[0].text);
  Call c;
  Args a(*this, L);
  def->parse(*this, a, c);
}

}  // namespace parse

// ----- complete calls -----

namespace {

struct ValueLayout {
  std::string_view name;
  std::size_t required = 0, full = 0;
  float defaults[16] = {};  // for slots required..full-1
};

constexpr ValueLayout layout(std::string_view name, std::size_t required, std::size_t full,
                             std::initializer_list<float> defaults) {
  ValueLayout l{name, required, full, {}};
  std::size_t i = required;
  for (float d : defaults) l.defaults[i++] = d;
  return l;
}

#define FF_LAYOUT(name, inside, parse, required, full, ...) layout(#name, required, full, {__VA_ARGS__}),
constexpr ValueLayout kLayouts[] = {FF_COMMANDS(FF_LAYOUT)};
#undef FF_LAYOUT

const ValueLayout& layout_of(Op op) { return kLayouts[static_cast<std::size_t>(op)]; }

}  // namespace

std::string_view command_name(Op op) { return layout_of(op).name; }

bool is_complete(const Call& c) { return c.v.size() >= layout_of(c.op).full && (c.op != Op::Clear || !c.e.empty()); }

void complete_call(Call& c) {
  const ValueLayout& l = layout_of(c.op);
  if (c.v.size() < l.required)
    throw std::invalid_argument(std::string(l.name) + " needs " + std::to_string(l.required) + " values, has " +
                                std::to_string(c.v.size()));
  for (std::size_t i = c.v.size(); i < l.full; ++i) c.v.push_back(l.defaults[i]);
  if (c.op == Op::Clear && c.e.empty()) c.e = {gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT};
}

}  // namespace ff
