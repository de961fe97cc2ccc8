#include "harness/explore/ties.h"

#include <vector>

namespace ff::explore {

Vec3d half_tie_light(Rng& r) {
  Vec3d l{0, 0, 0};
  // Along x or y; along z, ĥ is an axis too and n·ĥ = 0 forces n·VP̂ = 0.
  l[r.range(0, 1)] = (r.chance(0.5) ? 1 : -1) * r.pick(std::vector<double>{1, 1, 2, 0.5, 4});
  return l;
}

Vec3d half_tie_normal(const Vec3d& light, bool towardLight, Rng& r) {
  const int axis = light[0] != 0 ? 0 : 1;
  const double sign = light[axis] > 0 ? 1 : -1;
  // ĥ ∝ (sign, 0, 1) on (axis, z): n_axis·sign·c + n_z·c = 0 with n_z = −sign·n_axis, and
  // n·VP̂ = n_axis·sign, positive when n_axis has the light's sign.
  const double a = r.pick(std::vector<double>{1, 1, 2, 0.5, 0.25});
  const double nAxis = towardLight ? sign * a : -sign * a;
  Vec3d n{0, 0, 0};
  n[axis] = nAxis;
  n[2] = -sign * nAxis;
  n[1 - axis] = r.pick(std::vector<double>{0, 0, 1, -1, 0.5, 0.3});  // ĥ is 0 there: any value
  return n;
}
Vec3d light_tie_normal(const Vec3d& l, Rng& r) {
  static const Vec3d axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int tries = 0; tries < 3; ++tries) {
    const Vec3d& a = axes[r.range(0, 2)];
    Vec3d n{l[1] * a[2] - l[2] * a[1], l[2] * a[0] - l[0] * a[2], l[0] * a[1] - l[1] * a[0]};
    if (n[0] != 0 || n[1] != 0 || n[2] != 0) return n;
  }
  // l is parallel to every axis tried: any axis perpendicular to it.
  return l[0] != 0 ? Vec3d{0, 1, 0} : Vec3d{1, 0, 0};
}

}  // namespace ff::explore
