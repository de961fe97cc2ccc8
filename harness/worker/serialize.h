// Outputs <-> bytes, for the pipe between a GL worker child and the parent.
// Format (little-endian, kSerializeVersion): "FFOUT\0" magic, u32 version, u64 body length, body, u64 FNV-1a
// of the body. Body: primitives, image, coverage, writers, raster positions, feedback type and buffer, glErrors,
// info, each count-prefixed. Doubles and
// floats travel as their bit patterns, so values round-trip exactly (NaN payloads included).
#pragma once
#include <string>

#include "harness/case/scene.h"
#include "ref/error_model.h"
#include "ref/outputs.h"
#include "ref/precision_bound.h"

namespace ff {

inline constexpr unsigned kSerializeVersion = 3;  // 3: raster positions and the typed feedback buffer

std::string serialize(const Outputs& out);

// Parses bytes produced by serialize(). Never crashes and never over-allocates on garbage: every
// count is checked against the bytes that remain. On failure returns false, leaves `out` unspecified
// and says what was wrong in `err` (e.g. "truncated: body needs 812 bytes, 400 left").
bool deserialize(const std::string& bytes, Outputs& out, std::string& err);

// A scene's name, file, size, feedback type and calls (what play() needs), for a long-lived worker's requests.
// Frame: "FFS2", u64 body length, body, u64 FNV-1a of the body. Same checks as deserialize().
std::string serialize_scene(const Scene& s);
bool deserialize_scene(const std::string& bytes, Scene& s, std::string& err);

// The reference's answer from its contained child: Outputs, error bounds and a one-line note
// (where it came from). Frame "FFR2" as above (bounds with clip w).
// The magnitudes (ref/precision_bound.h) travel too, for the loose bound.
std::string serialize_ref_answer(const Outputs& out, const ref::ErrorBounds& b, const ref::Magnitudes& m,
                                 const std::string& note);
bool deserialize_ref_answer(const std::string& bytes, Outputs& out, ref::ErrorBounds& b, ref::Magnitudes& m,
                            std::string& note, std::string& err);

}  // namespace ff
