// How ref::Machine<float> hands its vertices to the SIMD batch tier (ref/simd_batch.h): Vertex records
// the object position and the current normal and colours; at End (or before any call that changes the
// per-vertex state) the pending vertices go through the batch as one structure-of-arrays draw, and
// come back as PipeVertex plus clip code and window coordinates. The machine uses those window
// coordinates for every point the frustum accepts whole (no user clip plane), and clips the rest itself.
#pragma once
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "ref/clip.h"
#include "ref/features.h"
#include "ref/simd_batch.h"
#include "ref/state.h"
#include "ref/transform.h"
#include "ref/window.h"

namespace ff::ref::simd {

using RunFn = void (*)(const BatchState&, BatchIO&, int threads);

// The draw's BatchState from the machine's state (§2.14.1 terms that do not depend on the vertex).
inline BatchState make_state(const LightingState<float>& ls, const Features& f, const Transform<float>& mv,
                             const Mat4<float>& proj, const ViewportBox& vp, const DepthRangeS<float>& dr) {
  BatchState s;
  s.key = f.kernel_key();
  s.lighting = ls.enabled;
  s.normalize = ls.normalize;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      s.modelview[4 * c + r] = mv.m[c][r];
      s.projection[4 * c + r] = proj[c][r];
    }
  const Mat3<float> ni = normal_matrix_inverse(mv);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) s.normalCols[3 * c + r] = ni[c][r];
  if (ls.rescaleNormal) {  // §2.11.3: f = 1/√(m31² + m32² + m33²) of M⁻¹
    const float r2 = ni[0][2] * ni[0][2] + ni[1][2] * ni[1][2] + ni[2][2] * ni[2][2];
    s.rescale = 1.0f / std::sqrt(r2);
  }
  const float px = float(vp.w), py = float(vp.h);
  s.winScale[0] = px / 2;
  s.winScale[1] = py / 2;
  s.winScale[2] = (dr.f - dr.n) / 2;
  s.winOffset[0] = float(vp.x) + px / 2;
  s.winOffset[1] = float(vp.y) + py / 2;
  s.winOffset[2] = (dr.n + dr.f) / 2;
  for (int face = 0; face < 2; ++face) {
    const MaterialState<float>& m = ls.material[face];
    for (int k = 0; k < 3; ++k) s.base[face][k] = m.emission[k] + m.ambient[k] * ls.model.ambient[k];
    s.alpha[face] = m.diffuse.w;
    s.shininess[face] = m.shininess;
  }
  for (int i = 0; i < gl::kMaxLights; ++i) {
    const LightState<float>& l = ls.lights[i];
    if (!l.enabled) continue;
    BatchLight& b = s.light[s.lightCount++];
    b.positional = l.position.w != 0.0f;
    for (int k = 0; k < 3; ++k) b.pos[k] = b.positional ? l.position[k] / l.position.w : l.position[k];
    b.attenuated = f.light[i].attenuated;
    b.k0 = l.constantAtt;
    b.k1 = l.linearAtt;
    b.k2 = l.quadraticAtt;
    b.spot = l.spotCutoff != 180.0f;
    const Vec3<float> sd = normalize(l.spotDirection);
    for (int k = 0; k < 3; ++k) b.spotDir[k] = sd[k];
    b.cosCutoff = Traits<float>::cos_deg(l.spotCutoff);
    b.spotExp = l.spotExponent;
    for (int face = 0; face < 2; ++face) {
      const MaterialState<float>& m = ls.material[face];
      b.specular[face] = has_specular(m.specular, l.specular);
      for (int k = 0; k < 3; ++k) {
        b.amb[face][k] = m.ambient[k] * l.ambient[k];
        b.dif[face][k] = m.diffuse[k] * l.diffuse[k];
        b.spe[face][k] = m.specular[k] * l.specular[k];
      }
    }
  }
  return s;
}

// The machine's side: a no-op for every tier but float with a batch function set.
template <class S>
class Batcher {
 public:
  bool active(RunFn) const { return false; }
  template <class... A>
  void add(const A&...) {}
  const WindowVertex<S>* window_for(std::size_t, bool) const { return nullptr; }
  void reset() {}
};

template <>
class Batcher<float> {
 public:
  bool active(RunFn fn) const { return fn != nullptr; }

  void add(const Vec4<float>& obj, const CurrentValues<float>& cur) {
    const float v[kInCount] = {obj.x,        obj.y,           obj.z,           obj.w,          cur.normal.x,
                               cur.normal.y, cur.normal.z,    cur.color.x,     cur.color.y,    cur.color.z,
                               cur.color.w,  cur.secondary.x, cur.secondary.y, cur.secondary.z};
    pending_.insert(pending_.end(), v, v + kInCount);
  }
  bool has_pending() const { return !pending_.empty(); }

  // Runs the pending vertices through the batch; they are verts[first ...] (placeholders until now).
  template <class Track>
  void flush(RunFn fn, int threads, const BatchState& st, std::vector<PipeVertex<float>>& verts, Track&& track) {
    const std::size_t n = pending_.size() / kInCount, first = verts.size() - n;
    io_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < kInCount; ++c) io_.in_plane(c)[i] = pending_[i * kInCount + std::size_t(c)];
    pending_.clear();
    fn(st, io_, threads);
    win_.resize(verts.size());
    code_.resize(verts.size(), kCodeNonFinite);
    auto o = [&](int c, std::size_t i) { return io_.out_plane(c)[i]; };
    for (std::size_t i = 0; i < n; ++i) {
      PipeVertex<float>& p = verts[first + i];
      p.eye = Vec4<float>(o(kEyeX, i), o(kEyeY, i), o(kEyeZ, i), o(kEyeW, i));
      p.clip = Vec4<float>(o(kClipX, i), o(kClipY, i), o(kClipZ, i), o(kClipW, i));
      p.front = Vec4<float>(o(kFrontR, i), o(kFrontG, i), o(kFrontB, i), o(kFrontA, i));
      const int bk = back_is_front(st) ? kFrontR - kBackR : 0, bs = back_is_front(st) ? kFrontSecR - kBackSecR : 0;
      p.back = Vec4<float>(o(kBackR + bk, i), o(kBackG + bk, i), o(kBackB + bk, i), o(kBackA + bk, i));
      p.frontSec = Vec4<float>(o(kFrontSecR, i), o(kFrontSecG, i), o(kFrontSecB, i), 0.0f);
      p.backSec = Vec4<float>(o(kBackSecR + bs, i), o(kBackSecG + bs, i), o(kBackSecB + bs, i), 0.0f);
      track(p.clip);
      WindowVertex<float>& w = win_[first + i];
      w.win = Vec3<float>(o(kWinX, i), o(kWinY, i), o(kWinZ, i));
      w.w = p.clip.w;
      w.color = p.front;
      w.secondary = p.frontSec;
      code_[first + i] = io_.code[i];
    }
  }

  // The batch's window vertex for verts[i] when the frustum accepts it whole and no user plane is on.
  const WindowVertex<float>* window_for(std::size_t i, bool userPlanes) const {
    if (userPlanes || i >= code_.size() || code_[i] != 0) return nullptr;
    return &win_[i];
  }
  void reset() {
    win_.clear();
    code_.clear();
    pending_.clear();
  }

 private:
  std::vector<float> pending_;
  BatchIO io_;
  std::vector<WindowVertex<float>> win_;
  std::vector<std::uint16_t> code_;
};

}  // namespace ff::ref::simd
