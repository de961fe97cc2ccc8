// The case-file parser. The format's one description is docs/case-format.md; this file follows it.
#include "harness/case/parser.h"

#include <mpfr.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string_view>

#include "harness/case/enum_names.h"
#include "harness/case/mesh.h"

namespace ff {
namespace {

using namespace std::string_literals;

// ---------------------------------------------------------------------------------------------
// Lines and tokens
// ---------------------------------------------------------------------------------------------

struct Token {
  std::string text;
  int col = 0;  // 1-based column of the token's first character (a tab counts as one column)
  int end() const { return col + static_cast<int>(text.size()); }  // column just past it
};

struct Line {
  int number = 0;
  std::string body;  // the line without its comment
  std::vector<Token> tokens;
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Splits one physical line: '#' starts a comment anywhere; tokens are runs of non-blanks.
// A control character (other than tab, or a final CR) is an error: it is invisible in an editor.
Line split_line(std::string_view raw, int number, const std::string& file) {
  if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
  Line L;
  L.number = number;
  L.body = std::string(raw.substr(0, raw.find('#')));
  for (std::size_t i = 0; i < L.body.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(L.body[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      throw UserError({file, number, static_cast<int>(i) + 1}, "control character in case file", hex,
                      "case files are plain text; remove the character (only tabs and spaces separate tokens)");
    }
  }
  for (std::size_t i = 0; i < L.body.size();) {
    if (is_blank(L.body[i])) { ++i; continue; }
    std::size_t j = i;
    while (j < L.body.size() && !is_blank(L.body[j])) ++j;
    L.tokens.push_back({L.body.substr(i, j - i), static_cast<int>(i) + 1});
    i = j;
  }
  return L;
}

std::vector<std::string_view> physical_lines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte order mark
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

std::string trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return std::string(s);
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::string join(std::span<const std::string_view> names, std::string_view sep = ", ") {
  std::string s;
  for (std::string_view n : names) s += (s.empty() ? "" : std::string(sep)) + std::string(n);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Numbers: every argument becomes a binary32 (round to nearest for decimals; hex floats exact)
// ---------------------------------------------------------------------------------------------

enum class NumKind { Decimal, Hex, Special, Bad };

bool scan_digits(std::string_view t, std::size_t& i, bool hex) {
  const std::size_t start = i;
  while (i < t.size() && (hex ? std::isxdigit(static_cast<unsigned char>(t[i]))
                              : std::isdigit(static_cast<unsigned char>(t[i]))))
    ++i;
  return i > start;
}

// decimal: [+-]? (D+ (. D*)? | . D+) ([eE] [+-]? D+)?    hex: [+-]? 0x (H+ (. H*)? | . H+) ([pP] [+-]? D+)?
// special: nan, inf, +inf, -inf
NumKind classify_number(std::string_view t) {
  if (t == "nan" || t == "inf" || t == "+inf" || t == "-inf") return NumKind::Special;
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  const bool hex = t.size() >= i + 2 && t[i] == '0' && (t[i + 1] == 'x' || t[i + 1] == 'X');
  if (hex) i += 2;
  const bool whole = scan_digits(t, i, hex);
  bool frac = false;
  if (i < t.size() && t[i] == '.') ++i, frac = scan_digits(t, i, hex);
  if (!whole && !frac) return NumKind::Bad;
  if (i < t.size() && (hex ? (t[i] == 'p' || t[i] == 'P') : (t[i] == 'e' || t[i] == 'E'))) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!scan_digits(t, i, false)) return NumKind::Bad;
  }
  if (i != t.size()) return NumKind::Bad;
  return hex ? NumKind::Hex : NumKind::Decimal;
}

// Whether the significand (before the exponent) has a non-zero digit: a value that is not zero.
bool significand_nonzero(std::string_view t, bool hex) {
  std::size_t i = t.find_first_not_of("+-");
  if (hex) i += 2;
  for (; i < t.size(); ++i) {
    const char c = t[i];
    if (hex ? (c == 'p' || c == 'P') : (c == 'e' || c == 'E')) break;
    if (std::isxdigit(static_cast<unsigned char>(c)) && c != '0') return true;
  }
  return false;
}

// A hex float is exact iff its value (read at a precision wide enough to hold every digit)
// equals the binary32 that strtof rounded it to.
bool hex_exact_in_binary32(const std::string& t, float f) {
  mpfr_t x;
  mpfr_init2(x, static_cast<mpfr_prec_t>(4 * t.size() + 16));
  const int inexactRead = mpfr_strtofr(x, t.c_str(), nullptr, 0, MPFR_RNDN);
  const bool exact = inexactRead == 0 && mpfr_cmp_d(x, static_cast<double>(f)) == 0;
  mpfr_clear(x);
  return exact;
}

std::string hexfloat(float f) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%a", static_cast<double>(f));
  return buf;
}

constexpr const char* kNumberHint =
    "numbers are decimal (0.5, -2, 1e-3) or C hex floats (0x1.8p-1); nan, inf, -inf need @robustness";

// ---------------------------------------------------------------------------------------------
// Enum classes: which enums each argument accepts
// ---------------------------------------------------------------------------------------------

struct EnumClass {
  std::string_view what;
  std::span<const std::string_view> names;
};

constexpr std::string_view kCapNames[] = {
    "LIGHTING", "LIGHT0", "LIGHT1", "LIGHT2", "LIGHT3", "LIGHT4", "LIGHT5", "LIGHT6", "LIGHT7",
    "COLOR_MATERIAL", "NORMALIZE", "RESCALE_NORMAL", "CULL_FACE", "CLIP_PLANE0", "CLIP_PLANE1",
    "CLIP_PLANE2", "CLIP_PLANE3", "CLIP_PLANE4", "CLIP_PLANE5", "DITHER", "LINE_SMOOTH", "POINT_SMOOTH",
    "POLYGON_SMOOTH", "MULTISAMPLE", "SCISSOR_TEST", "DEPTH_TEST", "BLEND", "LINE_STIPPLE", "COLOR_SUM"};
constexpr std::string_view kLightNames[] = {"LIGHT0", "LIGHT1", "LIGHT2", "LIGHT3",
                                            "LIGHT4", "LIGHT5", "LIGHT6", "LIGHT7"};
constexpr std::string_view kLightParamNames[] = {
    "AMBIENT", "DIFFUSE", "SPECULAR", "POSITION", "SPOT_DIRECTION", "SPOT_EXPONENT", "SPOT_CUTOFF",
    "CONSTANT_ATTENUATION", "LINEAR_ATTENUATION", "QUADRATIC_ATTENUATION"};
constexpr std::string_view kLightModelNames[] = {"LIGHT_MODEL_AMBIENT", "LIGHT_MODEL_LOCAL_VIEWER",
                                                 "LIGHT_MODEL_TWO_SIDE", "LIGHT_MODEL_COLOR_CONTROL"};
constexpr std::string_view kColorControlNames[] = {"SINGLE_COLOR", "SEPARATE_SPECULAR_COLOR"};
constexpr std::string_view kFaceNames[] = {"FRONT", "BACK", "FRONT_AND_BACK"};
constexpr std::string_view kMaterialNames[] = {"AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION",
                                               "AMBIENT_AND_DIFFUSE", "SHININESS"};
constexpr std::string_view kColorMaterialNames[] = {"EMISSION", "AMBIENT", "DIFFUSE", "SPECULAR",
                                                    "AMBIENT_AND_DIFFUSE"};
constexpr std::string_view kOrientationNames[] = {"CW", "CCW"};
constexpr std::string_view kShadeNames[] = {"FLAT", "SMOOTH"};
constexpr std::string_view kBeginModeNames[] = {"POINTS", "LINES", "LINE_STRIP", "LINE_LOOP", "TRIANGLES",
                                                "TRIANGLE_STRIP", "TRIANGLE_FAN", "QUADS", "QUAD_STRIP",
                                                "POLYGON"};
constexpr std::string_view kMatrixModeNames[] = {"MODELVIEW", "PROJECTION"};
constexpr std::string_view kClipPlaneNames[] = {"CLIP_PLANE0", "CLIP_PLANE1", "CLIP_PLANE2",
                                                "CLIP_PLANE3", "CLIP_PLANE4", "CLIP_PLANE5"};
constexpr std::string_view kClearBitNames[] = {"COLOR_BUFFER_BIT", "DEPTH_BUFFER_BIT"};
constexpr std::string_view kBlendFactorNames[] = {"ZERO", "ONE", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"};

const EnumClass kCap{"capability", kCapNames};
const EnumClass kLight{"light", kLightNames};
const EnumClass kLightParam{"Light parameter", kLightParamNames};
const EnumClass kLightModel{"LightModel parameter", kLightModelNames};
const EnumClass kColorControl{"LIGHT_MODEL_COLOR_CONTROL value", kColorControlNames};
const EnumClass kFace{"face", kFaceNames};
const EnumClass kMaterial{"Material parameter", kMaterialNames};
const EnumClass kColorMaterialMode{"ColorMaterial mode", kColorMaterialNames};
const EnumClass kOrientation{"FrontFace orientation", kOrientationNames};
const EnumClass kShade{"ShadeModel mode", kShadeNames};
const EnumClass kBeginMode{"Begin mode", kBeginModeNames};
const EnumClass kMatrixMode{"matrix mode", kMatrixModeNames};
const EnumClass kClipPlane{"clip plane", kClipPlaneNames};
const EnumClass kClearBit{"Clear mask bit", kClearBitNames};
const EnumClass kBlendFactor{"blend factor", kBlendFactorNames};

// ---------------------------------------------------------------------------------------------
// The parser
// ---------------------------------------------------------------------------------------------

class Parser;

// Reads one command's arguments left to right against a usage string such as
// "Light LIGHTi POSITION x y z w": usage word k names argument k, so a missing one is named.
class Args {
 public:
  Args(Parser& p, const Line& L) : p_(p), L_(L) {}
  void usage(std::string u) { usage_ = std::move(u); }
  const std::string& usage() const { return usage_; }
  bool more() const { return i_ < L_.tokens.size(); }
  const Token& command() const { return L_.tokens[0]; }
  const Token& last() const { return L_.tokens[i_ - 1]; }  // the token read most recently
  const Line& line() const { return L_; }
  const Token& raw() { return next(); }  // the next token, unparsed

  gl::Enum enum_arg(const EnumClass& cls);
  float number();
  float integer();
  std::vector<float> numbers(int n) {
    std::vector<float> v;
    for (int k = 0; k < n; ++k) v.push_back(number());
    return v;
  }
  void done();  // no trailing token

 private:
  [[noreturn]] void missing();
  const Token& next() {
    if (!more()) missing();
    return L_.tokens[i_++];
  }
  Parser& p_;
  const Line& L_;
  std::size_t i_ = 1;
  std::string usage_;
};

struct CommandDef {
  std::string_view name;
  Op op;
  bool insideBegin;  // allowed between Begin and End (§2.6.3)
  void (*parse)(Parser&, Args&, Call&);
};

class Parser {
 public:
  Parser(Scene& s, bool robust, const ParseLimits& limits) : s_(s), robust_(robust), limits_(limits) {}

  [[noreturn]] void fail(int line, int col, std::string msg, std::string token, std::string hint) const {
    throw UserError({s_.file, line, col}, std::move(msg), std::move(token), std::move(hint));
  }
  [[noreturn]] void fail(int line, const Token& t, std::string msg, std::string hint) const {
    fail(line, t.col, std::move(msg), t.text, std::move(hint));
  }
  // An out-of-range value: an error unless the case is a @robustness case (GL then reports it).
  void require(bool ok, int line, const Token& t, std::string msg, std::string hint) const {
    if (!ok && !robust_) fail(line, t, std::move(msg), hint + " (allowed in an @robustness case)");
  }
  bool robust() const { return robust_; }

  void parse_line(const Line& L) {
    if (L.tokens.empty()) return;
    if (L.tokens[0].text.starts_with("@")) directive(L);
    else command(L);
  }
  void finish();

  // State the validation needs (GL's rules on Begin/End and the matrix stacks).
  std::optional<Token> openBegin;
  int beginLine = 0;
  gl::Enum matrixMode = gl::MODELVIEW;
  int modelviewDepth = 1, projectionDepth = 1;

 private:
  void command(const Line& L);
  void directive(const Line& L);
  void unknown_command(const Line& L) const;
  void dir_title(const Line& L);
  void dir_tags(const Line& L);
  void dir_size(const Line& L);
  void dir_expect(const Line& L);
  void dir_expect_image(const Line& L, std::size_t i);
  void dir_tolerance(const Line& L);
  void dir_requires(const Line& L);
  void dir_robustness(const Line& L);
  void dir_mesh(const Line& L);
  void check_mesh_size(const Line& L, const MeshSpec& spec, const std::map<std::string, const Token*>& given) const;
  int directive_int(const Line& L, const Token& t, const std::string& what) const;
  float directive_number(const Line& L, int col, std::string_view text) const;

  Scene& s_;
  bool robust_;
  ParseLimits limits_;
  bool sawExpect_ = false;
  int titleLine_ = 0, sizeLine_ = 0, robustLine_ = 0;
  std::set<std::string> tolNames_;

 public:
  float parse_number(int line, int col, std::string_view text) const;
};

// ----- numbers -----

float Parser::parse_number(int line, int col, std::string_view text) const {
  const std::string s(text);
  const NumKind kind = classify_number(text);
  if (kind == NumKind::Bad) fail(line, col, "`" + s + "` is not a number", s, kNumberHint);
  if (kind == NumKind::Special && !robust_)
    fail(line, col, "`" + s + "` is only allowed in an @robustness case", s,
         "add an `@robustness` line to the file to send nan/inf to GL on purpose");
  errno = 0;
  const float f = std::strtof(s.c_str(), nullptr);
  if (kind == NumKind::Special) return f;
  if (std::isinf(f))
    fail(line, col, "`" + s + "` is outside the binary32 range", s,
         "the largest float is 3.40282347e38 (0x1.fffffep127); infinity is `inf`, under @robustness");
  if (f == 0.0f && significand_nonzero(text, kind == NumKind::Hex))
    fail(line, col, "`" + s + "` underflows to zero in binary32", s,
         "the smallest positive float is 1.4e-45 (0x1p-149); write 0 for zero");
  if (kind == NumKind::Hex && !hex_exact_in_binary32(s, f))
    fail(line, col, "hex float `" + s + "` is not exactly a binary32 value", s,
         "binary32 has a 24-bit significand; the nearest one is " + hexfloat(f) +
             " (write a decimal if rounding is intended)");
  return f;
}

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
  for (std::string_view n : cls.names)
    if (n == name) return *enum_value(n);
  const std::string expected = "expected one of: " + join(cls.names);
  for (std::string_view n : cls.names)
    if (upper(name) == n)
      p_.fail(L_.number, t, "`" + t.text + "` is not spelled as GL spells it",
              "enums are upper case: write `" + std::string(n) + "`");
  if (classify_number(t.text) != NumKind::Bad)
    p_.fail(L_.number, t, "expected a " + std::string(cls.what) + ", found the number `" + t.text + "`",
            expected);
  const std::string near = nearest_name(name, cls.names);
  if (enum_value(name))
    p_.fail(L_.number, t,
            "`" + t.text + "` is a GL enum but not a " + std::string(cls.what) + " for `" + command().text + "`",
            (near.empty() ? "" : "did you mean `" + near + "`? ") + expected);
  p_.fail(L_.number, t, "unknown enum `" + t.text + "`",
          near.empty() ? expected : "did you mean `" + near + "`? " + expected);
}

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
    case gl::AMBIENT: case gl::DIFFUSE: case gl::SPECULAR:
      a.usage("Light LIGHTi " + pn + " r g b a"); c.v = a.numbers(4); break;
    case gl::POSITION: a.usage("Light LIGHTi POSITION x y z w"); c.v = a.numbers(4); break;
    case gl::SPOT_DIRECTION: a.usage("Light LIGHTi SPOT_DIRECTION x y z"); c.v = a.numbers(3); break;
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

void parse_end(Parser& p, Args& a, Call&) {
  a.usage("End");
  if (!p.openBegin) p.fail(a.line().number, a.command(), "`End` without `Begin`", "remove it, or add `Begin MODE` before it");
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
  p.require(c.v[1] != 0 || c.v[2] != 0 || c.v[3] != 0, a.line().number, a.command(),
            "rotation axis is (0, 0, 0)", "glRotate normalizes the axis; give a non-zero one");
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
  int& depth = p.matrixMode == gl::MODELVIEW ? p.modelviewDepth : p.projectionDepth;
  const int max = p.matrixMode == gl::MODELVIEW ? gl::kModelviewStackDepth : gl::kProjectionStackDepth;
  p.require(depth < max, a.line().number, a.command(), "matrix stack overflow",
            "the " + enum_name(p.matrixMode) + " stack holds " + std::to_string(max) + " matrices");
  depth = std::min(depth + 1, max);
}

void parse_pop(Parser& p, Args& a, Call&) {
  a.usage("PopMatrix");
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
  const Token whole = a.raw();
  gl::Enum mask = 0;
  for (std::size_t start = 0; start <= whole.text.size();) {
    std::size_t bar = std::min(whole.text.find('|', start), whole.text.size());
    const int col = whole.col + static_cast<int>(start);
    if (bar == start)
      p.fail(a.line().number, col, "empty bit in Clear mask", whole.text,
             "join bits with `|` and no spaces: COLOR_BUFFER_BIT|DEPTH_BUFFER_BIT");
    Line part;
    part.number = a.line().number;
    part.tokens = {a.command(), {whole.text.substr(start, bar - start), col}};
    Args bit(p, part);
    bit.usage(a.usage());
    mask |= bit.enum_arg(kClearBit);
    start = bar + 1;
  }
  c.e = {mask};
}

// BlendFunc SFACTOR DFACTOR (§4.1.8): the factors the reference models; equation FUNC_ADD.
void parse_blend_func(Parser&, Args& a, Call& c) {
  a.usage("BlendFunc SFACTOR DFACTOR   (ZERO, ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA)");
  c.e = {a.enum_arg(kBlendFactor), a.enum_arg(kBlendFactor)};
}

constexpr CommandDef kCommands[] = {
    {"Enable", Op::Enable, false, parse_enable},
    {"Disable", Op::Disable, false, parse_enable},
    {"Light", Op::Light, false, parse_light},
    {"LightModel", Op::LightModel, false, parse_light_model},
    {"Material", Op::Material, true, parse_material},
    {"ColorMaterial", Op::ColorMaterial, false, parse_color_material},
    {"FrontFace", Op::FrontFace, false, parse_front_face},
    {"CullFace", Op::CullFace, false, parse_cull_face},
    {"ShadeModel", Op::ShadeModel, false, parse_shade_model},
    {"Normal", Op::Normal, true, parse_normal},
    {"Color", Op::Color, true, parse_color},
    {"SecondaryColor", Op::SecondaryColor, true, parse_secondary},
    {"Vertex", Op::Vertex, true, parse_vertex},
    {"Begin", Op::Begin, false, parse_begin},
    {"End", Op::End, true, parse_end},
    {"MatrixMode", Op::MatrixMode, false, parse_matrix_mode},
    {"LoadIdentity", Op::LoadIdentity, false, parse_no_args},
    {"LoadMatrix", Op::LoadMatrix, false, parse_matrix16},
    {"MultMatrix", Op::MultMatrix, false, parse_matrix16},
    {"Translate", Op::Translate, false, parse_xyz},
    {"Rotate", Op::Rotate, false, parse_rotate},
    {"Scale", Op::Scale, false, parse_xyz},
    {"Ortho", Op::Ortho, false, parse_ortho},
    {"Frustum", Op::Frustum, false, parse_ortho},
    {"LookAt", Op::LookAt, false, parse_look_at},
    {"PushMatrix", Op::PushMatrix, false, parse_push},
    {"PopMatrix", Op::PopMatrix, false, parse_pop},
    {"Viewport", Op::Viewport, false, parse_rect},
    {"Scissor", Op::Scissor, false, parse_rect},
    {"DepthRange", Op::DepthRange, false, parse_depth_range},
    {"ClipPlane", Op::ClipPlane, false, parse_clip_plane},
    {"PointSize", Op::PointSize, false, parse_size},
    {"LineWidth", Op::LineWidth, false, parse_size},
    {"ClearColor", Op::ClearColor, false, parse_clear_color},
    {"Clear", Op::Clear, false, parse_clear},
    {"BlendFunc", Op::BlendFunc, false, parse_blend_func},
};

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

void Parser::unknown_command(const Line& L) const {
  const Token& t = L.tokens[0];
  for (const CommandDef& d : kCommands)
    if (upper(d.name) == upper(t.text))
      fail(L.number, t, "unknown command `" + t.text + "`",
           "commands are case-sensitive: write `" + std::string(d.name) + "`");
  const std::string plain = strip_c_spelling(t.text);
  if (plain != t.text && find_command(plain))
    fail(L.number, t, "unknown command `" + t.text + "`",
         "write `" + plain + "`: commands drop the gl prefix and the type suffix");
  const auto names = command_names();
  const std::string near = nearest_name(t.text, names);
  fail(L.number, t, "unknown command `" + t.text + "`",
       near.empty() ? "known commands: " + join(names) : "did you mean `" + near + "`?");
}

void Parser::command(const Line& L) {
  const Token& t = L.tokens[0];
  const CommandDef* def = find_command(t.text);
  if (!def) unknown_command(L);
  // §2.6.3: only per-vertex commands (and Material) may come between Begin and End.
  if (openBegin && !def->insideBegin)
    fail(L.number, t, "`" + t.text + "` is not allowed between Begin and End",
         "only Normal, Color, SecondaryColor, Vertex and Material may come between the `Begin` at line " +
             std::to_string(beginLine) + " and its `End`; move it before the `Begin`");
  Call c;
  c.op = def->op;
  c.line = L.number;
  c.column = t.col;
  Args a(*this, L);
  def->parse(*this, a, c);
  a.done();
  s_.calls.push_back(std::move(c));
}

void Parser::finish() {
  if (openBegin)
    fail(beginLine, *openBegin, "`Begin` without `End`: the file ends inside Begin/End",
         "add `End` after the last vertex of this primitive");
  if (!sawExpect_) {
    if (robust_) s_.expect.noCrash = true;
    else s_.expect.vertices = s_.expect.coverage = s_.expect.color = true;
  }
}

// ----- directives -----

constexpr std::string_view kDirectiveNames[] = {"@title", "@tags", "@size", "@expect", "@tolerance",
                                                "@requires", "@robustness", "@mesh"};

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
  const std::string near = nearest_name(d, kDirectiveNames);
  fail(L.number, L.tokens[0], "unknown directive `" + d + "`",
       near.empty() ? "directives: " + join(kDirectiveNames) : "did you mean `" + near + "`?");
}

int Parser::directive_int(const Line& L, const Token& t, const std::string& what) const {
  if (t.text.empty() || t.text.find_first_not_of("0123456789") != std::string::npos || t.text.size() > 9)
    fail(L.number, t, "`" + t.text + "` is not a whole number", what);
  return std::stoi(t.text);
}

float Parser::directive_number(const Line& L, int col, std::string_view text) const {
  return parse_number(L.number, col, text);
}

void Parser::dir_title(const Line& L) {
  if (titleLine_) fail(L.number, L.tokens[0], "second `@title`", "the title is set at line " + std::to_string(titleLine_));
  const std::string title = trim(std::string_view(L.body).substr(static_cast<std::size_t>(L.tokens[0].end() - 1)));
  if (title.empty()) fail(L.number, L.tokens[0].end(), "`@title` without text", "@title", "write `@title what the case shows`");
  s_.title = title;
  titleLine_ = L.number;
}

void Parser::dir_tags(const Line& L) {
  if (L.tokens.size() < 2) fail(L.number, L.tokens[0].end(), "`@tags` without tags", "@tags", "write `@tags lighting spot`");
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

constexpr std::string_view kExpectNames[] = {"vertices", "coverage", "color", "image", "defined"};

void Parser::dir_expect(const Line& L) {
  if (L.tokens.size() < 2)
    fail(L.number, L.tokens[0].end(), "`@expect` without a layer", "@expect", "expected one of: " + join(kExpectNames));
  sawExpect_ = true;
  for (std::size_t i = 1; i < L.tokens.size(); ++i) {
    const Token& t = L.tokens[i];
    if (t.text == "vertices") s_.expect.vertices = true;
    else if (t.text == "coverage") s_.expect.coverage = true;
    else if (t.text == "color") s_.expect.color = true;
    else if (t.text == "defined") s_.expect.noCrash = true;
    else if (t.text == "image") return dir_expect_image(L, i + 1);
    else {
      const std::string near = nearest_name(t.text, kExpectNames);
      fail(L.number, t, "unknown expectation `" + t.text + "`",
           (near.empty() ? "" : "did you mean `" + near + "`? ") + "expected one of: " + join(kExpectNames));
    }
  }
}

// image fuzzy maxDifference=a-b totalPixels=c-d (WPT reftest fuzzy syntax; N alone means N-N).
void Parser::dir_expect_image(const Line& L, std::size_t i) {
  const std::string usage = "expected: @expect image fuzzy maxDifference=a-b totalPixels=c-d";
  if (s_.expect.image) fail(L.number, L.tokens[i - 1], "second `@expect image`", "one image budget per case");
  if (i >= L.tokens.size())
    fail(L.number, L.tokens[i - 1].end(), "`@expect image` without `fuzzy`", "image", usage);
  if (L.tokens[i].text != "fuzzy") fail(L.number, L.tokens[i], "expected `fuzzy`", usage);
  FuzzyBudget b;
  bool haveDiff = false, havePixels = false;
  for (++i; i < L.tokens.size(); ++i) {
    const Token& t = L.tokens[i];
    const std::size_t eq = t.text.find('=');
    const std::string key = t.text.substr(0, eq);
    if (eq == std::string::npos || (key != "maxDifference" && key != "totalPixels")) {
      const std::string_view keys[] = {"maxDifference", "totalPixels"};
      const std::string near = nearest_name(key, keys);
      fail(L.number, t, "unknown fuzzy budget `" + t.text + "`",
           (near.empty() ? "" : "did you mean `" + near + "=...`? ") + usage);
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
      if (s.empty() || s.find_first_not_of("0123456789.") != std::string::npos || classify_number(s) != NumKind::Decimal)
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
    fail(L.number, L.tokens.back().end(), std::string("fuzzy budget lacks `") + (haveDiff ? "totalPixels" : "maxDifference") + "`",
         L.tokens.back().text, usage);
  s_.expect.image = b;
}

constexpr std::string_view kToleranceNames[] = {"color", "position", "depth"};

void Parser::dir_tolerance(const Line& L) {
  const std::string usage = "expected: @tolerance color|position|depth VALUE reason text";
  if (L.tokens.size() < 2) fail(L.number, L.tokens[0].end(), "`@tolerance` without a name", "@tolerance", usage);
  const Token& name = L.tokens[1];
  if (std::find(std::begin(kToleranceNames), std::end(kToleranceNames), name.text) == std::end(kToleranceNames)) {
    const std::string near = nearest_name(name.text, kToleranceNames);
    fail(L.number, name, "unknown tolerance `" + name.text + "`",
         (near.empty() ? "" : "did you mean `" + near + "`? ") + usage);
  }
  if (tolNames_.count(name.text)) fail(L.number, name, "tolerance `" + name.text + "` set twice", "one override per name");
  if (L.tokens.size() < 3) fail(L.number, name.end(), "`@tolerance " + name.text + "` without a value", "@tolerance", usage);
  const Token& val = L.tokens[2];
  const NumKind kind = classify_number(val.text);
  if (kind == NumKind::Special) fail(L.number, val, "a tolerance must be finite", usage);
  const float v = directive_number(L, val.col, val.text);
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
      if (!is_version(ver.text)) fail(L.number, ver, "`" + ver.text + "` is not a GL version", "write MAJOR.MINOR, e.g. 2.1");
      s_.requires_.push_back("GL " + ver.text);
    } else if (is_extension(t.text)) {
      s_.requires_.push_back(t.text);
    } else {
      fail(L.number, t, "`" + t.text + "` is neither `GL X.Y` nor an extension name", usage);
    }
  }
}

void Parser::dir_robustness(const Line& L) {
  if (robustLine_) fail(L.number, L.tokens[0], "second `@robustness`", "set at line " + std::to_string(robustLine_));
  if (L.tokens.size() > 1) fail(L.number, L.tokens[1], "`@robustness` takes no arguments", "write `@robustness` alone");
  robustLine_ = L.number;
  s_.expect.noCrash = true;
}

// ----- @mesh -----

struct MeshKey {
  std::string_view key;
  unsigned kinds;  // bit per MeshKind
};
constexpr unsigned kAll = 0xF, kSph = 1, kEll = 2, kTor = 4, kImp = 8;
constexpr MeshKey kMeshKeys[] = {
    {"normals", kAll}, {"mode", kAll}, {"slices", kSph | kEll | kTor}, {"stacks", kSph | kEll | kTor},
    {"grid", kImp}, {"surface", kImp}, {"radius", kSph | kImp}, {"a", kEll | kImp}, {"b", kEll | kImp},
    {"c", kEll | kImp}, {"R", kTor | kImp}, {"r", kTor | kImp}};
constexpr std::string_view kMeshKinds[] = {"sphere", "ellipsoid", "torus", "implicit"};

void Parser::dir_mesh(const Line& L) {
  const std::string usage =
      "expected: @mesh sphere|ellipsoid|torus|implicit key=value... (see docs/case-format.md)";
  if (openBegin)
    fail(L.number, L.tokens[0], "`@mesh` between Begin and End",
         "@mesh emits its own Begin/End; close the `Begin` at line " + std::to_string(beginLine) + " first");
  if (L.tokens.size() < 2) fail(L.number, L.tokens[0].end(), "`@mesh` without a kind", "@mesh", usage);
  const Token& kindTok = L.tokens[1];
  MeshSpec spec;
  int kindIndex = -1;
  for (int k = 0; k < 4; ++k)
    if (kMeshKinds[k] == kindTok.text) kindIndex = k;
  if (kindIndex < 0) {
    const std::string near = nearest_name(kindTok.text, kMeshKinds);
    fail(L.number, kindTok, "unknown mesh kind `" + kindTok.text + "`",
         (near.empty() ? "" : "did you mean `" + near + "`? ") + usage);
  }
  spec.kind = static_cast<MeshKind>(kindIndex);
  if (spec.kind == MeshKind::Torus) spec.stacks = 8;
  std::set<std::string> seen;
  std::map<std::string, const Token*> given;
  for (std::size_t i = 2; i < L.tokens.size(); ++i) {
    const Token& t = L.tokens[i];
    const std::size_t eq = t.text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.text.size())
      fail(L.number, t, "expected key=value, found `" + t.text + "`", usage);
    const std::string key = t.text.substr(0, eq), val = t.text.substr(eq + 1);
    const int col = t.col + static_cast<int>(eq) + 1;
    const MeshKey* mk = nullptr;
    std::vector<std::string_view> allowed;
    for (const MeshKey& k : kMeshKeys) {
      if (k.kinds & (1u << kindIndex)) allowed.push_back(k.key);
      if (k.key == key && (k.kinds & (1u << kindIndex))) mk = &k;
    }
    if (!mk) {
      std::string near;
      for (std::string_view a : allowed) if (upper(a) == upper(key)) near = std::string(a);
      if (near.empty()) near = nearest_name(key, allowed);
      fail(L.number, t, "`" + key + "` is not a key of @mesh " + kindTok.text,
           (near.empty() ? "" : "did you mean `" + near + "`? ") + "keys: " + join(allowed));
    }
    if (!seen.insert(key).second) fail(L.number, t, "`" + key + "` given twice", usage);
    given[key] = &t;
    auto integer = [&](int lo, int hi) {
      if (val.find_first_not_of("0123456789") != std::string::npos || val.size() > 6 ||
          std::stoi(val) < lo || std::stoi(val) > hi)
        fail(L.number, col, key + " must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
             val, usage);
      return std::stoi(val);
    };
    auto positive = [&]() {
      const NumKind nk = classify_number(val);
      if (nk == NumKind::Special) fail(L.number, col, key + " must be finite", val, usage);
      const float f = parse_number(L.number, col, val);
      if (!(f > 0)) fail(L.number, col, key + " must be positive", val, usage);
      return static_cast<double>(f);
    };
    auto choice = [&](std::span<const std::string_view> names) {
      for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == val || (key == "mode" && strip_gl_prefix(val) == names[k])) return static_cast<int>(k);
      const std::string near = nearest_name(val, names);
      fail(L.number, col, "`" + val + "` is not a value of " + key, val,
           (near.empty() ? "" : "did you mean `" + near + "`? ") + "expected one of: " + join(names));
    };
    static constexpr std::string_view normalsNames[] = {"face", "average", "gradient"};
    static constexpr std::string_view modeNames[] = {"TRIANGLES"};
    static constexpr std::string_view surfaceNames[] = {"sphere", "ellipsoid", "torus"};
    if (key == "normals") spec.normals = static_cast<MeshNormals>(choice(normalsNames));
    else if (key == "mode") choice(modeNames);
    else if (key == "surface") spec.surface = static_cast<MeshKind>(choice(surfaceNames));
    else if (key == "slices") spec.slices = integer(3, 1024);
    else if (key == "stacks") spec.stacks = integer(spec.kind == MeshKind::Torus ? 3 : 2, 1024);
    else if (key == "grid") spec.grid = integer(2, 128);
    else if (key == "radius") spec.radius = positive();
    else if (key == "a") spec.a = positive();
    else if (key == "b") spec.b = positive();
    else if (key == "c") spec.c = positive();
    else if (key == "R") spec.R = positive();
    else spec.r = positive();
  }
  if (spec.kind == MeshKind::Implicit) {  // keys of a different surface are a mistake, not a no-op
    const MeshKind surf = spec.surface;
    for (const auto& [key, tok] : given) {
      const bool ok = (key != "radius" || surf == MeshKind::Sphere) &&
                      ((key != "a" && key != "b" && key != "c") || surf == MeshKind::Ellipsoid) &&
                      ((key != "R" && key != "r") || surf == MeshKind::Torus);
      if (!ok)
        fail(L.number, *tok, "`" + key + "` does not apply to surface=" + std::string(kMeshKinds[int(surf)]),
             "sphere takes radius=, ellipsoid a= b= c=, torus R= r=");
    }
  }
  const bool torus = spec.kind == MeshKind::Torus || (spec.kind == MeshKind::Implicit && spec.surface == MeshKind::Torus);
  if (torus && !(spec.r < spec.R)) {
    const Token* at = given.count("r") ? given["r"] : given.count("R") ? given["R"] : &kindTok;
    fail(L.number, *at, "the tube radius r must be smaller than the ring radius R",
         "r >= R makes a self-intersecting spindle torus");
  }
  check_mesh_size(L, spec, given);
  std::vector<Call> generated = mesh_calls(spec, L.number, L.tokens[0].col);
  if (spec.kind == MeshKind::Implicit && static_cast<long>(generated.size() - 2) / 6 > limits_.maxMeshTriangles)
    fail(L.number, L.tokens[0], "@mesh implicit made " + std::to_string((generated.size() - 2) / 6) +
                                    " triangles; at most " + std::to_string(limits_.maxMeshTriangles),
         "lower grid=");
  // A range insert grows the vector once (geometrically), not call by call.
  s_.calls.insert(s_.calls.end(), std::make_move_iterator(generated.begin()), std::make_move_iterator(generated.end()));
}

