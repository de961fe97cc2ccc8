// GL enum values, as tabulated in the OpenGL 2.1 specification (Appendix / enumerant tables).
// ref/ must not include a GL header; the real-GL backend static_asserts these against <GL/gl.h>.
#pragma once
#include <cstdint>

namespace ff::gl {
using Enum = std::uint32_t;

// Begin modes (§2.6.1)
inline constexpr Enum POINTS = 0x0000, LINES = 0x0001, LINE_LOOP = 0x0002, LINE_STRIP = 0x0003,
                      TRIANGLES = 0x0004, TRIANGLE_STRIP = 0x0005, TRIANGLE_FAN = 0x0006,
                      QUADS = 0x0007, QUAD_STRIP = 0x0008, POLYGON = 0x0009;
// Faces and orientation (§2.14.1, §3.5.1)
inline constexpr Enum FRONT = 0x0404, BACK = 0x0405, FRONT_AND_BACK = 0x0408, CW = 0x0900, CCW = 0x0901;
// Capabilities (glEnable)
inline constexpr Enum POINT_SMOOTH = 0x0B10, LINE_SMOOTH = 0x0B20, LINE_STIPPLE = 0x0B24,
                      POLYGON_SMOOTH = 0x0B41, CULL_FACE = 0x0B44, LIGHTING = 0x0B50,
                      COLOR_MATERIAL = 0x0B57, DEPTH_TEST = 0x0B71, NORMALIZE = 0x0BA1,
                      DITHER = 0x0BD0, BLEND = 0x0BE2, SCISSOR_TEST = 0x0C11,
                      RESCALE_NORMAL = 0x803A, MULTISAMPLE = 0x809D, COLOR_SUM = 0x8458;
inline constexpr Enum CLIP_PLANE0 = 0x3000;  // CLIP_PLANE0 + i, i < 6
inline constexpr int kMaxClipPlanes = 6;
inline constexpr Enum LIGHT0 = 0x4000;       // LIGHT0 + i, i < 8
inline constexpr int kMaxLights = 8;
// Light model (§2.14.1, Table 2.11)
inline constexpr Enum LIGHT_MODEL_LOCAL_VIEWER = 0x0B51, LIGHT_MODEL_TWO_SIDE = 0x0B52,
                      LIGHT_MODEL_AMBIENT = 0x0B53, LIGHT_MODEL_COLOR_CONTROL = 0x81F8,
                      SINGLE_COLOR = 0x81F9, SEPARATE_SPECULAR_COLOR = 0x81FA;
// Light and material parameters (Table 2.11)
inline constexpr Enum AMBIENT = 0x1200, DIFFUSE = 0x1201, SPECULAR = 0x1202, POSITION = 0x1203,
                      SPOT_DIRECTION = 0x1204, SPOT_EXPONENT = 0x1205, SPOT_CUTOFF = 0x1206,
                      CONSTANT_ATTENUATION = 0x1207, LINEAR_ATTENUATION = 0x1208,
                      QUADRATIC_ATTENUATION = 0x1209, EMISSION = 0x1600, SHININESS = 0x1601,
                      AMBIENT_AND_DIFFUSE = 0x1602;
// Matrices and shading
inline constexpr Enum MODELVIEW = 0x1700, PROJECTION = 0x1701, TEXTURE = 0x1702,
                      FLAT = 0x1D00, SMOOTH = 0x1D01;
// Errors (§2.5)
inline constexpr Enum NO_ERROR = 0, INVALID_ENUM = 0x0500, INVALID_VALUE = 0x0501,
                      INVALID_OPERATION = 0x0502, STACK_OVERFLOW = 0x0503, STACK_UNDERFLOW = 0x0504;
// Feedback (§5.3)
inline constexpr Enum RENDER = 0x1C00, FEEDBACK = 0x1C01, FB_4D_COLOR_TEXTURE = 0x0604,
                      PASS_THROUGH_TOKEN = 0x0700, POINT_TOKEN = 0x0701, LINE_TOKEN = 0x0702,
                      POLYGON_TOKEN = 0x0703, BITMAP_TOKEN = 0x0704, DRAW_PIXEL_TOKEN = 0x0705,
                      COPY_PIXEL_TOKEN = 0x0706, LINE_RESET_TOKEN = 0x0707;
// Clear mask bits (glClear, §4.2.3): a bitfield, not an enumerant (COLOR_BUFFER_BIT shares 0x4000 with LIGHT0)
inline constexpr Enum DEPTH_BUFFER_BIT = 0x00000100, COLOR_BUFFER_BIT = 0x00004000;
// Blending (§4.1.8): the factors the suite models, and the only equation GL 2.1 has without ARB_imaging
inline constexpr Enum ZERO = 0, ONE = 1, SRC_ALPHA = 0x0302, ONE_MINUS_SRC_ALPHA = 0x0303, FUNC_ADD = 0x8006;
// Queries
inline constexpr Enum SUBPIXEL_BITS = 0x0D50, MAX_LIGHTS = 0x0D31, CLAMP_VERTEX_COLOR = 0x891A;

// Stack depths the reference models (§6.2, Table 6.x minimums).
inline constexpr int kModelviewStackDepth = 32, kProjectionStackDepth = 2;
}  // namespace ff::gl
