// What the case format refuses because the reference does not model it: real GL names (enums and
// commands) that a case might reach for, each with the GL 2.1 section where its rules live. The
// parser answers them with "not modelled by the reference (§...)" instead of a "did you mean", so a
// case never sets state that the reference would silently ignore. docs/case-format.md lists them.
#pragma once
#include <optional>
#include <string_view>

// X(NAME, WHERE): NAME as a case file would spell it; WHERE: the section and what it governs.
#define FF_REFUSED_ENUMS(X)                        \
  X(POINT_SMOOTH, "§3.3.2 antialiased points")     \
  X(LINE_SMOOTH, "§3.4.2 antialiased lines")       \
  X(POLYGON_SMOOTH, "§3.5.6 antialiased polygons") \
  X(MULTISAMPLE, "§3.2.1 multisampling")           \
  X(DITHER, "§4.1.9 dithering")                    \
  X(POLYGON_STIPPLE, "§3.5.5 polygon stipple")     \
  X(POLYGON_OFFSET_FILL, "§3.5.5 polygon offset")  \
  X(ALPHA_TEST, "§4.1.4 the alpha test")           \
  X(STENCIL_TEST, "§4.1.5 the stencil test")       \
  X(FOG, "§3.10 fog")                              \
  X(TEXTURE_1D, "§3.8 texturing")                  \
  X(TEXTURE_2D, "§3.8 texturing")                  \
  X(COLOR_LOGIC_OP, "§4.1.10 logical operation")   \
  X(AUTO_NORMAL, "§5.1 evaluators")                \
  X(VERTEX_PROGRAM_POINT_SIZE, "§2.15 vertex shaders")

#define FF_REFUSED_COMMANDS(X)                                   \
  X(TexCoord, "§3.8 texturing")                                  \
  X(MultiTexCoord, "§3.8 texturing")                             \
  X(Fog, "§3.10 fog")                                            \
  X(FogCoord, "§3.10 fog")                                       \
  X(Index, "§2.7 colour index mode")                             \
  X(Rect, "§2.10 rectangles")                                    \
  X(Bitmap, "§3.7 bitmaps")                                      \
  X(DrawPixels, "§3.6 pixel rectangles")                         \
  X(PolygonOffset, "§3.5.5 polygon offset")                      \
  X(PolygonStipple, "§3.5.5 polygon stipple")                    \
  X(AlphaFunc, "§4.1.4 the alpha test")                          \
  X(StencilFunc, "§4.1.5 the stencil test")                      \
  X(LogicOp, "§4.1.10 logical operation")                        \
  X(ColorMask, "§4.2.2 buffer masks")                            \
  X(BlendEquation, "§4.1.8 blend equations other than FUNC_ADD") \
  X(BlendColor, "§4.1.8 constant blend colour")                  \
  X(Hint, "§5.6 hints")                                          \
  X(TexImage2D, "§3.8 texturing")                                \
  X(EvalCoord, "§5.1 evaluators")                                \
  X(VertexAttrib, "§2.7 generic vertex attributes")              \
  X(UseProgram, "§2.15 shaders")

namespace ff {

// The section and subject for a refused name, or nothing when the name is not refused.
inline std::optional<std::string_view> refused_enum(std::string_view name) {
#define FF_REFUSED_CASE(n, where) \
  if (name == #n) return std::string_view(where);
  FF_REFUSED_ENUMS(FF_REFUSED_CASE)
#undef FF_REFUSED_CASE
  return std::nullopt;
}
inline std::optional<std::string_view> refused_command(std::string_view name) {
#define FF_REFUSED_CASE(n, where) \
  if (name == #n) return std::string_view(where);
  FF_REFUSED_COMMANDS(FF_REFUSED_CASE)
#undef FF_REFUSED_CASE
  return std::nullopt;
}

}  // namespace ff
