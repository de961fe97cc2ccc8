// GLContext: the Call -> GL dispatcher, feedback capture, image readback and state pinning.
// Every GL entry point is fetched through the platform's GetProcAddress, never linked directly:
// the binary links both libOSMesa and libGL, which export the same gl* symbols for different
// dispatch tables, so a direct call could land in the wrong library.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "harness/play/gl/gl_context.h"
#include "harness/play/sink.h"
#include "ref/glenum.h"

namespace ff {

// ---- ref/glenum.h must equal the GL headers, value by value. ----
#define FF_SAME_ENUM(name, value, kinds) \
  static_assert(gl::name == GL_##name, "ref/glenum.h: " #name " differs from <GL/gl.h>");
#define FF_SAME_ENUM_Y(ident, name, value, kinds) \
  static_assert(gl::ident == GL_##name, "ref/glenum.h: " #name " differs from <GL/gl.h>");
FF_GL_ENUMS(FF_SAME_ENUM, FF_SAME_ENUM_Y)
#undef FF_SAME_ENUM
#undef FF_SAME_ENUM_Y

namespace {

// ---- The GL entry points the player uses, fetched per context. ----
#define FF_GL_REQUIRED(X)                                                                                             \
  X(glEnable)                                                                                                         \
  X(glDisable)                                                                                                        \
  X(glLightfv)                                                                                                        \
  X(glLightModelfv)                                                                                                   \
  X(glLightModeli)                                                                                                    \
  X(glMaterialfv) X(glColorMaterial) X(glFrontFace) X(glCullFace) X(glShadeModel) X(glNormal3f) X(glColor4f)          \
      X(glVertex4f) X(glBegin) X(glEnd) X(glMatrixMode) X(glLoadIdentity) X(glLoadMatrixf) X(glMultMatrixf)           \
          X(glTranslatef) X(glRotatef) X(glScalef) X(glOrtho) X(glFrustum) X(glPushMatrix) X(glPopMatrix)             \
              X(glViewport) X(glScissor) X(glDepthRange) X(glClipPlane) X(glPointSize) X(glLineWidth) X(glClearColor) \
                  X(glClear) X(glGetError) X(glGetString) X(glGetIntegerv) X(glFinish) X(glFeedbackBuffer)            \
                      X(glRenderMode) X(glPassThrough) X(glBlendFunc) X(glEnableClientState) X(glDisableClientState)  \
                          X(glVertexPointer) X(glNormalPointer) X(glColorPointer) X(glArrayElement) X(glDrawArrays)   \
                              X(glDrawElements) X(glDrawRangeElements) X(glNewList) X(glEndList) X(glCallList)        \
                                  X(glPushAttrib) X(glPopAttrib) X(glPushClientAttrib) X(glPopClientAttrib)           \
                                      X(glBindBuffer) X(glBufferData) X(glDepthFunc) X(glDepthMask) X(glClearDepth)   \
                                          X(glPointParameterfv) X(glRasterPos4f) X(glGetFloatv) X(glGetBooleanv)      \
                                              X(glPolygonMode) X(glEdgeFlag) X(glLineStipple)
#define FF_GL_OPTIONAL(X) X(glSecondaryColor3f) X(glClampColor) X(glSecondaryColorPointer) X(glProvokingVertex)

struct GLFns {
#define FF_GL_MEMBER(name) decltype(&::name) name = nullptr;
  FF_GL_REQUIRED(FF_GL_MEMBER) FF_GL_OPTIONAL(FF_GL_MEMBER)
#undef FF_GL_MEMBER
};

GLFns load_gl(GLPlatform& p) {
  GLFns f;
#define FF_GL_LOAD(name) f.name = reinterpret_cast<decltype(f.name)>(p.proc(#name));
  FF_GL_REQUIRED(FF_GL_LOAD)
  FF_GL_OPTIONAL(FF_GL_LOAD)
#undef FF_GL_LOAD
#define FF_GL_CHECK(name) \
  if (!f.name) throw std::runtime_error("GL entry point " #name " not found");
  FF_GL_REQUIRED(FF_GL_CHECK)
#undef FF_GL_CHECK
  return f;
}

// Real GL as a Sink: each entry point 1:1 onto the context's GL (dispatch() decodes the calls).
class GLSink final : public Sink {
 public:
  explicit GLSink(const GLFns& gl) : gl_(gl) {}
  void enable(gl::Enum cap) override { gl_.glEnable(cap); }
  void disable(gl::Enum cap) override { gl_.glDisable(cap); }
  void lightfv(gl::Enum light, gl::Enum pname, const float* v) override { gl_.glLightfv(light, pname, v); }
  void light_modelfv(gl::Enum pname, const float* v) override { gl_.glLightModelfv(pname, v); }
  void light_modeli(gl::Enum pname, int value) override { gl_.glLightModeli(pname, value); }
  void materialfv(gl::Enum face, gl::Enum pname, const float* v) override { gl_.glMaterialfv(face, pname, v); }
  void color_material(gl::Enum face, gl::Enum mode) override { gl_.glColorMaterial(face, mode); }
  void front_face(gl::Enum mode) override { gl_.glFrontFace(mode); }
  void cull_face(gl::Enum mode) override { gl_.glCullFace(mode); }
  void shade_model(gl::Enum mode) override { gl_.glShadeModel(mode); }
  // Without the entry point the case's @requires makes it UNSUPPORTED; the call is dropped.
  void provoking_vertex(gl::Enum mode) override {
    if (gl_.glProvokingVertex) gl_.glProvokingVertex(mode);
  }
  void polygon_mode(gl::Enum face, gl::Enum mode) override { gl_.glPolygonMode(face, mode); }
  void edge_flag(bool flag) override { gl_.glEdgeFlag(flag ? GL_TRUE : GL_FALSE); }
  void line_stipple(int factor, unsigned pattern) override {
    gl_.glLineStipple(factor, static_cast<GLushort>(pattern));
  }
  void normal3f(float x, float y, float z) override { gl_.glNormal3f(x, y, z); }
  void color4f(float r, float g, float b, float a) override { gl_.glColor4f(r, g, b, a); }
  void secondary_color3f(float r, float g, float b) override {
    if (gl_.glSecondaryColor3f) gl_.glSecondaryColor3f(r, g, b);
  }
  void vertex4f(float x, float y, float z, float w) override { gl_.glVertex4f(x, y, z, w); }
  void raster_pos4f(float x, float y, float z, float w) override { gl_.glRasterPos4f(x, y, z, w); }
  void begin(gl::Enum mode) override { gl_.glBegin(mode); }
  void end() override { gl_.glEnd(); }
  void matrix_mode(gl::Enum mode) override { gl_.glMatrixMode(mode); }
  void load_identity() override { gl_.glLoadIdentity(); }
  void load_matrixf(const float* m) override { gl_.glLoadMatrixf(m); }
  void mult_matrixf(const float* m) override { gl_.glMultMatrixf(m); }
  void translatef(float x, float y, float z) override { gl_.glTranslatef(x, y, z); }
  void rotatef(float a, float x, float y, float z) override { gl_.glRotatef(a, x, y, z); }
  void scalef(float x, float y, float z) override { gl_.glScalef(x, y, z); }
  void ortho(double l, double r, double b, double t, double n, double f) override { gl_.glOrtho(l, r, b, t, n, f); }
  void frustum(double l, double r, double b, double t, double n, double f) override { gl_.glFrustum(l, r, b, t, n, f); }
  // gluLookAt without GLU: its rotation, then the eye's translation.
  void look_at(const float* v) override {
    const auto m = look_at_rotation(std::vector<float>(v, v + 9));
    gl_.glMultMatrixf(m.data());
    gl_.glTranslatef(-v[0], -v[1], -v[2]);
  }
  void push_matrix() override { gl_.glPushMatrix(); }
  void pop_matrix() override { gl_.glPopMatrix(); }
  void viewport(int x, int y, int w, int h) override { gl_.glViewport(x, y, w, h); }
  void scissor(int x, int y, int w, int h) override { gl_.glScissor(x, y, w, h); }
  void depth_range(double n, double f) override { gl_.glDepthRange(n, f); }
  void clip_plane(gl::Enum plane, const double* eq) override { gl_.glClipPlane(plane, eq); }
  void point_size(float size) override { gl_.glPointSize(size); }
  void line_width(float width) override { gl_.glLineWidth(width); }
  void clear_color(float r, float g, float b, float a) override { gl_.glClearColor(r, g, b, a); }
  void clear(gl::Enum mask) override { gl_.glClear(mask); }
  void blend_func(gl::Enum sfactor, gl::Enum dfactor) override { gl_.glBlendFunc(sfactor, dfactor); }
  void depth_func(gl::Enum func) override { gl_.glDepthFunc(func); }
  void depth_mask(bool flag) override { gl_.glDepthMask(flag ? GL_TRUE : GL_FALSE); }
  void clear_depth(double d) override { gl_.glClearDepth(d); }
  void point_parameterfv(gl::Enum pname, const float* v) override { gl_.glPointParameterfv(pname, v); }
  // Vertex arrays: the driver's own array paths (§2.8), never an expansion into immediate mode.
  void enable_client_state(gl::Enum a) override { gl_.glEnableClientState(a); }
  void disable_client_state(gl::Enum a) override { gl_.glDisableClientState(a); }
  void vertex_pointer(int size, gl::Enum type, int stride, const void* p) override {
    gl_.glVertexPointer(size, type, stride, p);
  }
  void normal_pointer(gl::Enum type, int stride, const void* p) override { gl_.glNormalPointer(type, stride, p); }
  void color_pointer(int size, gl::Enum type, int stride, const void* p) override {
    gl_.glColorPointer(size, type, stride, p);
  }
  void secondary_color_pointer(int size, gl::Enum type, int stride, const void* p) override {
    if (gl_.glSecondaryColorPointer) gl_.glSecondaryColorPointer(size, type, stride, p);
  }
  void array_element(int i) override { gl_.glArrayElement(i); }
  void draw_arrays(gl::Enum mode, int first, int count) override { gl_.glDrawArrays(mode, first, count); }
  void draw_elements(gl::Enum mode, int count, gl::Enum type, const void* indices) override {
    gl_.glDrawElements(mode, count, type, indices);
  }
  void draw_range_elements(gl::Enum mode, int start, int end, int count, gl::Enum type, const void* indices) override {
    gl_.glDrawRangeElements(mode, start, end, count, type, indices);
  }
  // Display lists, attribute stacks and buffer objects: the driver's own (a list is compiled and
  // called by the driver, never expanded here).
  void new_list(unsigned n, gl::Enum mode) override { gl_.glNewList(n, mode); }
  void end_list() override { gl_.glEndList(); }
  void call_list(unsigned n) override { gl_.glCallList(n); }
  void push_attrib(gl::Enum mask) override { gl_.glPushAttrib(mask); }
  void pop_attrib() override { gl_.glPopAttrib(); }
  void push_client_attrib(gl::Enum mask) override { gl_.glPushClientAttrib(mask); }
  void pop_client_attrib() override { gl_.glPopClientAttrib(); }
  void bind_buffer(gl::Enum target, unsigned buffer) override { gl_.glBindBuffer(target, buffer); }
  void buffer_data(gl::Enum target, long size, const void* data, gl::Enum usage) override {
    gl_.glBufferData(target, size, data, usage);
  }

 private:
  const GLFns& gl_;
};

// Reads every raised error flag (§2.5: several may be set; each glGetError clears one).
void drain_errors(const GLFns& gl, std::vector<std::uint32_t>* errors,
                  std::vector<std::pair<std::string, std::string>>* info, std::size_t callIndex, const Call& c) {
  for (int i = 0; i < 8; ++i) {
    const GLenum e = gl.glGetError();
    if (e == GL_NO_ERROR) return;
    if (!errors) continue;
    errors->push_back(e);
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", e);
    info->emplace_back("glError." + std::to_string(errors->size() - 1),
                       "call " + std::to_string(callIndex) + " (line " + std::to_string(c.line) + "): " + hex);
  }
}

// GL's initial state for a width x height window, minus what the suite pins off (dithering,
// multisampling and smoothing off unless a case asks), then a clear to (0,0,0,0).
void pin_state(const GLFns& gl, int width, int height) {
  for (GLenum cap : {GL_DITHER, GL_MULTISAMPLE, GL_LINE_SMOOTH, GL_POINT_SMOOTH, GL_POLYGON_SMOOTH}) gl.glDisable(cap);
  // GL 2.1 §3.10/§4.1: fragment colours are clamped to [0,1]. A float colour buffer would leave them
  // unclamped (ARB_color_buffer_float's FIXED_ONLY default), so ask for GL 2.1's behaviour explicitly.
  if (gl.glClampColor) gl.glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE);
  gl.glViewport(0, 0, width, height);
  gl.glScissor(0, 0, width, height);
  gl.glClearColor(0, 0, 0, 0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  while (gl.glGetError() != GL_NO_ERROR) {}
}

struct ErrorSink {
  std::vector<std::uint32_t>* errors = nullptr;
  std::vector<std::pair<std::string, std::string>>* info = nullptr;
  std::vector<RasterPosRecord>* raster = nullptr;  // the raster state after each RasterPos, when given
};

// §6.1.2 / Table 6.5: the five raster-position values the state tables list, as GL reports them.
RasterPosRecord query_raster_pos(const GLFns& gl) {
  RasterPosRecord r;
  GLboolean valid = GL_FALSE;
  GLfloat pos[4] = {0, 0, 0, 0}, color[4] = {0, 0, 0, 0}, secondary[4] = {0, 0, 0, 0}, distance = 0;
  gl.glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  gl.glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  gl.glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
  gl.glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, secondary);
  gl.glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &distance);
  r.valid = valid == GL_TRUE;
  for (int k = 0; k < 4; ++k) r.pos[k] = pos[k], r.color[k] = color[k], r.secondary[k] = secondary[k];
  r.distance = distance;
  return r;
}

// Plays the calls; with markDraws, a glPassThrough(-1) ("the next draw") precedes each Begin and
// array draw so feedback tells which draw produced which primitive. Inside NewList the marker is
// compiled into the list with the draw, so a list's draws are counted each time it runs, as the
// reference counts them. glGetError after every call outside Begin/End.
void replay(const GLFns& gl, const std::vector<Call>& calls, bool markDraws, ErrorSink sink) {
  GLSink glSink(gl);
  bool inBegin = false;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    const Call& c = calls[i];
    const bool arrayDraw = c.op == Op::DrawArrays || c.op == Op::DrawElements || c.op == Op::DrawRangeElements;
    if ((c.op == Op::Begin || arrayDraw) && !inBegin) {  // each is one draw, as the reference counts them
      if (markDraws) gl.glPassThrough(-1.0f);
      inBegin = c.op == Op::Begin;
    }
    dispatch(c, glSink);
    if (c.op == Op::RasterPos && sink.raster) sink.raster->push_back(query_raster_pos(gl));
    if (c.op == Op::End) inBegin = false;
    if (!inBegin) drain_errors(gl, sink.errors, sink.info, i, c);
  }
}

std::string gl_string(const GLFns& gl, GLenum name) {
  const GLubyte* s = gl.glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

std::string gl_int(const GLFns& gl, GLenum name) {
  GLint v = -1;
  gl.glGetIntegerv(name, &v);
  while (gl.glGetError() != GL_NO_ERROR) {}
  return std::to_string(v);
}

// "4.5 (Compatibility Profile) Mesa 22.3.6" -> "22.3.6"; "" when the string names no Mesa.
std::string mesa_version(const std::string& version) {
  const auto at = version.find("Mesa ");
  if (at == std::string::npos) return "";
  const auto end = version.find(' ', at + 5);
  return version.substr(at + 5, end == std::string::npos ? std::string::npos : end - at - 5);
}

class GLContext final : public Context {
 public:
  GLContext(BackendSpec spec, std::unique_ptr<GLPlatform> platform)
      : spec_(std::move(spec)), platform_(std::move(platform)) {
    platform_->create_fresh(1, 1);
    load_gl(*platform_);  // fails early if the context lacks an entry point
  }
  void begin_scene(int width, int height) override {
    width_ = width;
    height_ = height;
    feedbackType_ = 0;  // a long-lived worker's next scene asks again (Context::feedback_type)
    calls_.clear();
  }
  void feedback_type(gl::Enum type) override { feedbackType_ = type; }
  void call(const Call& c) override { calls_.push_back(c); }
  Outputs finish() override {
    Outputs out;
    out.primitives = parse_feedback(feedback_pass(GL_4D_COLOR_TEXTURE));
    if (feedbackType_) {
      out.feedbackType = feedbackType_;
      out.feedback = feedback_pass(feedbackType_);
    }
    render_pass(out);
    return out;
  }

 private:
  GLFns fresh_context() {
    platform_->create_fresh(width_, height_);
    GLFns gl = load_gl(*platform_);
    pin_state(gl, width_, height_);
    return gl;
  }

  // Pass 1 (§5.3): feedback mode of `type`; grows the buffer and replays again on overflow.
  std::vector<float> feedback_pass(GLenum type) {
    std::size_t size = 4096 + 8 * calls_.size();  // a guess; each overflow quadruples it
    for (;;) {
      GLFns gl = fresh_context();
      std::vector<GLfloat> buf(size);
      gl.glFeedbackBuffer(static_cast<GLsizei>(size), type, buf.data());
      gl.glRenderMode(GL_FEEDBACK);
      replay(gl, calls_, true, {});
      const GLint n = gl.glRenderMode(GL_RENDER);
      if (n >= 0) {
        buf.resize(static_cast<std::size_t>(n));
        return buf;
      }
      if (size >= (std::size_t{1} << 28)) throw std::runtime_error("feedback buffer overflow beyond 2^28 floats");
      size *= 4;
    }
  }

  // Pass 2: normal rendering, errors recorded, image read back after glFinish.
  void render_pass(Outputs& out) {
    GLFns gl = fresh_context();
    replay(gl, calls_, false, {&out.glErrors, &out.info, &out.rasterPos});
    gl.glFinish();
    out.image.width = width_;
    out.image.height = height_;
    out.image.rgba.assign(static_cast<std::size_t>(width_) * height_ * 4, 0.f);
    platform_->read_rgba_float(out.image.rgba.data());
    add_info(gl, out);
  }

  void add_info(const GLFns& gl, Outputs& out) const {
    auto& info = out.info;
    info.emplace_back("backend", spec_.label());
    info.emplace_back("GL_RENDERER", gl_string(gl, GL_RENDERER));
    info.emplace_back("GL_VERSION", gl_string(gl, GL_VERSION));
    info.emplace_back("GL_VENDOR", gl_string(gl, GL_VENDOR));
    info.emplace_back("GL_SUBPIXEL_BITS", gl_int(gl, GL_SUBPIXEL_BITS));
    // The extensions, for @requires (the judge reads them; results do not keep the long string).
    info.emplace_back("GL_EXTENSIONS", gl_string(gl, GL_EXTENSIONS));
    // Table 2.12's implementation-dependent quads rule (the reference models FALSE, ref/assembly.h).
    info.emplace_back("GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION",
                      gl_int(gl, GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION));
    info.emplace_back("GL_RED_BITS", gl_int(gl, GL_RED_BITS));
    info.emplace_back("GL_GREEN_BITS", gl_int(gl, GL_GREEN_BITS));
    info.emplace_back("GL_BLUE_BITS", gl_int(gl, GL_BLUE_BITS));
    info.emplace_back("GL_ALPHA_BITS", gl_int(gl, GL_ALPHA_BITS));
    info.emplace_back("GL_DEPTH_BITS", gl_int(gl, GL_DEPTH_BITS));
    const std::string mesa = mesa_version(gl_string(gl, GL_VERSION));
    if (!mesa.empty()) info.emplace_back("mesa.version", mesa);
    for (const char* var : {"LIBGL_ALWAYS_SOFTWARE", "GALLIUM_DRIVER", "EGL_PLATFORM", "LP_NUM_THREADS", "LP_PERF",
                            "DRAW_USE_LLVM", "MESA_MVP_DP4"}) {
      const char* v = std::getenv(var);
      info.emplace_back(std::string("env.") + var, v ? v : "<unset>");
    }
    for (auto& kv : platform_->info()) info.push_back(kv);
  }

  BackendSpec spec_;
  std::unique_ptr<GLPlatform> platform_;
  int width_ = 64, height_ = 64;
  GLenum feedbackType_ = 0;
  std::vector<Call> calls_;
};

// A feedback vertex in GL_4D_COLOR_TEXTURE: 4 coordinates + 4 colour + 4 texture values (Table 5.2).
constexpr std::size_t kFeedbackVertexFloats = 12;

OutVertex feedback_vertex(const float* f) {
  OutVertex v;
  v.x = f[0];
  v.y = f[1];
  v.z = f[2];
  v.w = f[3];
  for (int i = 0; i < 4; ++i) v.color[i] = f[4 + i];
  return v;  // f[8..11] = s t r q, ignored; secondary colour is not fed back (stays 0)
}

class FeedbackReader {
 public:
  FeedbackReader(const float* b, std::size_t n) : b_(b), n_(n) {}
  bool done() const { return pos_ >= n_; }
  float next() {
    need(1);
    return b_[pos_++];
  }
  OutVertex vertex() {
    need(kFeedbackVertexFloats);
    OutVertex v = feedback_vertex(b_ + pos_);
    pos_ += kFeedbackVertexFloats;
    return v;
  }

 private:
  void need(std::size_t k) const {
    if (n_ - pos_ < k) throw std::runtime_error("feedback block cut short at entry " + std::to_string(pos_));
  }
  const float* b_;
  std::size_t n_, pos_ = 0;
};

}  // namespace

std::vector<OutPrimitive> parse_feedback(const std::vector<float>& buf) {
  return parse_feedback(buf.data(), buf.size());
}

std::vector<OutPrimitive> parse_feedback(const float* buf, std::size_t count) {
  std::vector<OutPrimitive> prims;
  FeedbackReader r(buf, count);
  int draw = 0, next = 0;  // a marker k >= 0 names draw k; a negative one the draw after the last
  auto emit = [&](PrimKind k, std::size_t nv) {
    OutPrimitive p{k, {}, draw};
    for (std::size_t i = 0; i < nv; ++i) p.v.push_back(r.vertex());
    prims.push_back(std::move(p));
  };
  while (!r.done()) {
    const float token = r.next();
    if (token == GL_PASS_THROUGH_TOKEN) {
      const float k = r.next();
      draw = k >= 0 ? static_cast<int>(k) : next;
      next = draw + 1;
    } else if (token == GL_POINT_TOKEN)
      emit(PrimKind::Point, 1);
    else if (token == GL_LINE_TOKEN)
      emit(PrimKind::Line, 2);
    else if (token == GL_LINE_RESET_TOKEN)
      emit(PrimKind::LineReset, 2);
    else if (token == GL_POLYGON_TOKEN) {
      const float n = r.next();
      if (!(n >= 0 && n <= 1e6f) || n != std::floor(n))
        throw std::runtime_error("bad polygon vertex count in feedback");
      emit(PrimKind::Polygon, static_cast<std::size_t>(n));
    } else if (token == GL_BITMAP_TOKEN || token == GL_DRAW_PIXEL_TOKEN || token == GL_COPY_PIXEL_TOKEN) {
      r.vertex();  // raster-position blocks: not produced by the suite's calls; skipped
    } else {
      throw std::runtime_error("unknown feedback token " + std::to_string(token));
    }
  }
  return prims;
}

std::array<float, 16> look_at_rotation(const std::vector<float>& v) {
  auto at = [&](std::size_t i) { return i < v.size() ? double(v[i]) : 0.0; };
  auto normalize = [](std::array<double, 3> a) {
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);  // 0 -> NaN/Inf, as GLU
    return std::array<double, 3>{a[0] / n, a[1] / n, a[2] / n};
  };
  auto cross = [](std::array<double, 3> a, std::array<double, 3> b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const auto f = normalize({at(3) - at(0), at(4) - at(1), at(5) - at(2)});
  const auto up = normalize({at(6), at(7), at(8)});
  const auto s = normalize(cross(f, up));
  const auto u = cross(s, f);
  std::array<float, 16> m{};  // column-major: m[col*4 + row]; rows s, u, -f, (0 0 0 1)
  for (int c = 0; c < 3; ++c) {
    m[c * 4 + 0] = static_cast<float>(s[c]);
    m[c * 4 + 1] = static_cast<float>(u[c]);
    m[c * 4 + 2] = static_cast<float>(-f[c]);
  }
  m[15] = 1;
  return m;
}

std::unique_ptr<Context> make_gl_context(const BackendSpec& spec) {
  std::unique_ptr<GLPlatform> p;
  if (spec.name == "osmesa")
    p = make_osmesa_platform(spec);
  else if (spec.name == "egl")
    p = make_egl_platform(spec);
  else
    throw std::runtime_error("unsupported: no GL backend named '" + spec.name + "'");
  return std::make_unique<GLContext>(spec, std::move(p));
}

}  // namespace ff
