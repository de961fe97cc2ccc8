#include "harness/case/enum_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

namespace ff {
namespace {

using namespace gl;

constexpr EnumName kNames[] = {
    {"POINTS", POINTS}, {"LINES", LINES}, {"LINE_LOOP", LINE_LOOP}, {"LINE_STRIP", LINE_STRIP},
    {"TRIANGLES", TRIANGLES}, {"TRIANGLE_STRIP", TRIANGLE_STRIP}, {"TRIANGLE_FAN", TRIANGLE_FAN},
    {"QUADS", QUADS}, {"QUAD_STRIP", QUAD_STRIP}, {"POLYGON", POLYGON},
    {"FRONT", FRONT}, {"BACK", BACK}, {"FRONT_AND_BACK", FRONT_AND_BACK}, {"CW", CW}, {"CCW", CCW},
    {"POINT_SMOOTH", POINT_SMOOTH}, {"LINE_SMOOTH", LINE_SMOOTH}, {"LINE_STIPPLE", LINE_STIPPLE},
    {"POLYGON_SMOOTH", POLYGON_SMOOTH}, {"CULL_FACE", CULL_FACE}, {"LIGHTING", LIGHTING},
    {"COLOR_MATERIAL", COLOR_MATERIAL}, {"DEPTH_TEST", DEPTH_TEST}, {"NORMALIZE", NORMALIZE},
    {"DITHER", DITHER}, {"BLEND", BLEND}, {"SCISSOR_TEST", SCISSOR_TEST},
    {"RESCALE_NORMAL", RESCALE_NORMAL}, {"MULTISAMPLE", MULTISAMPLE}, {"COLOR_SUM", COLOR_SUM},
    {"CLIP_PLANE0", CLIP_PLANE0}, {"CLIP_PLANE1", CLIP_PLANE0 + 1}, {"CLIP_PLANE2", CLIP_PLANE0 + 2},
    {"CLIP_PLANE3", CLIP_PLANE0 + 3}, {"CLIP_PLANE4", CLIP_PLANE0 + 4}, {"CLIP_PLANE5", CLIP_PLANE0 + 5},
    {"LIGHT0", LIGHT0}, {"LIGHT1", LIGHT0 + 1}, {"LIGHT2", LIGHT0 + 2}, {"LIGHT3", LIGHT0 + 3},
    {"LIGHT4", LIGHT0 + 4}, {"LIGHT5", LIGHT0 + 5}, {"LIGHT6", LIGHT0 + 6}, {"LIGHT7", LIGHT0 + 7},
    {"LIGHT_MODEL_LOCAL_VIEWER", LIGHT_MODEL_LOCAL_VIEWER}, {"LIGHT_MODEL_TWO_SIDE", LIGHT_MODEL_TWO_SIDE},
    {"LIGHT_MODEL_AMBIENT", LIGHT_MODEL_AMBIENT}, {"LIGHT_MODEL_COLOR_CONTROL", LIGHT_MODEL_COLOR_CONTROL},
    {"SINGLE_COLOR", SINGLE_COLOR}, {"SEPARATE_SPECULAR_COLOR", SEPARATE_SPECULAR_COLOR},
    {"AMBIENT", AMBIENT}, {"DIFFUSE", DIFFUSE}, {"SPECULAR", SPECULAR}, {"POSITION", POSITION},
    {"SPOT_DIRECTION", SPOT_DIRECTION}, {"SPOT_EXPONENT", SPOT_EXPONENT}, {"SPOT_CUTOFF", SPOT_CUTOFF},
    {"CONSTANT_ATTENUATION", CONSTANT_ATTENUATION}, {"LINEAR_ATTENUATION", LINEAR_ATTENUATION},
    {"QUADRATIC_ATTENUATION", QUADRATIC_ATTENUATION}, {"EMISSION", EMISSION}, {"SHININESS", SHININESS},
    {"AMBIENT_AND_DIFFUSE", AMBIENT_AND_DIFFUSE},
    {"MODELVIEW", MODELVIEW}, {"PROJECTION", PROJECTION}, {"TEXTURE", TEXTURE},
    {"FLAT", FLAT}, {"SMOOTH", SMOOTH},
    {"NO_ERROR", NO_ERROR}, {"INVALID_ENUM", INVALID_ENUM}, {"INVALID_VALUE", INVALID_VALUE},
    {"INVALID_OPERATION", INVALID_OPERATION}, {"STACK_OVERFLOW", STACK_OVERFLOW},
    {"STACK_UNDERFLOW", STACK_UNDERFLOW},
    {"RENDER", RENDER}, {"FEEDBACK", FEEDBACK}, {"4D_COLOR_TEXTURE", FB_4D_COLOR_TEXTURE},
    {"PASS_THROUGH_TOKEN", PASS_THROUGH_TOKEN}, {"POINT_TOKEN", POINT_TOKEN}, {"LINE_TOKEN", LINE_TOKEN},
    {"POLYGON_TOKEN", POLYGON_TOKEN}, {"BITMAP_TOKEN", BITMAP_TOKEN}, {"DRAW_PIXEL_TOKEN", DRAW_PIXEL_TOKEN},
    {"COPY_PIXEL_TOKEN", COPY_PIXEL_TOKEN}, {"LINE_RESET_TOKEN", LINE_RESET_TOKEN},
    {"DEPTH_BUFFER_BIT", DEPTH_BUFFER_BIT}, {"COLOR_BUFFER_BIT", COLOR_BUFFER_BIT},
    {"ZERO", ZERO}, {"ONE", ONE}, {"SRC_ALPHA", SRC_ALPHA}, {"ONE_MINUS_SRC_ALPHA", ONE_MINUS_SRC_ALPHA},
    {"FUNC_ADD", FUNC_ADD},
    {"SUBPIXEL_BITS", SUBPIXEL_BITS}, {"MAX_LIGHTS", MAX_LIGHTS}, {"CLAMP_VERTEX_COLOR", CLAMP_VERTEX_COLOR},
};

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

}  // namespace

std::span<const EnumName> all_enum_names() { return kNames; }

std::string_view strip_gl_prefix(std::string_view name) {
  return name.starts_with("GL_") ? name.substr(3) : name;
}

std::optional<gl::Enum> enum_value(std::string_view name) {
  name = strip_gl_prefix(name);
  for (const EnumName& n : kNames)
    if (n.name == name) return n.value;
  return std::nullopt;
}

std::string enum_name(gl::Enum value) {
  for (const EnumName& n : kNames)
    if (n.value == value) return std::string(n.name);
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(value));
  return buf;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];  // row[i-1][j-1]
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest_name(std::string_view word, std::span<const std::string_view> candidates) {
  const std::string w = upper(word);
  const std::size_t limit = std::max<std::size_t>(2, w.size() / 2);
  std::string best;
  std::size_t bestDist = limit + 1;
  for (std::string_view c : candidates) {
    std::size_t d;
    if (w.size() >= 3 && c.size() >= w.size() && upper(c.substr(0, w.size())) == w) {
      d = c.size() == w.size() ? 0 : 1;   // an abbreviation counts as 1 edit (the word itself as 0)
    } else {
      // The distance is at least the difference in length: a candidate that cannot beat the best
      // so far is skipped without the O(|w|·|c|) table (hints are built for every bad token).
      const std::size_t lengthGap = c.size() > w.size() ? c.size() - w.size() : w.size() - c.size();
      if (lengthGap >= bestDist) continue;
      d = edit_distance(w, upper(c));
    }
    if (d < bestDist) bestDist = d, best = std::string(c);
  }
  return best;
}

}  // namespace ff