// Parametric meshes are counted before any work: sphere/ellipsoid 2*slices*(stacks-1) triangles
// (two fans of slices at the poles, 2*slices per inner band), torus 2*slices*stacks.
void Parser::check_mesh_size(const Line& L, const MeshSpec& spec, const std::map<std::string, const Token*>& given) const {
  auto at = [&](const char* key) { return given.count(key) ? *given.at(key) : L.tokens[1]; };
  if (spec.kind == MeshKind::Implicit) {
    const long cells = static_cast<long>(spec.grid) * spec.grid * spec.grid;
    if (cells > limits_.maxImplicitCells)
      fail(L.number, at("grid"), "@mesh implicit grid=" + std::to_string(spec.grid) + " has " + std::to_string(cells) +
                                     " cells; at most " + std::to_string(limits_.maxImplicitCells),
           "lower grid=");
    return;
  }
  const long triangles = spec.kind == MeshKind::Torus ? 2L * spec.slices * spec.stacks
                                                      : 2L * spec.slices * (spec.stacks - 1);
  if (triangles > limits_.maxMeshTriangles)
    fail(L.number, at(given.count("slices") ? "slices" : "stacks"),
         "@mesh makes " + std::to_string(triangles) + " triangles; at most " + std::to_string(limits_.maxMeshTriangles),
         "lower slices= or stacks=");
}

