// RefContext<S>: dispatches parsed calls to ref::Machine<S>. Included by the per-tier .cpp files only.
#pragma once
#include <optional>

#include "harness/play/ref_context.h"
#include "ref/machine.h"

namespace ff {

template <class S> class RefContextT final : public RefContext {
 public:
  explicit RefContextT(const RefOptions& o, ref::simd::RunFn batch = nullptr, int threads = 1)
      : opt_(o), batch_(batch), threads_(threads) {}

  void begin_scene(int w, int h) override {
    machine_.emplace(w, h, ref::MachineOptions{opt_.variants, opt_.specialised, batch_, threads_});
  }

  void call(const Call& c) override {
    ref::Machine<S>& m = *machine_;
    // The batch tier's pending vertices are lit with the state they were given under: flush before
    // anything but a vertex attribute (a colour too, while colour material makes it a material change).
    if (batch_ && !(c.op == Op::Vertex || c.op == Op::Normal || c.op == Op::SecondaryColor ||
                    (c.op == Op::Color && !m.lighting().colorMaterial.enabled)))
      m.flush_batch();
    const float* v = c.v.data();
    auto e = [&](size_t i) { return i < c.e.size() ? c.e[i] : gl::Enum(0); };
    auto f = [&](size_t i, float def) { return i < c.v.size() ? c.v[i] : def; };
    float pad[16] = {0, 0, 0, 1};   // GL pads 3-value colours with alpha 1
    switch (c.op) {
      case Op::Enable: m.enable(e(0), true); break;
      case Op::Disable: m.enable(e(0), false); break;
      case Op::Light: m.light(e(0), e(1), padded(c, pad)); break;
      case Op::LightModel: m.light_model(e(0), padded(c, pad), e(1)); break;
      case Op::Material: m.material(e(0), e(1), padded(c, pad)); break;
      case Op::ColorMaterial: m.color_material(e(0), e(1)); break;
      case Op::FrontFace: m.front_face(e(0)); break;
      case Op::CullFace: m.cull_face(e(0)); break;
      case Op::ShadeModel: m.shade_model(e(0)); break;
      case Op::Normal: m.normal(f(0, 0), f(1, 0), f(2, 1)); break;
      case Op::Color: m.color(f(0, 1), f(1, 1), f(2, 1), f(3, 1)); break;
      case Op::SecondaryColor: m.secondary_color(f(0, 0), f(1, 0), f(2, 0)); break;
      case Op::Vertex: m.vertex(f(0, 0), f(1, 0), f(2, 0), f(3, 1)); break;
      case Op::Begin: m.begin(e(0)); break;
      case Op::End: m.end(); break;
      case Op::MatrixMode: m.matrix_mode(e(0)); break;
      case Op::LoadIdentity: m.load_identity(); break;
      case Op::LoadMatrix: m.load_matrix(v); break;
      case Op::MultMatrix: m.mult_matrix(v); break;
      case Op::Translate: m.translate(f(0, 0), f(1, 0), f(2, 0)); break;
      case Op::Rotate: m.rotate(f(0, 0), f(1, 0), f(2, 0), f(3, 1)); break;
      case Op::Scale: m.scale(f(0, 1), f(1, 1), f(2, 1)); break;
      case Op::Ortho: m.ortho(v); break;
      case Op::Frustum: m.frustum(v); break;
      case Op::LookAt: m.look_at(v); break;
      case Op::PushMatrix: m.push_matrix(); break;
      case Op::PopMatrix: m.pop_matrix(); break;
      case Op::Viewport: m.viewport(gl_int(f(0, 0)), gl_int(f(1, 0)), gl_int(f(2, 0)), gl_int(f(3, 0))); break;
      case Op::Scissor: m.scissor(gl_int(f(0, 0)), gl_int(f(1, 0)), gl_int(f(2, 0)), gl_int(f(3, 0))); break;
      case Op::DepthRange: m.depth_range(f(0, 0), f(1, 1)); break;
      case Op::ClipPlane: m.clip_plane(e(0), padded(c, pad)); break;
      case Op::PointSize: m.point_size(f(0, 1)); break;
      case Op::LineWidth: m.line_width(f(0, 1)); break;
      case Op::ClearColor: m.clear_color(padded(c, pad)); break;
      case Op::Clear: m.clear(); break;
      case Op::BlendFunc: m.blend_func(e(0), e(1)); break;
    }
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
  // A GLint argument held as float: truncated toward zero, saturated to the int range, NaN -> 0
  // (int(NaN) or int(1e38) would be undefined behaviour; the parser only admits |n| <= 2^24).
  static int gl_int(float v) {
    if (!(v == v)) return 0;
    if (v >= 2147483520.0f) return 2147483520;   // largest float below 2^31
    if (v <= -2147483648.0f) return -2147483647 - 1;
    return static_cast<int>(v);
  }
  static const float* padded(const Call& c, float* pad) {
    for (size_t i = 0; i < c.v.size() && i < 16; ++i) pad[i] = c.v[i];
    return pad;
  }
  RefOptions opt_;
  ref::simd::RunFn batch_ = nullptr;
  int threads_ = 1;
  std::optional<ref::Machine<S>> machine_;
  ref::ErrorBounds bounds_;
  std::vector<ref::Features> features_;
  ref::Magnitudes magnitudes_;
};

}  // namespace ff
