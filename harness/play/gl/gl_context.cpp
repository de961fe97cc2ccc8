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
#include "ref/glenum.h"

namespace ff {

// ---- ref/glenum.h must equal the GL headers, value by value. ----
#define FF_SAME_ENUM(name) static_assert(gl::name == GL_##name, "ref/glenum.h: " #name " differs from <GL/gl.h>");
FF_SAME_ENUM(POINTS) FF_SAME_ENUM(LINES) FF_SAME_ENUM(LINE_LOOP) FF_SAME_ENUM(LINE_STRIP)
FF_SAME_ENUM(TRIANGLES) FF_SAME_ENUM(TRIANGLE_STRIP) FF_SAME_ENUM(TRIANGLE_FAN) FF_SAME_ENUM(QUADS)
FF_SAME_ENUM(QUAD_STRIP) FF_SAME_ENUM(POLYGON)
FF_SAME_ENUM(FRONT) FF_SAME_ENUM(BACK) FF_SAME_ENUM(FRONT_AND_BACK) FF_SAME_ENUM(CW) FF_SAME_ENUM(CCW)
FF_SAME_ENUM(POINT_SMOOTH) FF_SAME_ENUM(LINE_SMOOTH) FF_SAME_ENUM(LINE_STIPPLE) FF_SAME_ENUM(POLYGON_SMOOTH)
FF_SAME_ENUM(CULL_FACE) FF_SAME_ENUM(LIGHTING) FF_SAME_ENUM(COLOR_MATERIAL) FF_SAME_ENUM(DEPTH_TEST)
FF_SAME_ENUM(NORMALIZE) FF_SAME_ENUM(DITHER) FF_SAME_ENUM(BLEND) FF_SAME_ENUM(SCISSOR_TEST)
FF_SAME_ENUM(RESCALE_NORMAL) FF_SAME_ENUM(MULTISAMPLE) FF_SAME_ENUM(COLOR_SUM)
FF_SAME_ENUM(CLIP_PLANE0) FF_SAME_ENUM(LIGHT0)
FF_SAME_ENUM(LIGHT_MODEL_LOCAL_VIEWER) FF_SAME_ENUM(LIGHT_MODEL_TWO_SIDE) FF_SAME_ENUM(LIGHT_MODEL_AMBIENT)
FF_SAME_ENUM(LIGHT_MODEL_COLOR_CONTROL) FF_SAME_ENUM(SINGLE_COLOR) FF_SAME_ENUM(SEPARATE_SPECULAR_COLOR)
FF_SAME_ENUM(AMBIENT) FF_SAME_ENUM(DIFFUSE) FF_SAME_ENUM(SPECULAR) FF_SAME_ENUM(POSITION)
FF_SAME_ENUM(SPOT_DIRECTION) FF_SAME_ENUM(SPOT_EXPONENT) FF_SAME_ENUM(SPOT_CUTOFF)
FF_SAME_ENUM(CONSTANT_ATTENUATION) FF_SAME_ENUM(LINEAR_ATTENUATION) FF_SAME_ENUM(QUADRATIC_ATTENUATION)
FF_SAME_ENUM(EMISSION) FF_SAME_ENUM(SHININESS) FF_SAME_ENUM(AMBIENT_AND_DIFFUSE)
FF_SAME_ENUM(MODELVIEW) FF_SAME_ENUM(PROJECTION) FF_SAME_ENUM(TEXTURE) FF_SAME_ENUM(FLAT) FF_SAME_ENUM(SMOOTH)
FF_SAME_ENUM(NO_ERROR) FF_SAME_ENUM(INVALID_ENUM) FF_SAME_ENUM(INVALID_VALUE) FF_SAME_ENUM(INVALID_OPERATION)
FF_SAME_ENUM(STACK_OVERFLOW) FF_SAME_ENUM(STACK_UNDERFLOW)
FF_SAME_ENUM(RENDER) FF_SAME_ENUM(FEEDBACK) FF_SAME_ENUM(PASS_THROUGH_TOKEN) FF_SAME_ENUM(POINT_TOKEN)
FF_SAME_ENUM(LINE_TOKEN) FF_SAME_ENUM(POLYGON_TOKEN) FF_SAME_ENUM(BITMAP_TOKEN) FF_SAME_ENUM(DRAW_PIXEL_TOKEN)
FF_SAME_ENUM(COPY_PIXEL_TOKEN) FF_SAME_ENUM(LINE_RESET_TOKEN)
FF_SAME_ENUM(ZERO) FF_SAME_ENUM(ONE) FF_SAME_ENUM(SRC_ALPHA) FF_SAME_ENUM(ONE_MINUS_SRC_ALPHA) FF_SAME_ENUM(FUNC_ADD)
FF_SAME_ENUM(SUBPIXEL_BITS) FF_SAME_ENUM(MAX_LIGHTS) FF_SAME_ENUM(CLAMP_VERTEX_COLOR)
#undef FF_SAME_ENUM
static_assert(gl::FB_4D_COLOR_TEXTURE == GL_4D_COLOR_TEXTURE, "ref/glenum.h: FB_4D_COLOR_TEXTURE");

namespace {

// ---- The GL entry points the player uses, fetched per context. ----
#define FF_GL_REQUIRED(X)                                                                          \
  X(glEnable) X(glDisable) X(glLightfv) X(glLightModelfv) X(glLightModeli) X(glMaterialfv)         \
  X(glColorMaterial) X(glFrontFace) X(glCullFace) X(glShadeModel) X(glNormal3f) X(glColor4f)       \
  X(glVertex4f) X(glBegin) X(glEnd) X(glMatrixMode) X(glLoadIdentity) X(glLoadMatrixf)             \
  X(glMultMatrixf) X(glTranslatef) X(glRotatef) X(glScalef) X(glOrtho) X(glFrustum)               \
  X(glPushMatrix) X(glPopMatrix) X(glViewport) X(glScissor) X(glDepthRange) X(glClipPlane)         \
  X(glPointSize) X(glLineWidth) X(glClearColor) X(glClear) X(glGetError) X(glGetString)            \
  X(glGetIntegerv) X(glFinish) X(glFeedbackBuffer) X(glRenderMode) X(glPassThrough) X(glBlendFunc)
#define FF_GL_OPTIONAL(X) X(glSecondaryColor3f) X(glClampColor)

struct GLFns {
#define FF_GL_MEMBER(name) decltype(&::name) name = nullptr;
  FF_GL_REQUIRED(FF_GL_MEMBER) FF_GL_OPTIONAL(FF_GL_MEMBER)
#undef FF_GL_MEMBER
};

GLFns load_gl(GLPlatform& p) {
  GLFns f;
#define FF_GL_LOAD(name) f.name = reinterpret_cast<decltype(f.name)>(p.proc(#name));
  FF_GL_REQUIRED(FF_GL_LOAD) FF_GL_OPTIONAL(FF_GL_LOAD)
#undef FF_GL_LOAD
#define FF_GL_CHECK(name) \
  if (!f.name) throw std::runtime_error("GL entry point " #name " not found");
  FF_GL_REQUIRED(FF_GL_CHECK)
#undef FF_GL_CHECK
  return f;
}

// glLight*/glMaterial*/glLightModel* read up to four values; unused slots are 0, and a colour given
// as RGB gets alpha 1 (the initial alpha of every colour parameter, Table 2.11).
std::array<GLfloat, 4> padded(const std::vector<float>& v, bool isColour) {
  std::array<GLfloat, 4> a{0, 0, 0, 0};
  for (std::size_t i = 0; i < v.size() && i < 4; ++i) a[i] = v[i];
  if (isColour && v.size() == 3) a[3] = 1;
  return a;
}

bool is_colour_pname(GLenum p) {
  return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION ||
         p == GL_AMBIENT_AND_DIFFUSE || p == GL_LIGHT_MODEL_AMBIENT;
}

float arg(const Call& c, std::size_t i, float dflt) { return i < c.v.size() ? c.v[i] : dflt; }
GLenum en(const Call& c, std::size_t i) { return i < c.e.size() ? c.e[i] : 0; }

void light_model(const GLFns& gl, const Call& c) {
  // LightModel COLOR_CONTROL SEPARATE_SPECULAR_COLOR arrives as two enums; the rest as values.
  if (c.e.size() >= 2) { gl.glLightModeli(c.e[0], static_cast<GLint>(c.e[1])); return; }
  const auto a = padded(c.v, is_colour_pname(en(c, 0)));
  gl.glLightModelfv(en(c, 0), a.data());
}

GLbitfield clear_mask(const Call& c) {
  GLbitfield m = 0;
  for (gl::Enum e : c.e) m |= e;
  if (m == 0 && !c.v.empty()) m = static_cast<GLbitfield>(c.v[0]);
  return m != 0 ? m : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;
}

void look_at(const GLFns& gl, const Call& c) {
  const auto m = look_at_rotation(c.v);
  gl.glMultMatrixf(m.data());
  gl.glTranslatef(-arg(c, 0, 0), -arg(c, 1, 0), -arg(c, 2, 0));
}

void transform_call(const GLFns& gl, const Call& c) {
  switch (c.op) {
    case Op::MatrixMode: gl.glMatrixMode(en(c, 0)); break;
    case Op::LoadIdentity: gl.glLoadIdentity(); break;
    case Op::LoadMatrix: gl.glLoadMatrixf(c.v.data()); break;   // column-major, as the parser stores it
    case Op::MultMatrix: gl.glMultMatrixf(c.v.data()); break;
    case Op::Translate: gl.glTranslatef(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0)); break;
    case Op::Rotate: gl.glRotatef(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0), arg(c, 3, 0)); break;
    case Op::Scale: gl.glScalef(arg(c, 0, 1), arg(c, 1, 1), arg(c, 2, 1)); break;
    case Op::Ortho: gl.glOrtho(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0), arg(c, 3, 0), arg(c, 4, 0), arg(c, 5, 0)); break;
    case Op::Frustum: gl.glFrustum(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0), arg(c, 3, 0), arg(c, 4, 0), arg(c, 5, 0)); break;
    case Op::LookAt: look_at(gl, c); break;
    case Op::PushMatrix: gl.glPushMatrix(); break;
    case Op::PopMatrix: gl.glPopMatrix(); break;
    default: break;
  }
}