bool has_robustness_line(const std::vector<std::string_view>& lines, const std::string& file) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      const Line L = split_line(lines[i], static_cast<int>(i) + 1, file);
      if (!L.tokens.empty() && L.tokens[0].text == "@robustness") return true;
    } catch (const UserError&) {  // reported in order by the real pass
    }
  }
  return false;
}

}  // namespace

Scene parse_case_text(const std::string& text, const std::string& file, const ParseLimits& limits) {
  Scene s;
  s.file = file;
  s.name = scene_name_for(file);
  s.text = text;
  s.expectFail = file.ends_with(".expect_fail.case");
  const std::vector<std::string_view> lines = physical_lines(text);
  Parser p(s, has_robustness_line(lines, file), limits);
  for (std::size_t i = 0; i < lines.size(); ++i) p.parse_line(split_line(lines[i], static_cast<int>(i) + 1, file));
  p.finish();
  return s;
}

Scene parse_case_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw UserError({path, 0, 0}, std::filesystem::exists(path, ec) ? "not a regular file" : "no such case file", {},
                    "give the path of a .case file, relative to where ffconform runs");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError({path, 0, 0}, "cannot open case file: "s + std::strerror(errno), {}, "check the file's permissions");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UserError({path, 0, 0}, "cannot read case file", {}, "check the file's permissions");
  return parse_case_text(text.str(), path);
}

std::string scene_name_for(const std::string& path) {
  const std::filesystem::path p(path);
  std::vector<std::string> parts;
  for (const auto& c : p) parts.push_back(c.string());
  std::string name;
  std::size_t from = parts.size();
  for (std::size_t i = 0; i + 1 < parts.size(); ++i)
    if (parts[i] == "cases") from = i + 1;
  if (from == parts.size()) from = parts.size() >= 2 ? parts.size() - 2 : 0;
  for (std::size_t i = from; i < parts.size(); ++i) {
    if (parts[i].empty() || parts[i] == "/") continue;
    name += (name.empty() ? "" : "/") + parts[i];
  }
  if (name.ends_with(".case")) name.resize(name.size() - 5);
  return name;
}

}  // namespace ff
