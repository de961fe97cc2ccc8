// The GL-shaped sink a case's calls are played into (the dEQP sglr::Context pattern): one typed
// virtual per entry point, implemented by the reference (ref_context_impl.h) and by real GL
// (gl/gl_context.cpp) under the same names. dispatch() is the one decoder from a Call to them.
#pragma once
#include "harness/case/scene.h"

namespace ff {

class Sink {
 public:
  virtual ~Sink() = default;
  virtual void enable(gl::Enum cap) = 0;
  virtual void disable(gl::Enum cap) = 0;
  virtual void lightfv(gl::Enum light, gl::Enum pname, const float* v) = 0;  // four values
  virtual void light_modelfv(gl::Enum pname, const float* v) = 0;            // four values
  virtual void light_modeli(gl::Enum pname, int value) = 0;
  virtual void materialfv(gl::Enum face, gl::Enum pname, const float* v) = 0;  // four values
  virtual void color_material(gl::Enum face, gl::Enum mode) = 0;
  virtual void front_face(gl::Enum mode) = 0;
  virtual void cull_face(gl::Enum mode) = 0;
  virtual void shade_model(gl::Enum mode) = 0;
  virtual void provoking_vertex(gl::Enum mode) = 0;  // GL 3.2 / EXT_provoking_vertex
  virtual void polygon_mode(gl::Enum face, gl::Enum mode) = 0;
  virtual void edge_flag(bool flag) = 0;
  virtual void line_stipple(int factor, unsigned pattern) = 0;
  virtual void normal3f(float x, float y, float z) = 0;
  virtual void color4f(float r, float g, float b, float a) = 0;
  virtual void secondary_color3f(float r, float g, float b) = 0;
  virtual void vertex4f(float x, float y, float z, float w) = 0;
  virtual void raster_pos4f(float x, float y, float z, float w) = 0;  // §2.13
  virtual void begin(gl::Enum mode) = 0;
  virtual void end() = 0;
  virtual void matrix_mode(gl::Enum mode) = 0;
  virtual void load_identity() = 0;
  virtual void load_matrixf(const float* m) = 0;  // column-major
  virtual void mult_matrixf(const float* m) = 0;
  virtual void translatef(float x, float y, float z) = 0;
  virtual void rotatef(float angle, float x, float y, float z) = 0;
  virtual void scalef(float x, float y, float z) = 0;
  virtual void ortho(double l, double r, double b, double t, double n, double f) = 0;
  virtual void frustum(double l, double r, double b, double t, double n, double f) = 0;
  virtual void look_at(const float* eyeCenterUp) = 0;  // gluLookAt's nine values
  virtual void push_matrix() = 0;
  virtual void pop_matrix() = 0;
  virtual void viewport(int x, int y, int w, int h) = 0;
  virtual void scissor(int x, int y, int w, int h) = 0;
  virtual void depth_range(double n, double f) = 0;
  virtual void clip_plane(gl::Enum plane, const double* eq) = 0;
  virtual void point_size(float size) = 0;
  virtual void line_width(float width) = 0;
  virtual void clear_color(float r, float g, float b, float a) = 0;
  virtual void clear(gl::Enum mask) = 0;
  virtual void blend_func(gl::Enum sfactor, gl::Enum dfactor) = 0;
  virtual void depth_func(gl::Enum func) = 0;
  virtual void depth_mask(bool flag) = 0;
  virtual void clear_depth(double depth) = 0;
  virtual void point_parameterfv(gl::Enum pname, const float* v) = 0;  // one value, or three for attenuation
  // Vertex arrays (§2.8): pointers into client memory (the case's @array blocks).
  virtual void enable_client_state(gl::Enum array) = 0;
  virtual void disable_client_state(gl::Enum array) = 0;
  virtual void vertex_pointer(int size, gl::Enum type, int stride, const void* p) = 0;
  virtual void normal_pointer(gl::Enum type, int stride, const void* p) = 0;
  virtual void color_pointer(int size, gl::Enum type, int stride, const void* p) = 0;
  virtual void secondary_color_pointer(int size, gl::Enum type, int stride, const void* p) = 0;
  virtual void array_element(int i) = 0;
  virtual void draw_arrays(gl::Enum mode, int first, int count) = 0;
  virtual void draw_elements(gl::Enum mode, int count, gl::Enum type, const void* indices) = 0;
  virtual void draw_range_elements(gl::Enum mode, int start, int end, int count, gl::Enum type,
                                   const void* indices) = 0;
  // Display lists (§5.4), attribute stacks (§6.1.14), buffer objects (§2.9). With a buffer bound, a
  // pointer's or DrawElements' address is a byte offset into it (§2.9.1).
  virtual void new_list(unsigned n, gl::Enum mode) = 0;
  virtual void end_list() = 0;
  virtual void call_list(unsigned n) = 0;
  virtual void push_attrib(gl::Enum mask) = 0;
  virtual void pop_attrib() = 0;
  virtual void push_client_attrib(gl::Enum mask) = 0;
  virtual void pop_client_attrib() = 0;
  virtual void bind_buffer(gl::Enum target, unsigned buffer) = 0;
  virtual void buffer_data(gl::Enum target, long size, const void* data, gl::Enum usage) = 0;
};

// A GLint argument held as float: truncated toward zero, saturated to the int range, NaN -> 0
// (int(NaN) or int(1e38) would be undefined behaviour; the parser only admits |n| <= 2^24 outside
// @robustness).
int to_gl_int(float v);

// Turns one call into the sink's method call. A call not yet complete (a hand-built one) is
// completed first by complete_call, so defaults have one home (harness/case/commands.cpp).
void dispatch(const Call& c, Sink& sink);

}  // namespace ff
