// GL enum names <-> values over ref/glenum.h, and nearest-name suggestions for error hints.
// Names are stored without the GL_ prefix ("LIGHT0"); lookups accept either spelling.
#pragma once
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/base/suggest.h"  // nearest_name: the one "did you mean" rule
#include "ref/glenum.h"

namespace ff {

struct EnumName {
  std::string_view name;  // canonical spelling, no GL_ prefix
  gl::Enum value;
  gl::arg::Kinds kinds;  // the arguments it may fill (ref/glenum.h)
};

// Every enum the suite knows, in the order of ref/glenum.h's FF_GL_ENUMS. Values are not unique (POINTS == NO_ERROR ==
// 0, LIGHT0 == COLOR_BUFFER_BIT == 0x4000): a value's name depends on the argument it fills.
std::span<const EnumName> all_enum_names();

// The names that may fill an argument of this kind, in list order (for the parser and its hints).
std::vector<std::string_view> enum_names_of(gl::arg::Kinds kind);

// "GL_LIGHT0" or "LIGHT0" -> LIGHT0's value; exact (case-sensitive) match only.
std::optional<gl::Enum> enum_value(std::string_view name);

// The first name in table order with this value, or "0x%04X" when none has it.
std::string enum_name(gl::Enum value);

// "GL_LIGHT0" -> "LIGHT0"; other text unchanged.
std::string_view strip_gl_prefix(std::string_view name);

}  // namespace ff
