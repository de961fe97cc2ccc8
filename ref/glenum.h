// GL enum values, as tabulated in the OpenGL 2.1 specification (Appendix / enumerant tables), and
// the argument kinds each enum may fill. ref/ must not include a GL header; the real-GL backend
// expands FF_GL_ENUMS into static_asserts against <GL/gl.h>, the case format into its name tables.
#pragma once
#include <cstdint>

namespace ff::gl {
using Enum = std::uint32_t;

// Which argument of which entry point an enum may fill (a bit each; one enum may fill several).
namespace arg {
using Kinds = std::uint64_t;
inline constexpr Kinds None = 0, Cap = 1ull << 0, Light = 1ull << 1, LightParam = 1ull << 2, LightModel = 1ull << 3,
                       ColorControl = 1ull << 4, Face = 1ull << 5, Material = 1ull << 6, ColorMaterial = 1ull << 7,
                       Orientation = 1ull << 8, Shade = 1ull << 9, BeginMode = 1ull << 10, MatrixMode = 1ull << 11,
                       ClipPlane = 1ull << 12, ClearBit = 1ull << 13, BlendFactor = 1ull << 14,
                       ClientArray = 1ull << 15, ArrayType = 1ull << 16, IndexType = 1ull << 17,
                       BufferTarget = 1ull << 18, BufferUsage = 1ull << 19, DepthFunc = 1ull << 20,
                       Provoking = 1ull << 21, ListMode = 1ull << 22, AttribBit = 1ull << 23,
                       ClientAttribBit = 1ull << 24, PointParam = 1ull << 25;
inline constexpr Kinds PolygonModeValue = 1ull << 26;  // PolygonMode's mode (§3.5.4)
}  // namespace arg

// The one list of the suite's enums: X(NAME, VALUE, KINDS) for GL_NAME; Y(IDENT, NAME, VALUE, KINDS)
// where GL's name is not a C++ identifier (GL_4D_COLOR_TEXTURE). Names appear in case files without
// the GL_ prefix; where values repeat (POINTS == NO_ERROR == ZERO, LIGHT0 == COLOR_BUFFER_BIT) the
// first entry names the value in reports. KINDS list order is the order of "expected one of" hints.
#define FF_GL_ENUMS(X, Y)                                                                                               \
  /* Begin modes (§2.6.1) */                                                                                           \
  X(POINTS, 0x0000, arg::BeginMode)                                                                                     \
  X(LINES, 0x0001, arg::BeginMode)                                                                                      \
  X(LINE_LOOP, 0x0002, arg::BeginMode)                                                                                  \
  X(LINE_STRIP, 0x0003, arg::BeginMode) X(TRIANGLES, 0x0004, arg::BeginMode) X(TRIANGLE_STRIP, 0x0005, arg::BeginMode)  \
      X(TRIANGLE_FAN, 0x0006, arg::BeginMode) X(QUADS, 0x0007, arg::BeginMode) X(QUAD_STRIP, 0x0008, arg::BeginMode)    \
          X(POLYGON, 0x0009, arg::BeginMode) /* Faces and orientation (§2.14.1, §3.5.1) */                            \
      X(FRONT, 0x0404, arg::Face) X(BACK, 0x0405, arg::Face) X(FRONT_AND_BACK, 0x0408, arg::Face) X(CW, 0x0900,         \
                                                                                                    arg::Orientation)   \
          X(CCW, 0x0901, arg::Orientation) /* Capabilities (glEnable) the reference models; see docs/case-format.md */  \
      X(LIGHTING, 0x0B50, arg::Cap) X(LIGHT0, 0x4000, arg::Cap | arg::Light) X(LIGHT1, 0x4001, arg::Cap | arg::Light)   \
          X(LIGHT2, 0x4002, arg::Cap | arg::Light) X(LIGHT3, 0x4003, arg::Cap | arg::Light) X(                          \
              LIGHT4, 0x4004, arg::Cap | arg::Light) X(LIGHT5, 0x4005, arg::Cap | arg::Light)                           \
              X(LIGHT6, 0x4006, arg::Cap | arg::Light) X(LIGHT7, 0x4007, arg::Cap | arg::Light) X(                      \
                  COLOR_MATERIAL, 0x0B57, arg::Cap) X(NORMALIZE, 0x0BA1, arg::Cap) X(RESCALE_NORMAL, 0x803A, arg::Cap)  \
                  X(CULL_FACE, 0x0B44, arg::Cap) X(CLIP_PLANE0, 0x3000, arg::Cap | arg::ClipPlane) X(                   \
                      CLIP_PLANE1, 0x3001, arg::Cap | arg::ClipPlane) X(CLIP_PLANE2, 0x3002,                            \
                                                                        arg::Cap | arg::ClipPlane)                      \
                      X(CLIP_PLANE3, 0x3003, arg::Cap | arg::ClipPlane) X(                                              \
                          CLIP_PLANE4, 0x3004,                                                                          \
                          arg::Cap | arg::ClipPlane) X(CLIP_PLANE5, 0x3005, arg::Cap | arg::ClipPlane)                  \
                          X(SCISSOR_TEST, 0x0C11, arg::Cap) X(BLEND, 0x0BE2, arg::Cap) X(                               \
                              COLOR_SUM, 0x8458,                                                                        \
                              arg::Cap) /* Pinned off by the harness and refused in cases (harness/case/refused.h) */   \
      X(DITHER, 0x0BD0, arg::None) X(LINE_SMOOTH, 0x0B20, arg::None) X(POINT_SMOOTH, 0x0B10, arg::None)                 \
          X(POLYGON_SMOOTH, 0x0B41, arg::None) X(MULTISAMPLE, 0x809D, arg::None) X(DEPTH_TEST, 0x0B71, arg::Cap) X(     \
              LINE_STIPPLE, 0x0B24, arg::Cap) /* Vertex arrays (§2.8): client arrays, component types, index types */  \
      X(POINT, 0x1B00, arg::PolygonModeValue) X(LINE, 0x1B01, arg::PolygonModeValue)                                    \
          X(FILL, 0x1B02, arg::PolygonModeValue) /* Polygon modes (§3.5.4) */                                          \
      X(FIRST_VERTEX_CONVENTION, 0x8E4D, arg::Provoking) X(LAST_VERTEX_CONVENTION, 0x8E4E, arg::Provoking)              \
          X(QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, 0x8E4C, arg::None) /* GL 3.2 §2.19 provoking vertex */           \
      X(VERTEX_ARRAY, 0x8074, arg::ClientArray) X(NORMAL_ARRAY, 0x8075, arg::ClientArray)                               \
          X(COLOR_ARRAY, 0x8076, arg::ClientArray) X(SECONDARY_COLOR_ARRAY, 0x845E, arg::ClientArray)                   \
              X(BYTE, 0x1400, arg::ArrayType) X(UNSIGNED_BYTE, 0x1401, arg::ArrayType | arg::IndexType)                 \
                  X(SHORT, 0x1402, arg::ArrayType) X(UNSIGNED_SHORT, 0x1403, arg::ArrayType | arg::IndexType)           \
                      X(INT, 0x1404, arg::ArrayType) X(UNSIGNED_INT, 0x1405, arg::ArrayType | arg::IndexType)           \
                          X(FLOAT, 0x1406, arg::ArrayType)                                                              \
                              X(DOUBLE, 0x140A, arg::ArrayType) /* Light model (§2.14.1, Table 2.11) */                \
      X(LIGHT_MODEL_LOCAL_VIEWER, 0x0B51, arg::LightModel) X(LIGHT_MODEL_TWO_SIDE, 0x0B52, arg::LightModel)             \
          X(LIGHT_MODEL_AMBIENT, 0x0B53, arg::LightModel) X(LIGHT_MODEL_COLOR_CONTROL, 0x81F8, arg::LightModel)         \
              X(SINGLE_COLOR, 0x81F9, arg::ColorControl) X(                                                             \
                  SEPARATE_SPECULAR_COLOR, 0x81FA, arg::ColorControl) /* Light and material parameters (Table 2.11) */  \
      X(AMBIENT, 0x1200, arg::LightParam | arg::Material | arg::ColorMaterial)                                          \
          X(DIFFUSE, 0x1201, arg::LightParam | arg::Material | arg::ColorMaterial)                                      \
              X(SPECULAR, 0x1202, arg::LightParam | arg::Material | arg::ColorMaterial)                                 \
                  X(POSITION, 0x1203, arg::LightParam) X(SPOT_DIRECTION, 0x1204, arg::LightParam)                       \
                      X(SPOT_EXPONENT, 0x1205, arg::LightParam) X(SPOT_CUTOFF, 0x1206, arg::LightParam)                 \
                          X(CONSTANT_ATTENUATION, 0x1207, arg::LightParam)                                              \
                              X(LINEAR_ATTENUATION, 0x1208, arg::LightParam)                                            \
                                  X(QUADRATIC_ATTENUATION, 0x1209, arg::LightParam)                                     \
                                      X(EMISSION, 0x1600, arg::Material | arg::ColorMaterial)                           \
                                          X(SHININESS, 0x1601, arg::Material)                                           \
                                              X(AMBIENT_AND_DIFFUSE, 0x1602,                                            \
                                                arg::Material | arg::ColorMaterial) /* Matrices and shading */          \
      X(MODELVIEW, 0x1700, arg::MatrixMode) X(PROJECTION, 0x1701, arg::MatrixMode) X(TEXTURE, 0x1702, arg::None)        \
          X(FLAT, 0x1D00, arg::Shade) X(SMOOTH, 0x1D01, arg::Shade) /* Errors (§2.5) */                                \
      X(NO_ERROR, 0, arg::None) X(INVALID_ENUM, 0x0500, arg::None) X(INVALID_VALUE, 0x0501, arg::None)                  \
          X(INVALID_OPERATION, 0x0502, arg::None) X(STACK_OVERFLOW, 0x0503, arg::None)                                  \
              X(STACK_UNDERFLOW, 0x0504, arg::None) /* Feedback (§5.3) */                                              \
      X(RENDER, 0x1C00, arg::None) X(FEEDBACK, 0x1C01, arg::None) Y(                                                    \
          FB_4D_COLOR_TEXTURE, 4D_COLOR_TEXTURE, 0x0604, arg::None) X(PASS_THROUGH_TOKEN, 0x0700, arg::None)            \
          Y(FB_2D, 2D, 0x0600, arg::None) Y(FB_3D, 3D, 0x0601, arg::None) Y(FB_3D_COLOR, 3D_COLOR, 0x0602, arg::None)   \
              Y(FB_3D_COLOR_TEXTURE, 3D_COLOR_TEXTURE, 0x0603, arg::None) /* the other feedback types (Table 5.2) */    \
      X(POINT_TOKEN, 0x0701, arg::None) X(LINE_TOKEN, 0x0702, arg::None) X(POLYGON_TOKEN, 0x0703, arg::None)            \
          X(BITMAP_TOKEN, 0x0704, arg::None) X(DRAW_PIXEL_TOKEN, 0x0705, arg::None)                                     \
              X(COPY_PIXEL_TOKEN, 0x0706, arg::None)                                                                    \
                  X(LINE_RESET_TOKEN, 0x0707, arg::None) /* Clear mask bits (§4.2.3): a bitfield, not an               \
                                                            enumerant (COLOR_BUFFER_BIT shares 0x4000) */               \
      X(DEPTH_BUFFER_BIT, 0x0100, arg::ClearBit | arg::AttribBit)                                                       \
          X(COLOR_BUFFER_BIT, 0x4000, arg::ClearBit | arg::AttribBit) /* Blending (§4.1.8): the modelled factors, and  \
                                                                         GL 2.1's one equation without ARB_imaging */   \
      X(ZERO, 0, arg::BlendFactor) X(ONE, 1, arg::BlendFactor) X(SRC_ALPHA, 0x0302, arg::BlendFactor)                   \
          X(ONE_MINUS_SRC_ALPHA, 0x0303, arg::BlendFactor) X(FUNC_ADD, 0x8006, arg::None) /* Queries */                 \
      X(SUBPIXEL_BITS, 0x0D50, arg::None) X(MAX_LIGHTS, 0x0D31, arg::None)                                              \
          X(CLAMP_VERTEX_COLOR, 0x891A, arg::None) /* Display lists (§5.4) */                                          \
      X(COMPILE, 0x1300, arg::ListMode)                                                                                 \
          X(COMPILE_AND_EXECUTE, 0x1301,                                                                                \
            arg::ListMode) /* Attribute groups (§6.1.14): the PushAttrib mask bits whose state the reference models */ \
      X(CURRENT_BIT, 0x00000001, arg::AttribBit) X(POINT_BIT, 0x00000002, arg::AttribBit)                               \
          X(LINE_BIT, 0x00000004, arg::AttribBit) X(POLYGON_BIT, 0x00000008, arg::AttribBit)                            \
              X(LIGHTING_BIT, 0x00000040, arg::AttribBit) X(FOG_BIT, 0x00000080, arg::AttribBit)                        \
                  X(VIEWPORT_BIT, 0x00000800, arg::AttribBit) X(TRANSFORM_BIT, 0x00001000, arg::AttribBit)              \
                      X(ENABLE_BIT, 0x00002000, arg::AttribBit) X(SCISSOR_BIT, 0x00080000, arg::AttribBit)              \
                          X(ALL_ATTRIB_BITS, 0xFFFFFFFF, arg::AttribBit) X(CLIENT_VERTEX_ARRAY_BIT, 0x00000002,         \
                                                                           arg::ClientAttribBit)                        \
                              X(CLIENT_ALL_ATTRIB_BITS, 0xFFFFFFFF, arg::ClientAttribBit) /* Buffer objects (§2.9) */  \
      X(ARRAY_BUFFER, 0x8892, arg::BufferTarget) X(ELEMENT_ARRAY_BUFFER, 0x8893, arg::BufferTarget)                     \
          X(STREAM_DRAW, 0x88E0, arg::BufferUsage) X(STATIC_DRAW, 0x88E4, arg::BufferUsage)                             \
              X(DYNAMIC_DRAW, 0x88E8, arg::BufferUsage) X(MAX_ATTRIB_STACK_DEPTH, 0x0D35, arg::None)                    \
                  X(MAX_CLIENT_ATTRIB_STACK_DEPTH, 0x0D3B, arg::None) /* Depth test (§4.1.6) */                        \
      X(NEVER, 0x0200, arg::DepthFunc) X(LESS, 0x0201, arg::DepthFunc) X(EQUAL, 0x0202, arg::DepthFunc)                 \
          X(LEQUAL, 0x0203, arg::DepthFunc) X(GREATER, 0x0204, arg::DepthFunc) X(NOTEQUAL, 0x0205, arg::DepthFunc)      \
              X(GEQUAL, 0x0206, arg::DepthFunc) X(ALWAYS, 0x0207, arg::DepthFunc) /* Point parameters (§3.3) */        \
      X(POINT_SIZE_MIN, 0x8126, arg::PointParam) X(POINT_SIZE_MAX, 0x8127, arg::PointParam)                             \
          X(POINT_FADE_THRESHOLD_SIZE, 0x8128, arg::PointParam) X(POINT_DISTANCE_ATTENUATION, 0x8129, arg::PointParam)

#define FF_GL_ENUM_CONST(name, value, kinds) inline constexpr Enum name = value;
#define FF_GL_ENUM_CONST_Y(ident, name, value, kinds) inline constexpr Enum ident = value;
FF_GL_ENUMS(FF_GL_ENUM_CONST, FF_GL_ENUM_CONST_Y)
#undef FF_GL_ENUM_CONST
#undef FF_GL_ENUM_CONST_Y

inline constexpr int kMaxClipPlanes = 6;  // CLIP_PLANE0 + i, i < 6
inline constexpr int kMaxLights = 8;      // LIGHT0 + i, i < 8

// Stack depths the reference models (§6.2, Table 6.x minimums).
inline constexpr int kModelviewStackDepth = 32, kProjectionStackDepth = 2;
inline constexpr int kAttribStackDepth = 16, kClientAttribStackDepth = 16;  // Table 6.47's minimums
inline constexpr int kMaxListNesting = 64;                                  // MAX_LIST_NESTING, Table 6.47
}  // namespace ff::gl
