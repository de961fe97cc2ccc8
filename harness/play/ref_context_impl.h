// RefContext<S>: the reference as a Sink; dispatch() plays each call onto ref::Machine<S>.
// Included by the per-tier .cpp files only.
#pragma once
#include <array>
#include <optional>

#include "harness/play/ref_context.h"
#include "harness/play/sink.h"
#include "ref/arrays.h"
#include "ref/machine.h"

namespace ff {

template <class S>
class RefContextT final : public RefContext, private Sink {
 public:
  explicit RefContextT(const RefOptions& o, ref::simd::RunFn batch = nullptr, int threads = 1)
      : opt_(o), batch_(batch), threads_(threads) {}

  void begin_scene(int w, int h) override {
    machine_.emplace(w, h, ref::MachineOptions{opt_.variants, opt_.specialised, batch_, threads_});
    for (ref::ClientArray& a : arrays_) a = {};
  }

  void call(const Call& c) override {
    // The batch tier's pending vertices are lit with the state they were given under: flush before
    // anything but a vertex attribute (a colour too, while colour material makes it a material change).
    if (batch_ && !(c.op == Op::Vertex || c.op == Op::Normal || c.op == Op::SecondaryColor ||
                    (c.op == Op::Color && !m().lighting().colorMaterial.enabled)))
      m().flush_batch();
    dispatch(c, *this);
  }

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
  void provoking_vertex(gl::Enum mode) override { m().provoking_vertex(mode); }
  void polygon_mode(gl::Enum face, gl::Enum mode) override { m().polygon_mode(face, mode); }
  void edge_flag(bool flag) override { m().edge_flag(flag); }
  void line_stipple(int factor, unsigned pattern) override { m().line_stipple(factor, pattern); }
  void normal3f(float x, float y, float z) override { m().normal(x, y, z); }
  void color4f(float r, float g, float b, float a) override {
    if (batch_ && m().lighting().colorMaterial.enabled) m().flush_batch();  // an array's colour: a material change
    m().color(r, g, b, a);
  }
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

  // ---- vertex arrays (§2.8): ArrayElement as the per-vertex calls it stands for; DrawArrays and
  // DrawElements as Begin, one ArrayElement per element, End (their definition in §2.8) ----
  void enable_client_state(gl::Enum a) override { slot(a).enabled = true; }
  void disable_client_state(gl::Enum a) override { slot(a).enabled = false; }
  void vertex_pointer(int size, gl::Enum type, int stride, const void* p) override {
    set_pointer(gl::VERTEX_ARRAY, size, type, stride, p);
  }
  void normal_pointer(gl::Enum type, int stride, const void* p) override {
    set_pointer(gl::NORMAL_ARRAY, 3, type, stride, p);
  }
  void color_pointer(int size, gl::Enum type, int stride, const void* p) override {
    set_pointer(gl::COLOR_ARRAY, size, type, stride, p);
  }
  void secondary_color_pointer(int size, gl::Enum type, int stride, const void* p) override {
    set_pointer(gl::SECONDARY_COLOR_ARRAY, size, type, stride, p);
  }
  // §2.8: the normal, colours and then the vertex of element i, each converted as its immediate
  // command converts it (ref/arrays.h); a colour of size 3 gets alpha 1, a vertex of size 2 z = 0.
  void array_element(int i) override {
    auto get = [&](const ref::ClientArray& a, int k, bool normalized) {
      return static_cast<float>(ref::component(a.type, a.element(i) + k * ref::component_bytes(a.type), normalized));
    };
    const ref::ClientArray &n = arrays_[1], &c = arrays_[2], &sc = arrays_[3], &v = arrays_[0];
    if (n.enabled) m().normal(get(n, 0, true), get(n, 1, true), get(n, 2, true));
    if (c.enabled) m().color(get(c, 0, true), get(c, 1, true), get(c, 2, true), c.size == 4 ? get(c, 3, true) : 1.0f);
    if (sc.enabled) m().secondary_color(get(sc, 0, true), get(sc, 1, true), get(sc, 2, true));
    if (v.enabled)
      m().vertex(get(v, 0, false), get(v, 1, false), v.size >= 3 ? get(v, 2, false) : 0.0f,
                 v.size == 4 ? get(v, 3, false) : 1.0f);
  }
  void draw_arrays(gl::Enum mode, int first, int count) override {
    m().begin(mode);
    for (int i = 0; i < count; ++i) array_element(first + i);
    m().end();
  }
  void draw_elements(gl::Enum mode, int count, gl::Enum type, const void* indices) override {
    const auto* p = static_cast<const std::uint8_t*>(indices);
    m().begin(mode);
    for (int k = 0; k < count; ++k)
      array_element(static_cast<int>(ref::component(type, p + k * ref::component_bytes(type), false)));
    m().end();
  }
  void draw_range_elements(gl::Enum mode, int, int, int count, gl::Enum type, const void* indices) override {
    draw_elements(mode, count, type, indices);  // §2.8: DrawElements with a promise about the indices
  }

  Outputs finish() override {
    bounds_ = machine_->bounds();
    features_ = machine_->draw_features();
    magnitudes_ = machine_->magnitudes();
    return machine_->finish();
  }
  ref::ErrorBounds bounds() const override { return bounds_; }
  std::vector<ref::Features> draw_features() const override { return features_; }
  ref::Magnitudes magnitudes() const override { return magnitudes_; }

 private:
  ref::Machine<S>& m() { return *machine_; }
  ref::ClientArray& slot(gl::Enum a) {
    return arrays_[a == gl::VERTEX_ARRAY ? 0 : a == gl::NORMAL_ARRAY ? 1 : a == gl::COLOR_ARRAY ? 2 : 3];
  }
  void set_pointer(gl::Enum a, int size, gl::Enum type, int stride, const void* p) {
    ref::ClientArray& c = slot(a);
    c.size = size, c.type = type, c.stride = stride, c.pointer = static_cast<const std::uint8_t*>(p);
  }
  static std::array<float, 6> floats(double a, double b, double c, double d, double e, double f) {
    return {float(a), float(b), float(c), float(d), float(e), float(f)};
  }
  ref::ClientArray arrays_[4];  // VERTEX, NORMAL, COLOR, SECONDARY_COLOR (§2.8, Table 6.6)
  RefOptions opt_;
  ref::simd::RunFn batch_ = nullptr;
  int threads_ = 1;
  std::optional<ref::Machine<S>> machine_;
  ref::ErrorBounds bounds_;
  std::vector<ref::Features> features_;
  ref::Magnitudes magnitudes_;
};

}  // namespace ff
