#include "harness/play/sink.h"

namespace ff {

int to_gl_int(float v) {
  if (!(v == v)) return 0;
  if (v >= 2147483520.0f) return 2147483520;  // largest float below 2^31
  if (v <= -2147483648.0f) return -2147483647 - 1;
  return static_cast<int>(v);
}

namespace {

// The address a call names: its @array block plus a byte offset; without a block (a buffer object is
// bound, §2.9.1) the offset itself, as GL takes it.
const void* at(const Call& c, float offset) {
  const auto bytes = static_cast<std::size_t>(to_gl_int(offset));
  if (!c.data) return reinterpret_cast<const void*>(bytes);
  return c.data->data() + bytes;
}

}  // namespace

void dispatch(const Call& in, Sink& s) {
  if (!is_complete(in)) {
    Call full = in;
    complete_call(full);
    return dispatch(full, s);
  }
  const float* v = in.v.data();
  const std::vector<gl::Enum>& e = in.e;
  switch (in.op) {
    case Op::Enable: s.enable(e[0]); break;
    case Op::Disable: s.disable(e[0]); break;
    case Op::Light: s.lightfv(e[0], e[1], v); break;
    case Op::LightModel:
      // LightModel LIGHT_MODEL_COLOR_CONTROL SEPARATE_SPECULAR_COLOR carries its value as an enum.
      if (e.size() >= 2)
        s.light_modeli(e[0], static_cast<int>(e[1]));
      else
        s.light_modelfv(e[0], v);
      break;
    case Op::Material: s.materialfv(e[0], e[1], v); break;
    case Op::ColorMaterial: s.color_material(e[0], e[1]); break;
    case Op::FrontFace: s.front_face(e[0]); break;
    case Op::CullFace: s.cull_face(e[0]); break;
    case Op::ShadeModel: s.shade_model(e[0]); break;
    case Op::ProvokingVertex: s.provoking_vertex(e[0]); break;
    case Op::PolygonMode: s.polygon_mode(e[0], e[1]); break;
    case Op::EdgeFlag: s.edge_flag(v[0] != 0); break;
    case Op::LineStipple: s.line_stipple(to_gl_int(v[0]), static_cast<unsigned>(to_gl_int(v[1]))); break;
    case Op::Normal: s.normal3f(v[0], v[1], v[2]); break;
    case Op::Color: s.color4f(v[0], v[1], v[2], v[3]); break;
    case Op::SecondaryColor: s.secondary_color3f(v[0], v[1], v[2]); break;
    case Op::Vertex: s.vertex4f(v[0], v[1], v[2], v[3]); break;
    case Op::RasterPos: s.raster_pos4f(v[0], v[1], v[2], v[3]); break;
    case Op::Begin: s.begin(e[0]); break;
    case Op::End: s.end(); break;
    case Op::MatrixMode: s.matrix_mode(e[0]); break;
    case Op::LoadIdentity: s.load_identity(); break;
    case Op::LoadMatrix: s.load_matrixf(v); break;
    case Op::MultMatrix: s.mult_matrixf(v); break;
    case Op::Translate: s.translatef(v[0], v[1], v[2]); break;
    case Op::Rotate: s.rotatef(v[0], v[1], v[2], v[3]); break;
    case Op::Scale: s.scalef(v[0], v[1], v[2]); break;
    case Op::Ortho: s.ortho(v[0], v[1], v[2], v[3], v[4], v[5]); break;
    case Op::Frustum: s.frustum(v[0], v[1], v[2], v[3], v[4], v[5]); break;
    case Op::LookAt: s.look_at(v); break;
    case Op::PushMatrix: s.push_matrix(); break;
    case Op::PopMatrix: s.pop_matrix(); break;
    case Op::Viewport: s.viewport(to_gl_int(v[0]), to_gl_int(v[1]), to_gl_int(v[2]), to_gl_int(v[3])); break;
    case Op::Scissor: s.scissor(to_gl_int(v[0]), to_gl_int(v[1]), to_gl_int(v[2]), to_gl_int(v[3])); break;
    case Op::DepthRange: s.depth_range(v[0], v[1]); break;
    case Op::ClipPlane: {
      const double eq[4] = {v[0], v[1], v[2], v[3]};
      s.clip_plane(e[0], eq);
      break;
    }
    case Op::PointSize: s.point_size(v[0]); break;
    case Op::LineWidth: s.line_width(v[0]); break;
    case Op::ClearColor: s.clear_color(v[0], v[1], v[2], v[3]); break;
    case Op::Clear: s.clear(e[0]); break;
    case Op::BlendFunc: s.blend_func(e[0], e[1]); break;
    case Op::DepthFunc: s.depth_func(e[0]); break;
    case Op::DepthMask: s.depth_mask(v[0] != 0); break;
    case Op::ClearDepth: s.clear_depth(v[0]); break;
    case Op::PointParameter: s.point_parameterfv(e[0], v); break;
    case Op::EnableClientState: s.enable_client_state(e[0]); break;
    case Op::DisableClientState: s.disable_client_state(e[0]); break;
    case Op::VertexPointer: s.vertex_pointer(to_gl_int(v[0]), e[0], to_gl_int(v[1]), at(in, v[2])); break;
    case Op::NormalPointer: s.normal_pointer(e[0], to_gl_int(v[1]), at(in, v[2])); break;
    case Op::ColorPointer: s.color_pointer(to_gl_int(v[0]), e[0], to_gl_int(v[1]), at(in, v[2])); break;
    case Op::SecondaryColorPointer:
      s.secondary_color_pointer(to_gl_int(v[0]), e[0], to_gl_int(v[1]), at(in, v[2]));
      break;
    case Op::ArrayElement: s.array_element(to_gl_int(v[0])); break;
    case Op::DrawArrays: s.draw_arrays(e[0], to_gl_int(v[0]), to_gl_int(v[1])); break;
    case Op::DrawElements: s.draw_elements(e[0], to_gl_int(v[0]), e[1], at(in, v[1])); break;
    case Op::DrawRangeElements:
      s.draw_range_elements(e[0], to_gl_int(v[0]), to_gl_int(v[1]), to_gl_int(v[2]), e[1], at(in, v[3]));
      break;
    case Op::NewList: s.new_list(static_cast<unsigned>(to_gl_int(v[0])), e[0]); break;
    case Op::EndList: s.end_list(); break;
    case Op::CallList: s.call_list(static_cast<unsigned>(to_gl_int(v[0]))); break;
    case Op::PushAttrib: s.push_attrib(e[0]); break;
    case Op::PopAttrib: s.pop_attrib(); break;
    case Op::PushClientAttrib: s.push_client_attrib(e[0]); break;
    case Op::PopClientAttrib: s.pop_client_attrib(); break;
    case Op::BindBuffer: s.bind_buffer(e[0], static_cast<unsigned>(to_gl_int(v[0]))); break;
    case Op::BufferData:
      s.buffer_data(e[0], in.data ? static_cast<long>(in.data->size()) : 0, in.data ? in.data->data() : nullptr, e[1]);
      break;
  }
}

}  // namespace ff
