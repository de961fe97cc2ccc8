// The server attribute stack (GL 2.1 §6.1.14, the "Attribute" column of Tables 6.5–6.33): PushAttrib
// saves the state of the groups its mask names, PopAttrib restores exactly the groups that were pushed.
// A stack of MAX_ATTRIB_STACK_DEPTH (16, the minimum of Table 6.47) entries: pushing onto a full stack
// is STACK_OVERFLOW and popping an empty one STACK_UNDERFLOW, both leaving the state unchanged (§6.1.14).
#pragma once
#include <algorithm>
#include <array>
#include <iterator>
#include <type_traits>
#include <vector>

#include "ref/assembly.h"
#include "ref/clip.h"
#include "ref/depth.h"
#include "ref/point_params.h"
#include "ref/polygon_mode.h"
#include "ref/glenum.h"
#include "ref/state.h"
#include "ref/stipple.h"
#include "ref/window.h"

namespace ff::ref {

using Rgba = float[4];  // CLEAR_COLOR as Machine holds it

// The one list of which Machine state each attribute group holds: X(GROUPS, NAME, TYPE, MEMBER) saves
// Machine member MEMBER (of type TYPE) when the mask names any of GROUPS. A value in several groups
// (the enables: ENABLE_BIT and their own group) is listed once with all of them; a whole struct listed
// before one of its fields lets a narrower group restore that field alone. State the reference does
// not model has no line. The provoking-vertex convention is in the lighting group, as
// EXT_provoking_vertex lists PROVOKING_VERTEX_EXT; the current raster position (CURRENT_BIT) is not
// state here: each RasterPos's record is compared right after it (ref/raster_pos.h).
#define FF_ATTRIB_FIELDS(X)                                                                             \
  X(gl::CURRENT_BIT, current, CurrentValues<S>, current_)                                               \
  X(gl::CURRENT_BIT, edgeFlag, bool, edgeFlag_)                                                         \
  X(gl::LIGHTING_BIT, lights, decltype(LightingState<S>{}.lights), lighting_.lights)                    \
  X(gl::LIGHTING_BIT, model, LightModelState<S>, lighting_.model)                                       \
  X(gl::LIGHTING_BIT, material, decltype(LightingState<S>{}.material), lighting_.material)              \
  X(gl::LIGHTING_BIT, colorMaterial, ColorMaterialState, lighting_.colorMaterial)                       \
  X(gl::LIGHTING_BIT, shadeFlat, bool, flat_)                                                           \
  X(gl::LIGHTING_BIT, provoking, Provoking, provoking_)                                                 \
  X(gl::LIGHTING_BIT | gl::ENABLE_BIT, lightingOn, bool, lighting_.enabled)                             \
  X(gl::LIGHTING_BIT | gl::ENABLE_BIT, colorMaterialOn, bool, lighting_.colorMaterial.enabled)          \
  X(gl::TRANSFORM_BIT, matrixMode, gl::Enum, matrixMode_)                                               \
  X(gl::TRANSFORM_BIT, clipEye, decltype(ClipPlanes<S>{}.eye), clipPlanes_.eye)                         \
  X(gl::TRANSFORM_BIT | gl::ENABLE_BIT, clipOn, decltype(ClipPlanes<S>{}.enabled), clipPlanes_.enabled) \
  X(gl::TRANSFORM_BIT | gl::ENABLE_BIT, normalizeOn, bool, lighting_.normalize)                         \
  X(gl::TRANSFORM_BIT | gl::ENABLE_BIT, rescaleOn, bool, lighting_.rescaleNormal)                       \
  X(gl::VIEWPORT_BIT, viewport, ViewportBox, viewport_)                                                 \
  X(gl::VIEWPORT_BIT, depthRange, DepthRangeS<S>, depthRange_)                                          \
  X(gl::POINT_BIT, pointSize, S, pointSize_)                                                            \
  X(gl::POINT_BIT, pointParams, PointParams, pointParams_)                                              \
  X(gl::LINE_BIT, lineWidth, S, lineWidth_)                                                             \
  X(gl::LINE_BIT, stipple, StippleState, stipple_)                                                      \
  X(gl::LINE_BIT | gl::ENABLE_BIT, stippleOn, bool, stipple_.enabled)                                   \
  X(gl::POLYGON_BIT, polygonModes, PolygonModes, polyModes_)                                            \
  X(gl::POLYGON_BIT, cullMode, gl::Enum, cullMode_)                                                     \
  X(gl::POLYGON_BIT, frontFaceCCW, bool, frontFaceCCW_)                                                 \
  X(gl::POLYGON_BIT | gl::ENABLE_BIT, cullOn, bool, cullEnabled_)                                       \
  X(gl::COLOR_BUFFER_BIT, blendSrc, gl::Enum, blendSrc_)                                                \
  X(gl::COLOR_BUFFER_BIT, blendDst, gl::Enum, blendDst_)                                                \
  X(gl::COLOR_BUFFER_BIT, clearColor, Rgba, clearColor_)                                                \
  X(gl::COLOR_BUFFER_BIT | gl::ENABLE_BIT, blendOn, bool, blendEnabled_)                                \
  X(gl::SCISSOR_BIT, scissorBox, ViewportBox, scissorBox_)                                              \
  X(gl::SCISSOR_BIT | gl::ENABLE_BIT, scissorOn, bool, scissorEnabled_)                                 \
  X(gl::FOG_BIT | gl::ENABLE_BIT, colorSumOn, bool, colorSum_)                                          \
  X(gl::DEPTH_BUFFER_BIT, depth, DepthState, depth_.state)                                              \
  X(gl::DEPTH_BUFFER_BIT | gl::ENABLE_BIT, depthOn, bool, depth_.state.test)

// §6.1.14 ties each light's enable to ENABLE_BIT as well as LIGHTING_BIT; the enable lives inside the
// light's struct, so it is saved beside the list (restored after `lights`, so both groups agree).
inline constexpr gl::Enum kLightEnableGroups = gl::LIGHTING_BIT | gl::ENABLE_BIT;

// One stack entry: the mask pushed and the value of every field (those outside the mask unused).
template <class S>
struct AttribEntry {
  gl::Enum mask = 0;
#define FF_ATTRIB_MEMBER(groups, name, type, member) std::remove_cvref_t<type> name{};
  FF_ATTRIB_FIELDS(FF_ATTRIB_MEMBER)
#undef FF_ATTRIB_MEMBER
  std::array<bool, gl::kMaxLights> lightOn{};
};

template <class T>
void attrib_copy(T& to, const T& from) {
  if constexpr (std::is_array_v<T>)
    std::copy(std::begin(from), std::end(from), std::begin(to));
  else
    to = from;
}

// Push and pop over a Machine's members (Machine befriends this struct). Each returns the GL error
// (NO_ERROR, STACK_OVERFLOW, STACK_UNDERFLOW); on an error nothing changes.
struct AttribOps {
  template <class M>
  static gl::Enum push(M& m, gl::Enum mask) {
    if (m.attribs_.size() >= static_cast<std::size_t>(gl::kAttribStackDepth)) return gl::STACK_OVERFLOW;
    using S = typename M::Scalar;
    AttribEntry<S> e;
    e.mask = mask;
#define FF_ATTRIB_SAVE(groups, name, type, member) \
  if (mask & (groups)) attrib_copy(e.name, m.member);
    FF_ATTRIB_FIELDS(FF_ATTRIB_SAVE)
#undef FF_ATTRIB_SAVE
    for (int i = 0; i < gl::kMaxLights; ++i) e.lightOn[i] = m.lighting_.lights[i].enabled;
    m.attribs_.push_back(e);
    return gl::NO_ERROR;
  }
  template <class M>
  static gl::Enum pop(M& m) {
    if (m.attribs_.empty()) return gl::STACK_UNDERFLOW;
    const auto& e = m.attribs_.back();
#define FF_ATTRIB_RESTORE(groups, name, type, member) \
  if (e.mask & (groups)) attrib_copy(m.member, e.name);
    FF_ATTRIB_FIELDS(FF_ATTRIB_RESTORE)
#undef FF_ATTRIB_RESTORE
    if (e.mask & kLightEnableGroups)
      for (int i = 0; i < gl::kMaxLights; ++i) m.lighting_.lights[i].enabled = e.lightOn[i];
    m.attribs_.pop_back();
    return gl::NO_ERROR;
  }
};

}  // namespace ff::ref
