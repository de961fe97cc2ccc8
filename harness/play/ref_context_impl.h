// RefContext<S>: the reference as a Sink; dispatch() plays each call onto ref::Machine<S>.
// Included by the per-tier .cpp files only.
#pragma once
#include <array>
#include <optional>

#include "harness/play/ref_context.h"
#include "harness/play/sink.h"
#include "ref/machine.h"

namespace ff {

template <class S> class RefContextT final : public RefContext, private Sink {
 public:
  explicit RefContextT(const RefOptions& o) : opt_(o) {}

  void begin_scene(int w, int h) override {
    machine_.emplace(w, h, ref::MachineOptions{opt_.variants, opt_.specialised});
  }

  void call(const Call& c) override { dispatch(c, *this); }

  // ---- Sink: each entry point onto ref::Machine<S> ----
  void enable(gl::Enum cap) override { m().enable(cap, true); }
  void disable(gl::Enum cap) override { m().enable(cap, false); }
  void lightfv(gl::Enum light, gl::Enum pname, const float* v) override { m().light(light, pname, v); }
  void light_modelfv(gl::Enum pname, const float* v) override { m().light_model(pname, v); }
  void light_modeli(gl::Enum pname, int value) override {
    const float none[4] = {0, 0, 0, 0};
    m().light_model(pname, none, static_cast<gl::Enum>(value));
  }
  void materialfv(gl::Enum face, gl::Enum pname, const float* v) override { m().material(face, pname, v); }
  void color_material(gl::Enum face, gl::Enum mode) override { m().color_material(face, mode); }
  void front_face(gl::Enum mode) override { m().front_face(mode); }
  void cull_face(gl::Enum mode) override { m().cull_face(mode); }
  void shade_model(gl::Enum mode) override { m().shade_model(mode); }
  void normal3f(float x, float y, float z) override { m().normal(x, y, z); }
  void color4f(float r, float g, float b, float a) override { m().color(r, g, b, a); }
  void secondary_color3f(float r, float g, float b) override { m().secondary_color(r, g, b); }
  void vertex4f(float x, float y, float z, float w) override { m().vertex(x, y, z, w); }
  void begin(gl::Enum mode) override { m().begin(mode); }
  void end() override { m().end(); }
  void matrix_mode(gl::Enum mode) override { m().matrix_mode(mode); }
  void load_identity() override { m().load_identity(); }
  void load_matrixf(const float* v) override { m().load_matrix(v); }
  void mult_matrixf(const float* v) override { m().mult_matrix(v); }
  void translatef(float x, float y, float z) override { m().translate(x, y, z); }
  void rotatef(float a, float x, float y, float z) override { m().rotate(a, x, y, z); }
  void scalef(float x, float y, float z) override { m().scale(x, y, z); }
  // Ortho/Frustum/ClipPlane take GLdouble; the case's values are binary32, so narrowing is exact.
  void ortho(double l, double r, double b, double t, double n, double f) override {
    m().ortho(floats(l, r, b, t, n, f).data());
  }
  void frustum(double l, double r, double b, double t, double n, double f) override {
    m().frustum(floats(l, r, b, t, n, f).data());
  }
  void look_at(const float* v) override { m().look_at(v); }
  void push_matrix() override { m().push_matrix(); }
  void pop_matrix() override { m().pop_matrix(); }
  void viewport(int x, int y, int w, int h) override { m().viewport(x, y, w, h); }
  void scissor(int x, int y, int w, int h) override { m().scissor(x, y, w, h); }
  void depth_range(double n, double f) override { m().depth_range(static_cast<float>(n), static_cast<float>(f)); }
  void clip_plane(gl::Enum plane, const double* eq) override {
    const float q[4] = {float(eq[0]), float(eq[1]), float(eq[2]), float(eq[3])};
    m().clip_plane(plane, q);
  }
  void point_size(float size) override { m().point_size(size); }
  void line_width(float width) override { m().line_width(width); }
  void clear_color(float r, float g, float b, float a) override {
    const float c[4] = {r, g, b, a};
    m().clear_color(c);
  }
  void clear(gl::Enum) override { m().clear(); }
  void blend_func(gl::Enum sfactor, gl::Enum dfactor) override { m().blend_func(sfactor, dfactor); }

  Outputs finish() override {
    bounds_ = machine_->bounds();
    features_ = machine_->draw_features();
    return machine_->finish();
  }
  ref::ErrorBounds bounds() const override { return bounds_; }
  std::vector<ref::Features> draw_features() const override { return features_; }

 private:
  ref::Machine<S>& m() { return *machine_; }
  static std::array<float, 6> floats(double a, double b, double c, double d, double e, double f) {
    return {float(a), float(b), float(c), float(d), float(e), float(f)};
  }
  RefOptions opt_;
  std::optional<ref::Machine<S>> machine_;
  ref::ErrorBounds bounds_;
  std::vector<ref::Features> features_;
};

}  // namespace ff
