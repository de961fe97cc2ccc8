// The SIMD batch tier ("simd-float"): the whole per-vertex path of GL 2.1 §2.11–§2.14 — modelview and
// projection (§2.11.2), the normal's path to eye space (§2.11.3), the lighting equation (§2.14.1), colour
// clamping (§2.14.6), the frustum's clip codes (§2.12), perspective division and the viewport (§2.11.1) —
// over structure-of-arrays batches of float32 vertices, one vertex per SIMD lane. The lane count is the
// widest the CPU has, chosen at run time (16 with AVX-512, 8 with AVX2+FMA, 4 with SSE2: every x86-64).
// The same formulas as the scalar tiers (ref/lighting.h, ref/vertex_stage.h, ref/window.h), with FMA
// contraction, reciprocals and SLEEF's vectorised pow: not bit-identical to the float tier; its error
// bound is docs/error-model.md §7. This header holds only plain data and entry points (no intrinsics).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "ref/features.h"

namespace ff::ref::simd {

inline constexpr int kMaxLanes = 16;  // AVX-512; arrays are padded to a multiple of it

// One enabled light, with everything that does not depend on the vertex folded in (§2.14.1).
struct BatchLight {
  float pos[3] = {0, 0, 1};  // positional: P_pli/w (eye space); directional: the direction P_pli.xyz
  bool positional = false, attenuated = false, spot = false;
  bool specular[2] = {false, false};  // s_cm·s_cli ≠ 0 for the face (else the term is pruned: it is 0)
  float k0 = 1, k1 = 0, k2 = 0;       // attenuation constants (used when attenuated)
  float spotDir[3] = {0, 0, -1};      // ŝ_dli, already normalised
  float cosCutoff = -1, spotExp = 0;  // cos(c_rli); s_rli
  float amb[2][3] = {}, dif[2][3] = {}, spe[2][3] = {};  // a_cm·a_cli, d_cm·d_cli, s_cm·s_cli per face
};

// The draw's state as the batch needs it. Matrices are column-major (m[4·c + r]), as Mat4 stores them.
struct BatchState {
  std::uint32_t key = 0;  // Features::kernel_key(): selects the kernel (ref/features.h)
  bool lighting = false, normalize = false;
  float modelview[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float normalCols[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // columns of M⁻¹ (upper 3×3): n'_j = n · column j
  float rescale = 1;                                  // RESCALE_NORMAL's f, 1 when off
  int lightCount = 0;
  BatchLight light[8];
  float base[2][3] = {};    // e_cm + a_cm·a_cs per face
  float alpha[2] = {1, 1};  // alpha of d_cm per face
  float shininess[2] = {0, 0};
  float winScale[3] = {0.5f, 0.5f, 0.5f}, winOffset[3] = {0.5f, 0.5f, 0.5f};  // px/2, py/2, (f−n)/2; ox, oy, (n+f)/2
};

// Inputs and outputs of one batch as component planes of one array: plane c holds component c of
// every vertex (stride = n rounded up to kMaxLanes). Out-of-range tail lanes compute garbage, unread.
// The back planes are written only with two-sided lighting (back_is_front): else the back colours
// are the front ones.
enum In : int {
  kObjX,
  kObjY,
  kObjZ,
  kObjW,
  kNrmX,
  kNrmY,
  kNrmZ,
  kColR,
  kColG,
  kColB,
  kColA,
  kSecR,
  kSecG,
  kSecB,
  kInCount
};
enum Out : int {
  kEyeX,
  kEyeY,
  kEyeZ,
  kEyeW,
  kClipX,
  kClipY,
  kClipZ,
  kClipW,
  kWinX,
  kWinY,
  kWinZ,
  kFrontR,
  kFrontG,
  kFrontB,
  kFrontA,
  kBackR,
  kBackG,
  kBackB,
  kBackA,
  kFrontSecR,
  kFrontSecG,
  kFrontSecB,
  kBackSecR,
  kBackSecG,
  kBackSecB,
  kOutCount
};

// Clip code bits: frustum planes −w ≤ x, x ≤ w, −w ≤ y, y ≤ w, −w ≤ z, z ≤ w (§2.12; the volume is
// closed, and the comparisons are exact), and a bit for a non-finite clip coordinate (NaN fails every
// comparison, so it is outside whatever it is).
inline constexpr std::uint16_t kCodeNonFinite = 1u << 6;

inline bool back_is_front(const BatchState& s) { return !(s.lighting && (s.key & kTwoSide)); }

struct BatchIO {
  std::size_t n = 0, stride = 0;
  std::vector<float> in, out;
  std::vector<std::uint16_t> code;
  void resize(std::size_t count) {
    n = count;
    stride = (count + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
    in.assign(stride * kInCount, 0.0f);
    out.assign(stride * kOutCount, 0.0f);
    code.assign(stride, 0);
  }
  float* in_plane(int c) { return in.data() + stride * std::size_t(c); }
  float* out_plane(int c) { return out.data() + stride * std::size_t(c); }
  const float* out_plane(int c) const { return out.data() + stride * std::size_t(c); }
};

// The instruction set the batch runs on in this process ("avx512", "avx2", "sse2") and its lanes.
std::string_view isa_name();
int lanes();
// Forces the ISA for tests and the bench ("avx512", "avx2", "sse2", or "" for the best the CPU has);
// returns false when the CPU lacks it (nothing changes then).
bool force_isa(std::string_view name);

// The batch's x^y for x in [0, 1], y > 0, element-wise on the current ISA (for the tests of its bound).
std::vector<float> pow(const std::vector<float>& x, float y);

// Runs the batch on `threads` threads (1: the calling thread only). Draws below kThreadMinVertices
// stay on one thread whatever `threads` says: a thread start costs more than they take.
inline constexpr std::size_t kThreadMinVertices = 1u << 15;
void run(const BatchState& st, BatchIO& io, int threads = 1);

// Floating-point operations of one lit vertex as the bench counts them (transform, normal and the
// lighting terms; a pow as one): for the fraction-of-peak figure only.
double flops_per_vertex(const BatchState& st);

}  // namespace ff::ref::simd
