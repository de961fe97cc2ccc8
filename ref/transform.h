// Transforms that carry their inverse (pbrt-v4 style), so normals use the inverse-transpose by
// construction; the GL 2.1 §2.11.2 matrices (Rotate, Translate, Scale, Ortho, Frustum) and gluLookAt;
// matrix stacks with GL's overflow/underflow errors (§2.11.2, §6.2).
#pragma once
#include <optional>
#include <vector>

#include "ref/glenum.h"
#include "ref/vecmath.h"

namespace ff::ref {

template <class S>
struct Transform {
  Mat4<S> m{S(1)};
  Mat4<S> inv{S(1)};  // m^-1; for LoadMatrix/MultMatrix input, GLM's inverse (singular -> inf/NaN)

  static Transform from_matrix(const Mat4<S>& a) { return {a, glm::inverse(a)}; }
  // GL post-multiplies: C = C·M (§2.11.2), so (C·M)^-1 = M^-1·C^-1.
  Transform then(const Transform& t) const { return {m * t.m, t.inv * inv}; }
};

template <class S>
Mat4<S> mat4_from_column_major(const float* v) {
  Mat4<S> r;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) r[c][k] = S(v[c * 4 + k]);
  return r;
}

// §2.11.2 Translate(x,y,z); inverse exact by construction.
template <class S>
Transform<S> translate(S x, S y, S z) {
  Transform<S> t;
  t.m[3] = Vec4<S>(x, y, z, S(1));
  t.inv[3] = Vec4<S>(-x, -y, -z, S(1));
  return t;
}

// §2.11.2 Scale(x,y,z). A zero factor makes the inverse infinite, as the maths says.
template <class S>
Transform<S> scale(S x, S y, S z) {
  Transform<S> t;
  t.m[0][0] = x;
  t.m[1][1] = y;
  t.m[2][2] = z;
  t.inv[0][0] = S(1) / x;
  t.inv[1][1] = S(1) / y;
  t.inv[2][2] = S(1) / z;
  return t;
}

// §2.11.2 Rotate(θ, x,y,z): R = uuᵀ + cosθ(I − uuᵀ) + sinθ·S with u = v/|v|; inverse = Rᵀ.
// cos/sin of degrees through the tier (exact at multiples of 90°).
template <class S>
Transform<S> rotate(S degrees, S x, S y, S z) {
  Vec3<S> u = normalize(Vec3<S>(x, y, z));
  S c = Traits<S>::cos_deg(degrees);
  S s = Traits<S>::cos_deg(S(90) - degrees);  // sin θ = cos(90° − θ)
  Mat3<S> R;
  const S uu[3] = {u.x, u.y, u.z};
  const S sk[3][3] = {{S(0), -u.z, u.y}, {u.z, S(0), -u.x}, {-u.y, u.x, S(0)}};  // S[row][col]
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      S id = r == k ? S(1) : S(0);
      R[k][r] = uu[r] * uu[k] + c * (id - uu[r] * uu[k]) + s * sk[r][k];
    }
  Transform<S> t;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) {
      t.m[col][row] = R[col][row];
      t.inv[row][col] = R[col][row];
    }
  return t;
}

// §2.11.2 Ortho(l,r,b,t,n,f).
template <class S>
Transform<S> ortho(S l, S r, S b, S t, S n, S f) {
  Mat4<S> m(S(1));
  m[0][0] = S(2) / (r - l);
  m[1][1] = S(2) / (t - b);
  m[2][2] = S(-2) / (f - n);
  m[3] = Vec4<S>(-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), S(1));
  return Transform<S>::from_matrix(m);
}

// §2.11.2 Frustum(l,r,b,t,n,f).
template <class S>
Transform<S> frustum(S l, S r, S b, S t, S n, S f) {
  Mat4<S> m(S(0));
  m[0][0] = S(2) * n / (r - l);
  m[1][1] = S(2) * n / (t - b);
  m[2][0] = (r + l) / (r - l);
  m[2][1] = (t + b) / (t - b);
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = S(-1);
  m[3][2] = S(-2) * f * n / (f - n);
  return Transform<S>::from_matrix(m);
}

// gluLookAt (GLU 1.3): f = normalize(centre − eye), s = normalize(f × normalize(up)), u = s × f,
// M = [s; u; −f] as rows, then translate(−eye). The refpage's text leaves s unnormalised, which would
// scale x by sin∠(f, up) whenever up is not perpendicular to f; M is meant to be a rotation (the
// viewing transform the seed lecture uses), so s is normalised — as every GLU does.
template <class S>
Transform<S> look_at(const Vec3<S>& eye, const Vec3<S>& centre, const Vec3<S>& up) {
  Vec3<S> f = normalize(centre - eye);
  Vec3<S> s = normalize(cross(f, normalize(up)));
  Vec3<S> u = cross(s, f);
  Mat4<S> m(S(1));
  m[0][0] = s.x;
  m[1][0] = s.y;
  m[2][0] = s.z;
  m[0][1] = u.x;
  m[1][1] = u.y;
  m[2][1] = u.z;
  m[0][2] = -f.x;
  m[1][2] = -f.y;
  m[2][2] = -f.z;
  return Transform<S>::from_matrix(m).then(translate(-eye.x, -eye.y, -eye.z));
}

// A matrix stack (§2.11.2). push/pop return GL's error instead of changing the stack on overflow or
// underflow, as GL does (§2.5: the offending command is ignored).
template <class S>
class MatrixStack {
 public:
  explicit MatrixStack(int depth) : depth_(depth), stack_(1) {}
  Transform<S>& top() { return stack_.back(); }
  const Transform<S>& top() const { return stack_.back(); }
  gl::Enum push() {
    if (static_cast<int>(stack_.size()) >= depth_) return gl::STACK_OVERFLOW;
    stack_.push_back(stack_.back());
    return gl::NO_ERROR;
  }
  gl::Enum pop() {
    if (stack_.size() <= 1) return gl::STACK_UNDERFLOW;
    stack_.pop_back();
    return gl::NO_ERROR;
  }
  void load(const Transform<S>& t) { stack_.back() = t; }
  void mult(const Transform<S>& t) { stack_.back() = stack_.back().then(t); }

 private:
  int depth_;
  std::vector<Transform<S>> stack_;
};

// The upper-left 3x3 of a 4x4 matrix.
template <class S>
Mat3<S> upper3(const Mat4<S>& m) {
  Mat3<S> r;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r[c][k] = m[c][k];
  return r;
}

// §2.11.3: n' = n·M⁻¹ with M the upper-left 3x3 of the modelview (n a row vector), i.e. (M⁻¹)ᵀ·n.
// When the modelview is affine its carried inverse's 3x3 is exactly M⁻¹; otherwise invert the 3x3.
template <class S>
Mat3<S> normal_matrix_inverse(const Transform<S>& mv) {
  bool affine = mv.m[0][3] == S(0) && mv.m[1][3] == S(0) && mv.m[2][3] == S(0) && mv.m[3][3] == S(1);
  return affine ? upper3(mv.inv) : glm::inverse(upper3(mv.m));
}

}  // namespace ff::ref
