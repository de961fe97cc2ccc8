// RefContext<S>: the reference as a Sink; dispatch() plays each call onto ref::Machine<S>.
// Included by the per-tier .cpp files only.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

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
    client_ = {};
    clientStack_.clear();
    buffers_.clear();
    lists_.clear();
    compiling_ = {};
    listDepth_ = 0;
  }

  // §5.4: between NewList and EndList a command is compiled into the list (and, for
  // COMPILE_AND_EXECUTE, executed as well), except those executed at once (client state, buffer
  // objects, list definition itself); an array draw is compiled as the vertices it reads now.
  void call(const Call& c) override {
    if (compiling_.name != 0 && compiled(c.op)) {
      if (c.op == Op::ArrayElement || c.op == Op::DrawArrays || c.op == Op::DrawElements ||
          c.op == Op::DrawRangeElements) {
        record_ = &compiling_.body;
        dispatch(c, *this);
        record_ = nullptr;
      } else {
        compiling_.body.push_back(c);
      }
      if (!compiling_.execute) return;
    }
    execute(c);
  }

  void execute(const Call& c) {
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
  void raster_pos4f(float x, float y, float z, float w) override { m().raster_pos(x, y, z, w); }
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
  void clear(gl::Enum mask) override { m().clear(mask); }
  void blend_func(gl::Enum sfactor, gl::Enum dfactor) override { m().blend_func(sfactor, dfactor); }
  void depth_func(gl::Enum func) override { m().depth_func(func); }
  void depth_mask(bool flag) override { m().depth_mask(flag); }
  void clear_depth(double d) override { m().clear_depth(d); }
  void point_parameterfv(gl::Enum pname, const float* v) override { m().point_parameter(pname, v); }

  // ---- vertex arrays (§2.8): ArrayElement as the per-vertex calls it stands for; DrawArrays and
  // DrawElements as Begin, one ArrayElement per element, End (their definition in §2.8) ----
  void enable_client_state(gl::Enum a) override { client_.arrays[slot_index(a)].enabled = true; }
  void disable_client_state(gl::Enum a) override { client_.arrays[slot_index(a)].enabled = false; }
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
    resolve_buffers();
    const ref::ClientArray* arrays = client_.arrays;
    auto get = [&](const ref::ClientArray& a, int k, bool normalized) {
      return static_cast<float>(ref::component(a.type, a.element(i) + k * ref::component_bytes(a.type), normalized));
    };
    const ref::ClientArray &n = arrays[1], &c = arrays[2], &sc = arrays[3], &v = arrays[0];
    if (n.enabled) put(Op::Normal, get(n, 0, true), get(n, 1, true), get(n, 2, true), 0);
    if (c.enabled) put(Op::Color, get(c, 0, true), get(c, 1, true), get(c, 2, true), c.size == 4 ? get(c, 3, true) : 1);
    if (sc.enabled) put(Op::SecondaryColor, get(sc, 0, true), get(sc, 1, true), get(sc, 2, true), 0);
    if (v.enabled)
      put(Op::Vertex, get(v, 0, false), get(v, 1, false), v.size >= 3 ? get(v, 2, false) : 0.0f,
          v.size == 4 ? get(v, 3, false) : 1.0f);
  }
  void draw_arrays(gl::Enum mode, int first, int count) override {
    put_begin(mode);
    for (int i = 0; i < count; ++i) array_element(first + i);
    put_end();
  }
  // §2.9.1: with a buffer bound to ELEMENT_ARRAY_BUFFER, `indices` is a byte offset into it.
  void draw_elements(gl::Enum mode, int count, gl::Enum type, const void* indices) override {
    const auto* p = static_cast<const std::uint8_t*>(indices);
    if (client_.bound[1] != 0) p = buffer_data_of(client_.bound[1]) + reinterpret_cast<std::uintptr_t>(indices);
    put_begin(mode);
    for (int k = 0; k < count; ++k)
      array_element(static_cast<int>(ref::component(type, p + k * ref::component_bytes(type), false)));
    put_end();
  }
  void draw_range_elements(gl::Enum mode, int, int, int count, gl::Enum type, const void* indices) override {
    draw_elements(mode, count, type, indices);  // §2.8: DrawElements with a promise about the indices
  }

  // ---- display lists (§5.4): recorded calls, replayed by CallList ----
  void new_list(unsigned n, gl::Enum mode) override {
    if (n == 0) return m().gl_error(gl::INVALID_VALUE);
    if (compiling_.name != 0) return m().gl_error(gl::INVALID_OPERATION);
    compiling_ = {n, mode == gl::COMPILE_AND_EXECUTE, {}};
  }
  void end_list() override {
    if (compiling_.name == 0) return m().gl_error(gl::INVALID_OPERATION);
    lists_[compiling_.name] = std::move(compiling_.body);  // replaces a list of that name
    compiling_ = {};
  }
  // An undefined list does nothing; calls nested deeper than MAX_LIST_NESTING are ignored.
  void call_list(unsigned n) override {
    const auto it = lists_.find(n);
    if (it == lists_.end() || listDepth_ >= gl::kMaxListNesting) return;
    const std::vector<Call> body = it->second;
    ++listDepth_;
    for (const Call& c : body) execute(c);
    --listDepth_;
  }

  // ---- attribute stacks (§6.1.14): the server's in ref/attrib_stack.h; the client's here ----
  void push_attrib(gl::Enum mask) override { m().push_attrib(mask); }
  void pop_attrib() override { m().pop_attrib(); }
  // CLIENT_VERTEX_ARRAY_BIT (the only client group the suite models) saves the arrays' enables and
  // pointers, their buffer bindings and both buffer targets' bindings (Table 6.8).
  void push_client_attrib(gl::Enum) override {
    if (clientStack_.size() >= static_cast<std::size_t>(gl::kClientAttribStackDepth))
      return m().gl_error(gl::STACK_OVERFLOW);
    clientStack_.push_back(client_);
  }
  void pop_client_attrib() override {
    if (clientStack_.empty()) return m().gl_error(gl::STACK_UNDERFLOW);
    client_ = clientStack_.back();
    clientStack_.pop_back();
  }

  // ---- buffer objects (§2.9): BindBuffer of an unused name creates the buffer ----
  void bind_buffer(gl::Enum target, unsigned b) override { client_.bound[target == gl::ARRAY_BUFFER ? 0 : 1] = b; }
  void buffer_data(gl::Enum target, long size, const void* data, gl::Enum) override {
    const unsigned b = client_.bound[target == gl::ARRAY_BUFFER ? 0 : 1];
    if (b == 0) return m().gl_error(gl::INVALID_OPERATION);
    const auto* p = static_cast<const std::uint8_t*>(data);
    buffers_[b] = std::make_shared<std::vector<std::uint8_t>>(p, p + size);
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
  static int slot_index(gl::Enum a) {
    return a == gl::VERTEX_ARRAY ? 0 : a == gl::NORMAL_ARRAY ? 1 : a == gl::COLOR_ARRAY ? 2 : 3;
  }
  // §2.9.1: a pointer given while a buffer is bound to ARRAY_BUFFER is an offset into that buffer,
  // which the array keeps (its ARRAY_BUFFER_BINDING) whatever is bound later.
  void set_pointer(gl::Enum a, int size, gl::Enum type, int stride, const void* p) {
    const int k = slot_index(a);
    ref::ClientArray& c = client_.arrays[k];
    c.size = size, c.type = type, c.stride = stride, c.pointer = static_cast<const std::uint8_t*>(p);
    client_.buffer[k] = client_.bound[0];
    client_.offset[k] = reinterpret_cast<std::uintptr_t>(p);
  }
  const std::uint8_t* buffer_data_of(unsigned b) const {
    const auto it = buffers_.find(b);
    static const std::vector<std::uint8_t> none(64, 0);  // a buffer without data (the parser refuses reads)
    return it == buffers_.end() ? none.data() : it->second->data();
  }
  // Buffer-backed pointers point into the buffer's current data store (BufferData may replace it).
  void resolve_buffers() {
    for (int k = 0; k < 4; ++k)
      if (client_.buffer[k] != 0) client_.arrays[k].pointer = buffer_data_of(client_.buffer[k]) + client_.offset[k];
  }
  // The per-vertex calls an array draw stands for: to the machine, or into the list being compiled.
  void put(Op op, float a, float b, float c, float d) {
    if (record_) {
      Call k;
      k.op = op;
      k.v = op == Op::Normal || op == Op::SecondaryColor ? std::vector<float>{a, b, c} : std::vector<float>{a, b, c, d};
      return record_->push_back(std::move(k));
    }
    if (op == Op::Normal) m().normal(a, b, c);
    if (op == Op::Color) m().color(a, b, c, d);
    if (op == Op::SecondaryColor) m().secondary_color(a, b, c);
    if (op == Op::Vertex) m().vertex(a, b, c, d);
  }
  void put_begin(gl::Enum mode) {
    if (!record_) return m().begin(mode);
    Call k;
    k.op = Op::Begin;
    k.e = {mode};
    record_->push_back(std::move(k));
  }
  void put_end() {
    if (!record_) return m().end();
    Call k;
    k.op = Op::End;
    record_->push_back(std::move(k));
  }
  // §5.4's commands that are executed at once even while a list is being defined.
  static bool compiled(Op op) {
    switch (op) {
      case Op::NewList:
      case Op::EndList:
      case Op::EnableClientState:
      case Op::DisableClientState:
      case Op::VertexPointer:
      case Op::NormalPointer:
      case Op::ColorPointer:
      case Op::SecondaryColorPointer:
      case Op::PushClientAttrib:
      case Op::PopClientAttrib:
      case Op::BindBuffer:
      case Op::BufferData: return false;
      default: return true;
    }
  }
  static std::array<float, 6> floats(double a, double b, double c, double d, double e, double f) {
    return {float(a), float(b), float(c), float(d), float(e), float(f)};
  }
  struct ClientState {              // what CLIENT_VERTEX_ARRAY_BIT saves (Tables 6.6–6.8)
    ref::ClientArray arrays[4];     // VERTEX, NORMAL, COLOR, SECONDARY_COLOR (§2.8)
    unsigned buffer[4] = {};        // each array's buffer binding (0: client memory)
    std::uintptr_t offset[4] = {};  // its byte offset into that buffer
    unsigned bound[2] = {};         // ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER bindings
  } client_;
  std::vector<ClientState> clientStack_;
  std::map<unsigned, std::shared_ptr<const std::vector<std::uint8_t>>> buffers_;
  std::map<unsigned, std::vector<Call>> lists_;
  struct Compiling {
    unsigned name = 0;  // 0: no list is being defined
    bool execute = false;
    std::vector<Call> body;
  } compiling_;
  std::vector<Call>* record_ = nullptr;  // set while an array draw is compiled into a list
  int listDepth_ = 0;
  RefOptions opt_;
  ref::simd::RunFn batch_ = nullptr;
  int threads_ = 1;
  std::optional<ref::Machine<S>> machine_;
  ref::ErrorBounds bounds_;
  std::vector<ref::Features> features_;
  ref::Magnitudes magnitudes_;
};

}  // namespace ff
