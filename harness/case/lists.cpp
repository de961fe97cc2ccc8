// Display lists (§5.4) and the attribute stacks (§6.1.14) in a case: NewList/EndList/CallList,
// PushAttrib/PopAttrib, PushClientAttrib/PopClientAttrib. The parser checks what GL would report as
// an error (outside @robustness) and follows the stacks' depths through lists: a list body compiled
// with COMPILE changes nothing until a CallList runs it, so its stack-changing lines are kept and
// checked again at each CallList.
#include <string>

#include "harness/case/parser_impl.h"

namespace ff::parse {
namespace {

const EnumClass kListMode{"list mode", gl::arg::ListMode};
const EnumClass kAttribBit{"attribute group bit", gl::arg::AttribBit};
const EnumClass kClientAttribBit{"client attribute group bit", gl::arg::ClientAttribBit};

// A list name: a whole number; 0 is INVALID_VALUE for NewList (§5.4).
long list_name(Parser& p, Args& a) {
  const float f = a.integer();
  const long n = p.gl_integer(a.line().number, a.last(), f, "a list name");
  p.require(f >= 0, a.line().number, a.last(), "a list name must not be negative", "list names are GLuint");
  return n;
}

}  // namespace

// NewList n COMPILE|COMPILE_AND_EXECUTE: v = {n}, e = {mode}. §5.4: NewList while a list is being
// defined is INVALID_OPERATION, n = 0 INVALID_VALUE; GL then ignores the call.
void parse_new_list(Parser& p, Args& a, Call& c) {
  a.usage("NewList n COMPILE|COMPILE_AND_EXECUTE");
  const long n = list_name(p, a);
  c.v = {float(n)};
  c.e = {a.enum_arg(kListMode)};
  p.require(n != 0, a.line().number, a.last(), "NewList 0", "list names start at 1; GL gives INVALID_VALUE");
  p.require(p.list.name == 0, a.line().number, a.command(),
            "NewList inside the list begun at line " + std::to_string(p.list.line),
            "end that list first; GL gives INVALID_OPERATION");
  if (n == 0 || p.list.name != 0) return;  // GL ignores it (an @robustness case)
  p.list = {n,
            c.e[0] == gl::COMPILE_AND_EXECUTE,
            a.line().number,
            p.stacks,
            {},
            p.matrixMode,
            p.modelviewDepth,
            p.projectionDepth};
}

// EndList: the list's body replaces any list of that name (§5.4). Without NewList INVALID_OPERATION.
void parse_end_list(Parser& p, Args& a, Call&) {
  a.usage("EndList");
  p.require(p.list.name != 0, a.line().number, a.command(), "EndList without NewList", "GL gives INVALID_OPERATION");
  if (p.list.name == 0) return;
  if (!p.list.execute) {  // COMPILE: the body has not run
    p.stacks = p.list.saved;
    p.matrixMode = p.list.savedMode, p.modelviewDepth = p.list.savedModelview;
    p.projectionDepth = p.list.savedProjection;
  }
  p.listBodies[p.list.name] = std::move(p.list.body);
  p.list = {};
}

// CallList n: runs list n's body (nothing when n names no list, §5.4), to at most MAX_LIST_NESTING
// levels; the body's stack-changing lines are checked against the stacks as they are now.
void parse_call_list(Parser& p, Args& a, Call& c) {
  a.usage("CallList n");
  const long n = list_name(p, a);
  c.v = {float(n)};
  if (!p.deferred()) p.run_list(n, 1);
}

void Parser::run_list(long n, int depth) {
  if (depth > gl::kMaxListNesting) return;  // §5.4: deeper calls are ignored
  const auto it = listBodies.find(n);
  if (it == listBodies.end()) return;
  const std::vector<Line> body = it->second;  // a nested NewList may replace it meanwhile
  for (const Line& L : body) {
    if (L.tokens[0].text == "CallList") {
      run_list(
          gl_integer(L.number, L.tokens[1], parse_number(L.number, L.tokens[1].col, L.tokens[1].text), "a list name"),
          depth + 1);
      continue;
    }
    reparse(L);
  }
}

// PushAttrib MASK / PushClientAttrib MASK: e = {mask}. §6.1.14: a push onto a full stack is
// STACK_OVERFLOW, a pop from an empty one STACK_UNDERFLOW, and leaves everything unchanged.
void parse_push_attrib(Parser& p, Args& a, Call& c) {
  const bool client = a.command().text == "PushClientAttrib";
  a.usage(client ? "PushClientAttrib CLIENT_VERTEX_ARRAY_BIT[|...]" : "PushAttrib LIGHTING_BIT[|ENABLE_BIT|...]");
  c.e = {bit_mask(p, a, client ? kClientAttribBit : kAttribBit,
                  client ? "CLIENT_VERTEX_ARRAY_BIT" : "LIGHTING_BIT|ENABLE_BIT")};
  if (p.deferred() && !client) return;
  const int max = client ? gl::kClientAttribStackDepth : gl::kAttribStackDepth;
  const int depth = client ? p.stacks.clientAttribDepth : static_cast<int>(p.stacks.attrib.size());
  p.require(depth < max, a.line().number, a.command(), "attribute stack overflow",
            "the stack holds " + std::to_string(max) + " entries; GL gives STACK_OVERFLOW");
  if (depth >= max) return;
  if (!client) return p.stacks.attrib.push_back(c.e[0] & gl::TRANSFORM_BIT ? p.matrixMode : 0);
  ++p.stacks.clientAttribDepth;
  p.clientStack.push_back({});
  p.save_client_state(p.clientStack.back());
}

void parse_pop_attrib(Parser& p, Args& a, Call&) {
  const bool client = a.command().text == "PopClientAttrib";
  a.usage(a.command().text);
  if (p.deferred() && !client) return;
  const int depth = client ? p.stacks.clientAttribDepth : static_cast<int>(p.stacks.attrib.size());
  p.require(depth > 0, a.line().number, a.command(), "attribute stack underflow",
            "no " + std::string(client ? "PushClientAttrib" : "PushAttrib") + " to pop; GL gives STACK_UNDERFLOW");
  if (depth == 0) return;
  if (!client) {  // TRANSFORM_BIT brings the matrix mode back, which the matrix stack checks follow
    if (p.stacks.attrib.back() != 0) p.matrixMode = p.stacks.attrib.back();
    return p.stacks.attrib.pop_back();
  }
  --p.stacks.clientAttribDepth;
  p.restore_client_state(p.clientStack.back());
  p.clientStack.pop_back();
}

}  // namespace ff::parse
