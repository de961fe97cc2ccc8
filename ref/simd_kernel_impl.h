// The batch kernels of ref/simd_batch.h, written once over a vector type of FF_SIMD_W floats (GCC vector
// extensions) and compiled once per instruction set: the including file (ref/simd_isa_*.cpp) defines
// FF_SIMD_NS, FF_SIMD_W, the types vf/vi and the two operations the extensions lack, vsqrt (IEEE
// correctly rounded) and vpow (SLEEF's u10 pow: at most 1.0 ULP, docs/error-model.md §7). Every
// formula names its GL 2.1 section; NaN handling follows the scalar tiers (a comparison with NaN is
// false: unlit, outside) except in the final clamp (clamp01).
#include <array>
#include <cstring>
#include <utility>

#include "ref/features.h"
#include "ref/simd_isa.h"

namespace ff::ref::simd::FF_SIMD_NS {

constexpr int W = FF_SIMD_W;

inline vf bc(float s) { return vf{} + s; }
inline vf ld(const float* p) {
  vf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void st(float* p, vf v) { std::memcpy(p, &v, sizeof v); }
inline vf sel(vi m, vf a, vf b) { return m ? a : b; }
inline vf vabs(vf x) { return x < 0 ? -x : x; }
inline vf vmax(vf a, vf b) { return a > b ? a : b; }
inline vf pos_part(vf x) { return x > 0 ? x : vf{}; }  // u⊙v = max(u·v, 0); NaN → 0
// §2.14.6 clamp to [0,1]. A NaN colour (the spec leaves it undefined: 0·∞ under all-zero attenuation)
// becomes 0 here, where the scalar tiers keep it: this tier plays an implementation, whose colours are
// converted to fixed point (§2.14.9) and so must be some defined value.
inline vf clamp01(vf v) { return v >= 0 ? (v > 1 ? bc(1) : v) : vf{}; }

struct V3 {
  vf x, y, z;
};
inline vf dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 scale(const V3& a, vf s) { return {a.x * s, a.y * s, a.z * s}; }

// v/‖v‖ as the scalar tiers do it (ref/vecmath.h): scaled by the largest component m first, so |v| from
// 1e-30 to 1e30 neither under- nor overflows; a zero vector stays zero, a non-finite one becomes zero.
// The scale is the power of two 2^(127−e) for m's biased exponent e, built from m's bits: exact (no
// rounding, no division), and it puts m in [1, 4) (e = 254 is clamped to keep the scale normal).
// One division a vector (1/‖s‖, then ×); ‖v‖ = √(s·s)·2^(e−127) is returned, also exactly rescaled.
inline V3 normalize(const V3& v, vf* length = nullptr) {
  const vf m = vmax(vabs(v.x), vmax(vabs(v.y), vabs(v.z)));
  const vi e = ((vi)m >> 23) & 0xff;  // m ≥ 0: no sign bit; NaN and ∞ give 255 (masked below)
  vi se = 254 - e;
  se = se < 1 ? vi{} + 1 : se;
  const vf sc = (vf)(se << 23);  // 2^(se−127)
  const V3 s = scale(v, sc);
  const vf l = vsqrt(dot(s, s));
  const vf rl = bc(1) / l;
  const vi zero = m == 0, finite = m <= bc(3.40282347e38f);
  V3 r = scale(s, rl);
  r = {sel(zero, v.x, sel(finite, r.x, vf{})), sel(zero, v.y, sel(finite, r.y, vf{})),
       sel(zero, v.z, sel(finite, r.z, vf{}))};
  // 1/sc = 2^(127−se) = 2^(128−se)·0.5: the first factor's biased exponent 255−se is in [1, 254].
  if (length) *length = l * (vf)((255 - se) << 23) * bc(0.5f);
  return r;
}

// §2.1.1's 0^0 = 1 and x^0 = 1 come from the exponent being a uniform 0 (handled by the caller).
// An integer exponent 1 ≤ s ≤ 128 (GL's range for both shininess and spot exponent, §2.14.1) is binary
// powering: ⌊log2 s⌋ squarings and popcount(s)−1 products, each one IEEE-rounded multiply, so the
// relative error is at most (s−1)·2^-24 to first order (by induction: x^a·x^b carries a−1 + b−1 + 1);
// below 2^-126 the result loses relative accuracy but its absolute error stays under s·2^-149
// (docs/error-model.md §7). Other exponents: SLEEF's pow, within 1.56·2^-23 absolute. 0^s = 0 for s > 0.
inline vf pow_int(vf x, unsigned s) {
  vf r = bc(1), b = x;
  bool first = true;
  for (;;) {
    if (s & 1u) r = first ? b : r * b, first = false;
    s >>= 1;
    if (!s) return r;
    b = b * b;
  }
}
inline bool int_exponent(float s) { return s >= 1 && s <= 128 && float(int(s)) == s; }
inline vf pow_pos(vf x, float s) { return int_exponent(s) ? pow_int(x, unsigned(s)) : vpow(x, bc(s)); }

// §2.11.2: y = M·x for a column-major 4×4 M.
inline void transform(const float* m, const vf* x, vf* y) {
  for (int r = 0; r < 4; ++r) y[r] = bc(m[r]) * x[0] + bc(m[4 + r]) * x[1] + bc(m[8 + r]) * x[2] + bc(m[12 + r]) * x[3];
}

// §2.12 clip codes (exact comparisons), §2.11.1 perspective division and the viewport transform.
inline void clip_and_window(const BatchState& s, const vf* c, float* const* out, std::uint16_t* code, std::size_t i) {
  const vf w = c[3];
  vi bits = (w >= -c[0]) ? vi{} : vi{} + 1;
  bits |= (w >= c[0]) ? vi{} : vi{} + 2;
  bits |= (w >= -c[1]) ? vi{} : vi{} + 4;
  bits |= (w >= c[1]) ? vi{} : vi{} + 8;
  bits |= (w >= -c[2]) ? vi{} : vi{} + 16;
  bits |= (w >= c[2]) ? vi{} : vi{} + 32;
  const vf big = bc(3.40282347e38f);
  const vi finite = (vabs(c[0]) <= big) & (vabs(c[1]) <= big) & (vabs(c[2]) <= big) & (vabs(c[3]) <= big);
  bits |= finite ? vi{} : vi{} + int(kCodeNonFinite);
  for (int k = 0; k < W; ++k) code[i + std::size_t(k)] = std::uint16_t(bits[k]);
  const vf rw = bc(1) / w;  // one division, three products (two roundings each, docs/error-model.md §7)
  for (int k = 0; k < 3; ++k) st(out[kWinX + k] + i, bc(s.winScale[k]) * (c[k] * rw) + bc(s.winOffset[k]));
}

// Lanes [i, i+W) through the transform and, lit, the lighting equation (§2.14.1):
//   c = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + (n⊙VP̂)·d_cm·d_cli + f_i·(n⊙ĥ)^s_rm·s_cm·s_cli]
// Key prunes terms at compile time (as ref/lighting.h's specialised kernels); the per-light flags prune
// the rest at run time (uniform over the batch, so they are branches, not masks).
template <std::uint32_t Key, bool Lit>
inline void block(const BatchState& s, const float* const* in, float* const* out, std::uint16_t* code, std::size_t i) {
  constexpr bool kPos = Key & kAnyPositional, kAtt = Key & kAnyAttenuated, kSpot = Key & kAnySpot;
  constexpr bool kSpec = Key & kAnySpecular, kLocal = Key & kLocalViewer, kTwo = Key & kTwoSide;
  constexpr bool kSep = Key & kSeparateSpecular;
  constexpr int kFaces = kTwo ? 2 : 1;
  const vf obj[4] = {ld(in[kObjX] + i), ld(in[kObjY] + i), ld(in[kObjZ] + i), ld(in[kObjW] + i)};
  vf eye[4], clip[4];
  transform(s.modelview, obj, eye);
  transform(s.projection, eye, clip);
  for (int k = 0; k < 4; ++k) {
    st(out[kEyeX + k] + i, eye[k]);
    st(out[kClipX + k] + i, clip[k]);
  }
  clip_and_window(s, clip, out, code, i);
  if constexpr (!Lit) {  // §2.14.6: the current colour, clamped; the secondary colour's alpha is 0
    for (int k = 0; k < 4; ++k) st(out[kFrontR + k] + i, clamp01(ld(in[kColR + k] + i)));
    for (int k = 0; k < 3; ++k) st(out[kFrontSecR + k] + i, clamp01(ld(in[kSecR + k] + i)));
    return;
  } else {
    // §2.11.3: n' = n·M⁻¹, times RESCALE_NORMAL's f, then NORMALIZE. V = eye.xyz / w_e.
    const V3 n0{ld(in[kNrmX] + i), ld(in[kNrmY] + i), ld(in[kNrmZ] + i)};
    const float* nc = s.normalCols;
    V3 n{dot(n0, V3{bc(nc[0]), bc(nc[1]), bc(nc[2])}), dot(n0, V3{bc(nc[3]), bc(nc[4]), bc(nc[5])}),
         dot(n0, V3{bc(nc[6]), bc(nc[7]), bc(nc[8])})};
    if (s.rescale != 1.0f) n = scale(n, bc(s.rescale));
    if (s.normalize) n = normalize(n);
    const vf rw = bc(1) / eye[3];
    const V3 v{eye[0] * rw, eye[1] * rw, eye[2] * rw};
    V3 toEye{vf{}, vf{}, bc(1)};  // VP̂_e: (0,0,1) without a local viewer
    if constexpr (kLocal) toEye = normalize(V3{-v.x, -v.y, -v.z});
    V3 pri[2], sec[2];
    for (int f = 0; f < kFaces; ++f) {
      pri[f] = {bc(s.base[f][0]), bc(s.base[f][1]), bc(s.base[f][2])};
      sec[f] = {vf{}, vf{}, vf{}};
    }
    for (int li = 0; li < s.lightCount; ++li) {
      const BatchLight& l = s.light[li];
      V3 vp{bc(l.pos[0]), bc(l.pos[1]), bc(l.pos[2])};
      if (kPos && l.positional) vp = V3{vp.x - v.x, vp.y - v.y, vp.z - v.z};  // VP_pli = P_pli − V
      vf dist;
      const V3 u = normalize(vp, &dist);
      vf factor = bc(1);
      if (kAtt && l.attenuated)  // att_i = 1/(k0 + k1·d + k2·d²)
        factor = bc(1) / (bc(l.k0) + bc(l.k1) * dist + bc(l.k2) * (dist * dist));
      if (kSpot && l.spot) {  // spot_i: (P̂V·ŝ)^s when P̂V·ŝ ≥ cos c (inclusive), else 0
        const vf pvs = -dot(u, V3{bc(l.spotDir[0]), bc(l.spotDir[1]), bc(l.spotDir[2])});
        const vi inside = pvs >= bc(l.cosCutoff);
        const vf sp = l.spotExp == 0.0f ? bc(1) : pow_pos(pos_part(pvs), l.spotExp);
        factor = factor * sel(inside, sp, vf{});
      }
      V3 h{};
      if (kSpec && (l.specular[0] || (kTwo && l.specular[1])))
        h = normalize(V3{u.x + toEye.x, u.y + toEye.y, u.z + toEye.z});  // ĥ = normalize(VP̂ + VP̂_e)
      for (int f = 0; f < kFaces; ++f) {
        const vf ndv = f == 0 ? dot(n, u) : -dot(n, u);  // back faces light with −n
        const vf d = pos_part(ndv);
        V3 term{bc(l.amb[f][0]) + bc(l.dif[f][0]) * d, bc(l.amb[f][1]) + bc(l.dif[f][1]) * d,
                bc(l.amb[f][2]) + bc(l.dif[f][2]) * d};
        V3 spec{};
        const bool useSpec = kSpec && l.specular[f];
        if (useSpec) {  // f_i = 1 iff n·VP̂ > 0; (n⊙ĥ)^s_rm, with x^0 = 1
          const vf ndh = pos_part(f == 0 ? dot(n, h) : -dot(n, h));
          const vf p = s.shininess[f] == 0.0f ? bc(1) : pow_pos(ndh, s.shininess[f]);
          const vf fi = sel(ndv > 0, p, vf{});
          spec = {bc(l.spe[f][0]) * fi, bc(l.spe[f][1]) * fi, bc(l.spe[f][2]) * fi};
        }
        if (kSep) {
          pri[f] = {pri[f].x + term.x * factor, pri[f].y + term.y * factor, pri[f].z + term.z * factor};
          if (useSpec) sec[f] = {sec[f].x + spec.x * factor, sec[f].y + spec.y * factor, sec[f].z + spec.z * factor};
        } else {
          if (useSpec) term = {term.x + spec.x, term.y + spec.y, term.z + spec.z};
          pri[f] = {pri[f].x + term.x * factor, pri[f].y + term.y * factor, pri[f].z + term.z * factor};
        }
      }
    }
    for (int f = 0; f < kFaces; ++f) {  // §2.14.6 clamp; one face: the back planes are not written (= front)
      const int p = f == 0 ? kFrontR : kBackR, q = f == 0 ? kFrontSecR : kBackSecR;
      st(out[p] + i, clamp01(pri[f].x));
      st(out[p + 1] + i, clamp01(pri[f].y));
      st(out[p + 2] + i, clamp01(pri[f].z));
      st(out[p + 3] + i, clamp01(bc(s.alpha[f])));
      st(out[q] + i, clamp01(sec[f].x));
      st(out[q + 1] + i, clamp01(sec[f].y));
      st(out[q + 2] + i, clamp01(sec[f].z));
    }
  }
}

// Raw pointers only: no inline function of a shared header is emitted here with this file's -m flags
// (the linker could pick that copy for code that runs on any x86-64).
template <std::uint32_t Key, bool Lit>
void kernel(const BatchState& s, const float* inBase, float* outBase, std::uint16_t* code, std::size_t stride,
            std::size_t b, std::size_t e) {
  const float* in[kInCount];
  float* out[kOutCount];
  for (int c = 0; c < kInCount; ++c) in[c] = inBase + stride * std::size_t(c);
  for (int c = 0; c < kOutCount; ++c) out[c] = outBase + stride * std::size_t(c);
  for (std::size_t i = b; i < e; i += W) block<Key, Lit>(s, in, out, code, i);
}

template <std::size_t... K>
constexpr std::array<KernelFn, sizeof...(K)> make_table(std::index_sequence<K...>) {
  return {&kernel<static_cast<std::uint32_t>(K), true>...};
}

// The batch's pow on whole lane groups (n a multiple of W), for the tests of its bound.
void pow_array(const float* x, float y, float* out, std::size_t n) {
  for (std::size_t i = 0; i < n; i += W) st(out + i, pow_pos(ld(x + i), y));
}

// The kernel for a draw: unlit, or the specialisation for its Features kernel key.
KernelFn select(const BatchState& s) {
  static constexpr auto table = make_table(std::make_index_sequence<kKernelBits + 1>{});
  return s.lighting ? table[s.key & kKernelBits] : &kernel<0, false>;
}

}  // namespace ff::ref::simd::FF_SIMD_NS
