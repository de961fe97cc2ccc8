// Tests of the Phong shading variant (ref/phong.h, Variants::shading) through the whole machine:
// the same scene drawn with GL's Gouraud rule and with Phong. Expected values are hand calculations
// (shown beside each).
#include "ref/phong.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ref/machine.h"

namespace ff::ref {
namespace {

struct Corner {
  float pos[3], normal[3], color[4];
};

// Draws one lit triangle on a 64×64 window and returns the image. `frustum` gives it a perspective
// projection (the corners then have different clip w, so the weights are perspective-corrected).
template <class S>
Image draw(Shading shading, const Corner (&c)[3], float shininess, bool frustum, bool colorMaterial = false) {
  MachineOptions o;
  o.variants.shading = shading;
  Machine<S> m(64, 64, o);
  m.matrix_mode(gl::PROJECTION);
  const float ortho[6] = {-1, 1, -1, 1, -1, 1}, persp[6] = {-0.5f, 0.5f, -0.5f, 0.5f, 1, 10};
  if (frustum)
    m.frustum(persp);
  else
    m.ortho(ortho);
  m.matrix_mode(gl::MODELVIEW);
  m.enable(gl::LIGHTING, true);
  m.enable(gl::LIGHT0, true);
  const float dir[4] = {0, 0, 1, 0}, zero[4] = {0, 0, 0, 1}, half[4] = {0.5f, 0.5f, 0.5f, 1};
  m.light(gl::LIGHT0, gl::POSITION, dir);  // directional, along +z (towards the viewer)
  m.light_model(gl::LIGHT_MODEL_AMBIENT, zero);
  m.material(gl::FRONT_AND_BACK, gl::AMBIENT, zero);
  m.material(gl::FRONT_AND_BACK, gl::DIFFUSE, half);
  m.material(gl::FRONT_AND_BACK, gl::SPECULAR, half);
  m.material(gl::FRONT_AND_BACK, gl::SHININESS, &shininess);
  if (colorMaterial) {
    m.color_material(gl::FRONT_AND_BACK, gl::DIFFUSE);
    m.enable(gl::COLOR_MATERIAL, true);
  }
  m.begin(gl::TRIANGLES);
  for (const Corner& k : c) {
    m.color(k.color[0], k.color[1], k.color[2], k.color[3]);
    m.normal(k.normal[0], k.normal[1], k.normal[2]);
    m.vertex(k.pos[0], k.pos[1], k.pos[2], 1);
  }
  m.end();
  return m.finish().image;
}

// Largest |a - b| over the RGB of every pixel, and the count of pixels either image wrote.
struct Diff {
  double max = 0;
  int covered = 0;
};
Diff compare(const Image& a, const Image& b) {
  Diff d;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const float *p = a.at(x, y), *q = b.at(x, y);
      if (p[3] != 0 || q[3] != 0) ++d.covered;
      for (int k = 0; k < 3; ++k) d.max = std::max(d.max, std::fabs(double(p[k]) - double(q[k])));
    }
  return d;
}

double max_red(const Image& im) {
  double m = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) m = std::max(m, double(im.at(x, y)[0]));
  return m;
}

// Equal normals n = (0, 0.6, 0.8) at all three corners, a directional light along +z and the
// infinite viewer: V plays no part (no attenuation, VP̂ = (0,0,1), VP̂_e = (0,0,1), ĥ = (0,0,1)), so
// every fragment's inputs are every vertex's and Phong must give Gouraud's colour. By hand:
// n·VP̂ = n·ĥ = 0.8; red = 0.5·0.8 (diffuse) + 0.5·0.8² (specular, shininess 2) = 0.4 + 0.32 = 0.72
// (ambient terms are zero). The tier's rounding is all that may differ: the renormalised normal of
// float weights that sum to 1 within a few ulps; bounds: 1e-7 (double: the float image's rounding)
// and 2e-6 (float: 32 ulps of 1).
TEST(Phong, EqualNormalsGiveGouraudsColour) {
  const Corner tri[3] = {{{-0.8f, -0.7f, -2}, {0, 0.6f, 0.8f}, {1, 1, 1, 1}},
                         {{0.9f, -0.5f, -4}, {0, 0.6f, 0.8f}, {1, 1, 1, 1}},
                         {{0.1f, 0.8f, -3}, {0, 0.6f, 0.8f}, {1, 1, 1, 1}}};
  const Image g = draw<double>(Shading::Gouraud, tri, 2, true), p = draw<double>(Shading::Phong, tri, 2, true);
  const Diff d = compare(g, p);
  EXPECT_GT(d.covered, 100);  // the triangle is drawn (the test is not of an empty window)
  EXPECT_LE(d.max, 1e-7);
  EXPECT_NEAR(max_red(p), 0.72, 1e-6);
  EXPECT_NEAR(max_red(g), 0.72, 1e-6);
  const Diff f = compare(draw<float>(Shading::Gouraud, tri, 2, true), draw<float>(Shading::Phong, tri, 2, true));
  EXPECT_EQ(f.covered, d.covered);
  EXPECT_LE(f.max, 2e-6);
}

