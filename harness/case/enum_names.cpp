#include "harness/case/enum_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

namespace ff {
namespace {

using namespace gl;

constexpr EnumName kNames[] = {
#define FF_ENUM_NAME(name, value, kinds) {#name, value, kinds},
#define FF_ENUM_NAME_Y(ident, name, value, kinds) {#name, value, kinds},
    FF_GL_ENUMS(FF_ENUM_NAME, FF_ENUM_NAME_Y)
#undef FF_ENUM_NAME
#undef FF_ENUM_NAME_Y
};

}  // namespace

std::span<const EnumName> all_enum_names() { return kNames; }

std::vector<std::string_view> enum_names_of(gl::arg::Kinds kind) {
  std::vector<std::string_view> v;
  for (const EnumName& n : kNames)
    if (n.kinds & kind) v.push_back(n.name);
  return v;
}

std::string_view strip_gl_prefix(std::string_view name) { return name.starts_with("GL_") ? name.substr(3) : name; }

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

}  // namespace ff
