// Outputs <-> bytes, for the pipe between a GL worker child and the parent.
// Format (version 2, little-endian): "FFOUT\0" magic, u32 version, u64 body length, body, u64 FNV-1a
// of the body. Body: primitives, image, coverage, writers, glErrors, info, each count-prefixed. Doubles and
// floats travel as their bit patterns, so values round-trip exactly (NaN payloads included).
#pragma once
#include <string>

#include "ref/outputs.h"

namespace ff {

inline constexpr unsigned kSerializeVersion = 2;   // 2: the writers map; coverage 2 = Near, 3 = Must

std::string serialize(const Outputs& out);

// Parses bytes produced by serialize(). Never crashes and never over-allocates on garbage: every
// count is checked against the bytes that remain. On failure returns false, leaves `out` unspecified
// and says what was wrong in `err` (e.g. "truncated: body needs 812 bytes, 400 left").
bool deserialize(const std::string& bytes, Outputs& out, std::string& err);

}  // namespace ff