void state_call(const GLFns& gl, const Call& c) {
  switch (c.op) {
    case Op::Enable: gl.glEnable(en(c, 0)); break;
    case Op::Disable: gl.glDisable(en(c, 0)); break;
    case Op::Light: gl.glLightfv(en(c, 0), en(c, 1), padded(c.v, is_colour_pname(en(c, 1))).data()); break;
    case Op::LightModel: light_model(gl, c); break;
    case Op::Material: gl.glMaterialfv(en(c, 0), en(c, 1), padded(c.v, is_colour_pname(en(c, 1))).data()); break;
    case Op::ColorMaterial: gl.glColorMaterial(en(c, 0), en(c, 1)); break;
    case Op::FrontFace: gl.glFrontFace(en(c, 0)); break;
    case Op::CullFace: gl.glCullFace(en(c, 0)); break;
    case Op::ShadeModel: gl.glShadeModel(en(c, 0)); break;
    case Op::Viewport: gl.glViewport(GLint(arg(c, 0, 0)), GLint(arg(c, 1, 0)), GLsizei(arg(c, 2, 0)), GLsizei(arg(c, 3, 0))); break;
    case Op::Scissor: gl.glScissor(GLint(arg(c, 0, 0)), GLint(arg(c, 1, 0)), GLsizei(arg(c, 2, 0)), GLsizei(arg(c, 3, 0))); break;
    case Op::DepthRange: gl.glDepthRange(arg(c, 0, 0), arg(c, 1, 1)); break;
    case Op::ClipPlane: {
      const GLdouble eq[4] = {arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0), arg(c, 3, 0)};
      gl.glClipPlane(en(c, 0), eq);
      break;
    }
    case Op::PointSize: gl.glPointSize(arg(c, 0, 1)); break;
    case Op::LineWidth: gl.glLineWidth(arg(c, 0, 1)); break;
    case Op::ClearColor: gl.glClearColor(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0), arg(c, 3, 0)); break;
    case Op::Clear: gl.glClear(clear_mask(c)); break;
    case Op::BlendFunc: gl.glBlendFunc(en(c, 0), en(c, 1)); break;   // §4.1.8; the equation stays FUNC_ADD
    default: transform_call(gl, c); break;
  }
}

