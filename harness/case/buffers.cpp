// Buffer objects in a case (§2.9): BindBuffer, BufferData, and the client array state that
// PushClientAttrib saves (§6.1.14, Table 6.8: the pointers, their enables and buffer bindings, and
// both ARRAY_BUFFER and ELEMENT_ARRAY_BUFFER bindings).
#include <algorithm>
#include <iterator>
#include <string>

#include "harness/case/parser_impl.h"

namespace ff::parse {
namespace {

const EnumClass kTarget{"buffer target", gl::arg::BufferTarget};
const EnumClass kUsage{"buffer usage", gl::arg::BufferUsage};

int target_slot(gl::Enum t) { return t == gl::ARRAY_BUFFER ? 0 : 1; }

}  // namespace

std::string buffer_block(long name) { return "buffer:" + std::to_string(name); }

// BindBuffer ARRAY_BUFFER|ELEMENT_ARRAY_BUFFER n: e = {target}, v = {n}. GL 2.1 binds any unused
// name, creating the buffer (§2.9: no GenBuffers needed); 0 unbinds, so pointers name client memory.
void parse_bind_buffer(Parser& p, Args& a, Call& c) {
  a.usage("BindBuffer ARRAY_BUFFER|ELEMENT_ARRAY_BUFFER n");
  c.e = {a.enum_arg(kTarget)};
  const float n = a.integer();
  p.gl_integer(a.line().number, a.last(), n, "a buffer name");
  p.require(n >= 0, a.line().number, a.last(), "a buffer name must not be negative", "buffer names are GLuint");
  c.v = {n < 0 ? 0.0f : n};
  p.boundBuffer[target_slot(c.e[0])] = static_cast<long>(c.v[0]);
}

// BufferData TARGET NAME USAGE: the buffer bound to TARGET gets a copy of @array block NAME as it is
// on this line (its size is the block's). e = {target, usage}, data = the copy. §2.9: with buffer 0
// bound it is INVALID_OPERATION.
void parse_buffer_data(Parser& p, Args& a, Call& c) {
  a.usage("BufferData ARRAY_BUFFER|ELEMENT_ARRAY_BUFFER NAME STATIC_DRAW|STREAM_DRAW|DYNAMIC_DRAW");
  const gl::Enum target = a.enum_arg(kTarget);
  const Token& name = a.raw();
  if (!p.arrays.count(name.text))
    p.fail(a.line().number, name, "no @array named `" + name.text + "` before this line",
           "define it with `@array " + name.text + " TYPE values...` first");
  c.e = {target, a.enum_arg(kUsage)};
  const long bound = p.boundBuffer[target_slot(target)];
  if (bound == 0)
    p.fail(a.line().number, a.command(), "BufferData with no buffer bound to " + enum_name(target),
           "bind one first with `BindBuffer " + enum_name(target) + " 1`");
  auto copy = std::make_shared<std::vector<std::uint8_t>>(*p.arrays.at(name.text));
  c.data = copy;
  p.arrays[buffer_block(bound)] = copy;
}

void Parser::save_client_state(ClientState& s) const {
  std::copy(std::begin(pointers), std::end(pointers), std::begin(s.pointers));
  s.boundBuffer[0] = boundBuffer[0], s.boundBuffer[1] = boundBuffer[1];
}

void Parser::restore_client_state(const ClientState& s) {
  std::copy(std::begin(s.pointers), std::end(s.pointers), std::begin(pointers));
  boundBuffer[0] = s.boundBuffer[0], boundBuffer[1] = s.boundBuffer[1];
}

}  // namespace ff::parse
