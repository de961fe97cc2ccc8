// Builders the tests share: a Call written as a case file would write it, and the one-point scene
// several tests replay. Header-only; only tests include it.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "harness/case/scene.h"

namespace ff {

inline Call op(Op o, std::vector<gl::Enum> e = {}, std::vector<float> v = {}) {
  Call c;
  c.op = o;
  c.e = std::move(e);
  c.v = std::move(v);
  return c;
}

// One red point at window (10.25, 20.75): Ortho 0..64 on a 64x64 target maps object x, y straight to
// window x, y (§2.11.1 with §2.12: x_w = (x/32 - 1 + 1)·32, exact in binary32).
inline Scene point_scene(const std::string& name) {
  Scene s;
  s.name = name;
  s.width = s.height = 64;
  s.calls = {op(Op::MatrixMode, {gl::PROJECTION}),
             op(Op::Ortho, {}, {0, 64, 0, 64, -1, 1}),
             op(Op::MatrixMode, {gl::MODELVIEW}),
             op(Op::Begin, {gl::POINTS}),
             op(Op::Color, {}, {1, 0, 0, 1}),
             op(Op::Vertex, {}, {10.25f, 20.75f}),
             op(Op::End)};
  return s;
}

}  // namespace ff