// One call, 1:1 onto GL. Vertex fills z = 0, w = 1 and Color a = 1 as the GL entry points do (§2.7).
void dispatch(const GLFns& gl, const Call& c) {
  switch (c.op) {
    case Op::Begin: gl.glBegin(en(c, 0)); break;
    case Op::End: gl.glEnd(); break;
    case Op::Vertex: gl.glVertex4f(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0), arg(c, 3, 1)); break;
    case Op::Normal: gl.glNormal3f(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 1)); break;
    case Op::Color: gl.glColor4f(arg(c, 0, 1), arg(c, 1, 1), arg(c, 2, 1), arg(c, 3, 1)); break;
    case Op::SecondaryColor:
      if (gl.glSecondaryColor3f) gl.glSecondaryColor3f(arg(c, 0, 0), arg(c, 1, 0), arg(c, 2, 0));
      break;
    default: state_call(gl, c); break;
  }
}

// Reads every raised error flag (§2.5: several may be set; each glGetError clears one).
void drain_errors(const GLFns& gl, std::vector<std::uint32_t>* errors, std::vector<std::pair<std::string, std::string>>* info,
                  std::size_t callIndex, const Call& c) {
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

// GL's initial state for a width x height window, minus what the suite pins off (DESIGN: dithering,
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
};