// COLOR_MATERIAL DIFFUSE with a different colour per corner and equal normals: the colour is linear
// in d_cm (red = d_r·0.8 + 0.5·0.64 with n·VP̂ = n·ĥ = 0.8, no clamping: at most 0.8 + 0.32 = 1.12 only
// for d_r = 1, so the corners use d_r ≤ 0.8: at most 0.96), so interpolating the colour material's
// source (Phong) and interpolating the lit colours (Gouraud) agree, again up to rounding.
TEST(Phong, ColorMaterialIsInterpolatedAsTheLitColourIs) {
  const Corner tri[3] = {{{-0.8f, -0.7f, 0}, {0, 0.6f, 0.8f}, {0.8f, 0.1f, 0, 1}},
                         {{0.9f, -0.5f, 0}, {0, 0.6f, 0.8f}, {0, 0.7f, 0.2f, 1}},
                         {{0.1f, 0.8f, 0}, {0, 0.6f, 0.8f}, {0.3f, 0.3f, 0.8f, 1}}};
  const Image g = draw<double>(Shading::Gouraud, tri, 2, false, true);
  const Image p = draw<double>(Shading::Phong, tri, 2, false, true);
  const Diff d = compare(g, p);
  EXPECT_GT(d.covered, 100);
  EXPECT_LE(d.max, 1e-7);
  // By hand at the first corner's colour: 0.8·0.8 + 0.32 = 0.96, the largest red anywhere; red falls
  // by about 0.64 over the 55 pixels to the far edge (0.012 a pixel), and the pixel centre nearest the
  // acute corner lies up to 2 pixels inside it: within 0.03.
  EXPECT_NEAR(max_red(p), 0.96, 0.03);
}

// A large triangle whose highlight falls between its corners. Ortho, directional light along +z,
// infinite viewer, so ĥ = (0,0,1) everywhere. The corners' normals lean 30° outwards from the
// centroid: n_k = (0.5·cos φ_k, 0.5·sin φ_k, cos 30°), φ = 90°, 210°, 330°. By hand, at a corner:
// n·VP̂ = n·ĥ = cos 30° = 0.8660254, so red = 0.5·0.8660254 + 0.5·(cos 30°)^32 = 0.4330127 +
// 0.5·(3/4)^16 = 0.4330127 + 0.0050113 = 0.4380240, the same at all three corners, and Gouraud
// interpolates it unchanged: its maximum is 0.4380240. Phong: at the centroid the weights are 1/3
// each, the interpolated normal is (0, 0, cos 30°), renormalised (0,0,1): n·ĥ = 1 and red = 0.5 +
// 0.5 = 1.0 — far above every corner. The centroid is put on the pixel centre (32.5, 32.5), object
// (0.015625, 0.015625), so a fragment samples it; rounding the weights moves n·ĥ from 1 by ~1e-16.
TEST(Phong, HighlightBetweenTheCornersAppearsOnlyWithPhong) {
  const float c30 = 0.8660254f, o = 0.015625f;
  const float r = 0.9f;  // the corners' distance from the centroid
  auto corner = [&](double deg) {
    const double a = deg * 3.14159265358979323846 / 180;
    return Corner{{float(o + r * std::cos(a)), float(o + r * std::sin(a)), 0},
                  {float(0.5 * std::cos(a)), float(0.5 * std::sin(a)), c30},
                  {1, 1, 1, 1}};
  };
  const Corner tri[3] = {corner(90), corner(210), corner(330)};
  const double vertexRed = 0.5 * 0.8660254 + 0.5 * std::pow(0.75, 16);  // 0.4380240, by hand above
  const Image g = draw<double>(Shading::Gouraud, tri, 32, false), p = draw<double>(Shading::Phong, tri, 32, false);
  EXPECT_NEAR(max_red(g), vertexRed, 1e-6);  // Gouraud never exceeds its corners
  EXPECT_LE(max_red(g), vertexRed + 1e-6);
  EXPECT_NEAR(max_red(p), 1.0, 1e-6);       // Phong reaches the full highlight at the centroid
  EXPECT_NEAR(p.at(32, 32)[0], 1.0, 1e-6);  // and it is there, at pixel (32, 32)
  EXPECT_GT(max_red(p), vertexRed + 0.5);
  // The float tier sees the same: its highlight within float rounding of 1.
  EXPECT_NEAR(max_red(draw<float>(Shading::Phong, tri, 32, false)), 1.0, 1e-5);
  EXPECT_LE(max_red(draw<float>(Shading::Gouraud, tri, 32, false)), vertexRed + 1e-5);
}

// Flat shading keeps the provoking vertex's colour under the Phong variant (it replaces smooth
// shading only), and unlit polygons interpolate their colours as GL does.
TEST(Phong, FlatAndUnlitPolygonsAreUnchanged) {
  const Corner tri[3] = {{{-0.8f, -0.7f, 0}, {0.5f, 0, 0.8660254f}, {1, 0, 0, 1}},
                         {{0.9f, -0.5f, 0}, {-0.5f, 0, 0.8660254f}, {0, 1, 0, 1}},
                         {{0.1f, 0.8f, 0}, {0, 0, 1}, {0, 0, 1, 1}}};
  for (bool lit : {true, false}) {
    Image im[2];
    for (int s = 0; s < 2; ++s) {
      MachineOptions opt;
      opt.variants.shading = s ? Shading::Phong : Shading::Gouraud;
      Machine<double> m(64, 64, opt);
      m.enable(gl::LIGHTING, lit);
      m.enable(gl::LIGHT0, true);
      if (lit) m.shade_model(gl::FLAT);
      m.begin(gl::TRIANGLES);
      for (const Corner& k : tri) {
        m.color(k.color[0], k.color[1], k.color[2], 1);
        m.normal(k.normal[0], k.normal[1], k.normal[2]);
        m.vertex(k.pos[0], k.pos[1], 0, 1);
      }
      m.end();
      im[s] = m.finish().image;
    }
    const Diff d = compare(im[0], im[1]);
    EXPECT_GT(d.covered, 100);
    EXPECT_EQ(d.max, 0.0) << "lit=" << lit;
  }
}

}  // namespace
}  // namespace ff::ref
