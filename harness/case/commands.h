// The one list of the case format's commands (GL entry points without the gl prefix and type
// suffix): the Op enum, the parser's table and the argument layouts are all expanded from it.
//
// X(NAME, INSIDE_BEGIN, PARSE, REQUIRED, FULL, DEFAULTS...)
//   INSIDE_BEGIN  allowed between Begin and End (§2.6.3)
//   PARSE         the parser's function for its arguments (harness/case/commands.cpp)
//   REQUIRED      numeric values a call must carry; FULL: how many a complete call has
//   DEFAULTS      values for the slots REQUIRED..FULL-1 that a call may leave out (Vertex z = 0,
//                 w = 1; Color alpha = 1, §2.7), or the padding of a parameter vector to four
#pragma once
#include <cstdint>
#include <string_view>

#define FF_COMMANDS(X)                                      \
  X(Enable, false, parse_enable, 0, 0)                      \
  X(Disable, false, parse_enable, 0, 0)                     \
  X(Light, false, parse_light, 1, 4, 0, 0, 0)               \
  X(LightModel, false, parse_light_model, 0, 4, 0, 0, 0, 0) \
  X(Material, true, parse_material, 1, 4, 0, 0, 0)          \
  X(ColorMaterial, false, parse_color_material, 0, 0)       \
  X(FrontFace, false, parse_front_face, 0, 0)               \
  X(CullFace, false, parse_cull_face, 0, 0)                 \
  X(ShadeModel, false, parse_shade_model, 0, 0)             \
  X(Normal, true, parse_normal, 3, 3)                       \
  X(Color, true, parse_color, 3, 4, 1)                      \
  X(SecondaryColor, true, parse_secondary, 3, 3)            \
  X(Vertex, true, parse_vertex, 2, 4, 0, 1)                 \
  X(Begin, false, parse_begin, 0, 0)                        \
  X(End, true, parse_end, 0, 0)                             \
  X(MatrixMode, false, parse_matrix_mode, 0, 0)             \
  X(LoadIdentity, false, parse_no_args, 0, 0)               \
  X(LoadMatrix, false, parse_matrix16, 16, 16)              \
  X(MultMatrix, false, parse_matrix16, 16, 16)              \
  X(Translate, false, parse_xyz, 3, 3)                      \
  X(Rotate, false, parse_rotate, 4, 4)                      \
  X(Scale, false, parse_xyz, 3, 3)                          \
  X(Ortho, false, parse_ortho, 6, 6)                        \
  X(Frustum, false, parse_ortho, 6, 6)                      \
  X(LookAt, false, parse_look_at, 9, 9)                     \
  X(PushMatrix, false, parse_push, 0, 0)                    \
  X(PopMatrix, false, parse_pop, 0, 0)                      \
  X(Viewport, false, parse_rect, 4, 4)                      \
  X(Scissor, false, parse_rect, 4, 4)                       \
  X(DepthRange, false, parse_depth_range, 2, 2)             \
  X(ClipPlane, false, parse_clip_plane, 4, 4)               \
  X(PointSize, false, parse_size, 1, 1)                     \
  X(LineWidth, false, parse_size, 1, 1)                     \
  X(ClearColor, false, parse_clear_color, 4, 4)             \
  X(Clear, false, parse_clear, 0, 0)                        \
  X(BlendFunc, false, parse_blend_func, 0, 0)               \
  X(EnableClientState, false, parse_client_state, 0, 0)     \
  X(DisableClientState, false, parse_client_state, 0, 0)    \
  X(VertexPointer, false, parse_pointer, 3, 3)              \
  X(NormalPointer, false, parse_pointer, 3, 3)              \
  X(ColorPointer, false, parse_pointer, 3, 3)               \
  X(SecondaryColorPointer, false, parse_pointer, 3, 3)      \
  X(ArrayElement, true, parse_array_element, 1, 1)          \
  X(DrawArrays, false, parse_draw_arrays, 2, 2)             \
  X(DrawElements, false, parse_draw_elements, 2, 2)         \
  X(DrawRangeElements, false, parse_draw_elements, 4, 4)    \
  X(NewList, false, parse_new_list, 1, 1)                   \
  X(EndList, false, parse_end_list, 0, 0)                   \
  X(CallList, false, parse_call_list, 1, 1)                 \
  X(PushAttrib, false, parse_push_attrib, 0, 0)             \
  X(PopAttrib, false, parse_pop_attrib, 0, 0)               \
  X(PushClientAttrib, false, parse_push_attrib, 0, 0)       \
  X(PopClientAttrib, false, parse_pop_attrib, 0, 0)         \
  X(BindBuffer, false, parse_bind_buffer, 1, 1)             \
  X(BufferData, false, parse_buffer_data, 0, 0)             \
  X(DepthFunc, false, parse_depth_func, 0, 0)               \
  X(DepthMask, false, parse_depth_mask, 1, 1)               \
  X(ClearDepth, false, parse_clear_depth, 1, 1)             \
  X(PointParameter, false, parse_point_param, 1, 3, 0, 0)   \
  X(RasterPos, false, parse_raster_pos, 2, 4, 0, 1)         \
  X(ProvokingVertex, false, parse_provoking_vertex, 0, 0)   \
  X(PolygonMode, false, parse_polygon_mode, 0, 0)           \
  X(EdgeFlag, true, parse_edge_flag, 1, 1)                  \
  X(LineStipple, false, parse_line_stipple, 2, 2)

namespace ff {

#define FF_OP_ENUMERATOR(name, ...) name,
enum class Op : std::uint8_t { FF_COMMANDS(FF_OP_ENUMERATOR) };
#undef FF_OP_ENUMERATOR

struct Call;

// The command's spelling in a case file ("Vertex").
std::string_view command_name(Op op);

// Fills what a call may leave out, the one place that knows the defaults: numeric values up to the
// command's FULL count from DEFAULTS; Clear without a mask bit clears COLOR_BUFFER_BIT|DEPTH_BUFFER_BIT.
// Throws std::invalid_argument when a required value is missing (a hand-built call's mistake; the
// parser never emits one).
void complete_call(Call& c);

// Whether complete_call would change nothing.
bool is_complete(const Call& c);

}  // namespace ff