// Plays the calls; with markDraws, a glPassThrough(k) precedes the k-th Begin so feedback tells
// which draw produced which primitive. glGetError after every call outside Begin/End.
void replay(const GLFns& gl, const std::vector<Call>& calls, bool markDraws, ErrorSink sink) {
  bool inBegin = false;
  int draws = 0;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    const Call& c = calls[i];
    if (c.op == Op::Begin && !inBegin) {
      if (markDraws) gl.glPassThrough(static_cast<GLfloat>(draws));
      ++draws;
      inBegin = true;
    }
    dispatch(gl, c);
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
  void begin_scene(int width, int height) override { width_ = width; height_ = height; calls_.clear(); }
  void call(const Call& c) override { calls_.push_back(c); }
  Outputs finish() override {
    Outputs out;
    out.primitives = feedback_pass();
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

  // Pass 1 (§5.3): feedback mode; grows the buffer and replays again on overflow.
  std::vector<OutPrimitive> feedback_pass() {
    std::size_t size = 4096 + 8 * calls_.size();  // a guess; each overflow quadruples it
    for (;;) {
      GLFns gl = fresh_context();
      std::vector<GLfloat> buf(size);
      gl.glFeedbackBuffer(static_cast<GLsizei>(size), GL_4D_COLOR_TEXTURE, buf.data());
      gl.glRenderMode(GL_FEEDBACK);
      replay(gl, calls_, true, {});
      const GLint n = gl.glRenderMode(GL_RENDER);
      if (n >= 0) return parse_feedback(buf.data(), static_cast<std::size_t>(n));
      if (size >= (std::size_t{1} << 28)) throw std::runtime_error("feedback buffer overflow beyond 2^28 floats");
      size *= 4;
    }
  }

  // Pass 2: normal rendering, errors recorded, image read back after glFinish.
  void render_pass(Outputs& out) {
    GLFns gl = fresh_context();
    replay(gl, calls_, false, {&out.glErrors, &out.info});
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
  std::vector<Call> calls_;
};

// A feedback vertex in GL_4D_COLOR_TEXTURE: 4 coordinates + 4 colour + 4 texture values (Table 5.2).
constexpr std::size_t kFeedbackVertexFloats = 12;

OutVertex feedback_vertex(const float* f) {
  OutVertex v;
  v.x = f[0]; v.y = f[1]; v.z = f[2]; v.w = f[3];
  for (int i = 0; i < 4; ++i) v.color[i] = f[4 + i];
  return v;  // f[8..11] = s t r q, ignored; secondary colour is not fed back (stays 0)
}

class FeedbackReader {
 public:
  FeedbackReader(const float* b, std::size_t n) : b_(b), n_(n) {}
  bool done() const { return pos_ >= n_; }
  float next() { need(1); return b_[pos_++]; }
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

std::vector<OutPrimitive> parse_feedback(const float* buf, std::size_t count) {
  std::vector<OutPrimitive> prims;
  FeedbackReader r(buf, count);
  int draw = 0;
  auto emit = [&](PrimKind k, std::size_t nv) {
    OutPrimitive p{k, {}, draw};
    for (std::size_t i = 0; i < nv; ++i) p.v.push_back(r.vertex());
    prims.push_back(std::move(p));
  };
  while (!r.done()) {
    const float token = r.next();
    if (token == GL_PASS_THROUGH_TOKEN) draw = static_cast<int>(r.next());
    else if (token == GL_POINT_TOKEN) emit(PrimKind::Point, 1);
    else if (token == GL_LINE_TOKEN) emit(PrimKind::Line, 2);
    else if (token == GL_LINE_RESET_TOKEN) emit(PrimKind::LineReset, 2);
    else if (token == GL_POLYGON_TOKEN) {
      const float n = r.next();
      if (!(n >= 0 && n <= 1e6f) || n != std::floor(n)) throw std::runtime_error("bad polygon vertex count in feedback");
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
  if (spec.name == "osmesa") p = make_osmesa_platform(spec);
  else if (spec.name == "egl") p = make_egl_platform(spec);
  else throw std::runtime_error("unsupported: no GL backend named '" + spec.name + "'");
  return std::make_unique<GLContext>(spec, std::move(p));
}

}  // namespace ff
