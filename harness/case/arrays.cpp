// Vertex arrays in a case (§2.8): the @array directive (client memory), the pointer, client-state,
// ArrayElement and Draw* commands, and the check that every draw reads inside its blocks.
#include <cmath>
#include <algorithm>
#include <cstring>
#include <limits>

#include "harness/case/parser_impl.h"
#include "harness/case/suggest.h"
#include "ref/arrays.h"

namespace ff::parse {
namespace {

const EnumClass kClientArray{"client array", gl::arg::ClientArray};
const EnumClass kArrayType{"array component type", gl::arg::ArrayType};
const EnumClass kIndexType{"index type", gl::arg::IndexType};
const EnumClass kMode{"draw mode", gl::arg::BeginMode};

int array_slot(gl::Enum a) {
  switch (a) {
    case gl::VERTEX_ARRAY: return 0;
    case gl::NORMAL_ARRAY: return 1;
    case gl::COLOR_ARRAY: return 2;
    default: return 3;  // SECONDARY_COLOR_ARRAY
  }
}
constexpr const char* kSlotNames[] = {"VERTEX_ARRAY", "NORMAL_ARRAY", "COLOR_ARRAY", "SECONDARY_COLOR_ARRAY"};

// Reads a whole-number argument >= 0 (a count, index, stride or size). A negative one is GL's
// INVALID_VALUE, allowed in an @robustness case; one no 32-bit integer holds is an error always.
long whole(Parser& p, Args& a, const char* what) {
  const float f = a.integer();
  const long n = p.gl_integer(a.line().number, a.last(), f, what);
  p.require(f >= 0, a.line().number, a.last(), std::string(what) + " must not be negative", "GL gives INVALID_VALUE");
  return n;
}

// NAME or NAME+OFFSET: an @array block defined on an earlier line, and a byte offset into it; with a
// buffer bound to `target` (0 ARRAY_BUFFER, 1 ELEMENT_ARRAY_BUFFER) a byte offset into its data (§2.9.1).
std::pair<std::string, long> block_ref(Parser& p, Args& a, int target) {
  if (const long buffer = p.boundBuffer[target]) {
    const long offset = whole(p, a, "the byte offset into the bound buffer");
    if (!p.arrays.count(buffer_block(buffer)))
      p.fail(a.line().number, a.last(), "buffer " + std::to_string(buffer) + " has no data",
             "give it some with `BufferData " + std::string(target == 0 ? "ARRAY_BUFFER" : "ELEMENT_ARRAY_BUFFER") +
                 " NAME STATIC_DRAW` first");
    return {buffer_block(buffer), offset};
  }
  const Token& t = a.raw();
  const std::size_t plus = t.text.find('+');
  const std::string name = t.text.substr(0, plus);
  long offset = 0;
  if (plus != std::string::npos) {
    const std::string off = t.text.substr(plus + 1);
    if (off.empty() || off.size() > 7 || off.find_first_not_of("0123456789") != std::string::npos)
      p.fail(a.line().number, t, "`" + off + "` is not a byte offset", "write NAME+BYTES, e.g. `verts+8`");
    offset = std::stol(off);
  }
  if (!p.arrays.count(name)) {
    std::vector<std::string_view> names;
    for (const auto& [n, b] : p.arrays) names.push_back(n);
    p.fail(a.line().number, t, "no @array named `" + name + "` before this line",
           suggest(name, names) + "define it with `@array " + name + " TYPE values...` first");
  }
  return {name, offset};
}

}  // namespace

// @array NAME TYPE v...: appends the values, converted to TYPE, to the block NAME (host byte order,
// as client memory holds them). Lines with one NAME add up in file order, so interleaved data may
// mix types. Integer types take decimal integers within the type's range; FLOAT and DOUBLE take the
// suite's numbers (binary32 values; DOUBLE stores that value exactly).
void Parser::dir_array(const Line& L) {
  const std::string usage =
      "expected: @array NAME FLOAT|DOUBLE|BYTE|UNSIGNED_BYTE|SHORT|UNSIGNED_SHORT|INT|UNSIGNED_INT v...";
  if (L.tokens.size() < 3) fail(L.number, L.tokens.back().end(), "`@array` needs a name and a type", "@array", usage);
  const Token& name = L.tokens[1];
  if (name.text.find_first_of("+=") != std::string::npos || std::isdigit(static_cast<unsigned char>(name.text[0])))
    fail(L.number, name, "`" + name.text + "` is not an array name", "names are letters, digits and _");
  Args a(*this, L);
  a.raw();  // the name
  a.usage("@array NAME TYPE v...");
  const gl::Enum type = a.enum_arg(kArrayType);
  auto& block = arrays[name.text];
  if (!block) block = std::make_shared<std::vector<std::uint8_t>>();
  auto put = [&](auto v) {
    const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
    block->insert(block->end(), b, b + sizeof v);
  };
  if (!a.more()) fail(L.number, L.tokens.back().end(), "`@array` without values", "@array", usage);
  while (a.more()) {
    if (type == gl::FLOAT || type == gl::DOUBLE) {
      const float f = a.number();
      if (type == gl::FLOAT)
        put(f);
      else
        put(static_cast<double>(f));
      continue;
    }
    const Token& t = a.raw();
    const bool isSigned = type == gl::BYTE || type == gl::SHORT || type == gl::INT;
    const int bytes = ref::component_bytes(type);
    const long long lo = isSigned ? -(1LL << (8 * bytes - 1)) : 0;
    const long long hi = isSigned ? (1LL << (8 * bytes - 1)) - 1 : (1LL << (8 * bytes)) - 1;
    const std::size_t digits = (t.text[0] == '-' || t.text[0] == '+') ? 1 : 0;
    if (digits >= t.text.size() || t.text.size() > 11 ||
        t.text.find_first_not_of("0123456789", digits) != std::string::npos)
      fail(L.number, t, "`" + t.text + "` is not an integer", enum_name(type) + " arrays hold whole numbers");
    const long long n = std::stoll(t.text);
    if (n < lo || n > hi)
      fail(L.number, t, "`" + t.text + "` is outside " + enum_name(type),
           "the range is [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    switch (type) {
      case gl::BYTE: put(static_cast<std::int8_t>(n)); break;
      case gl::UNSIGNED_BYTE: put(static_cast<std::uint8_t>(n)); break;
      case gl::SHORT: put(static_cast<std::int16_t>(n)); break;
      case gl::UNSIGNED_SHORT: put(static_cast<std::uint16_t>(n)); break;
      case gl::INT: put(static_cast<std::int32_t>(n)); break;
      default: put(static_cast<std::uint32_t>(n)); break;
    }
  }
}

void parse_client_state(Parser& p, Args& a, Call& c) {
  a.usage(a.command().text + " VERTEX_ARRAY|NORMAL_ARRAY|COLOR_ARRAY|SECONDARY_COLOR_ARRAY");
  c.e = {a.enum_arg(kClientArray)};
  p.pointers[array_slot(c.e[0])].enabled = a.command().text == "EnableClientState";
}

// VertexPointer SIZE TYPE STRIDE NAME[+OFFSET] (and Color/SecondaryColor); NormalPointer TYPE STRIDE
// NAME[+OFFSET]. e = {type}, v = {size, stride, offset}, data = the block. §2.8's sizes and types.
void parse_pointer(Parser& p, Args& a, Call& c) {
  const std::string cmd = a.command().text;
  const int slot = cmd == "VertexPointer" ? 0 : cmd == "NormalPointer" ? 1 : cmd == "ColorPointer" ? 2 : 3;
  a.usage(slot == 1 ? cmd + " TYPE STRIDE NAME[+OFFSET]" : cmd + " SIZE TYPE STRIDE NAME[+OFFSET]");
  long size = 3;
  if (slot != 1) {
    size = whole(p, a, "SIZE");
    const long lo = slot == 0 ? 2 : 3, hi = slot == 3 ? 3 : 4;
    if (size < lo || size > hi)
      p.fail(a.line().number, a.last(),
             cmd + " SIZE must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "§2.8, Table 2.4");
  }
  const gl::Enum type = a.enum_arg(kArrayType);
  const bool ok = slot == 0   ? (type == gl::SHORT || type == gl::INT || type == gl::FLOAT || type == gl::DOUBLE)
                  : slot == 1 ? (type == gl::BYTE || type == gl::SHORT || type == gl::INT || type == gl::FLOAT ||
                                 type == gl::DOUBLE)
                              : true;
  if (!ok) p.fail(a.line().number, a.last(), cmd + " does not take " + enum_name(type), "§2.8, Table 2.4");
  const long stride = whole(p, a, "STRIDE");
  const auto [block, offset] = block_ref(p, a, 0);
  c.e = {type};
  c.v = {float(size), float(stride), float(offset)};
  if (p.boundBuffer[0] == 0) c.data = p.arrays.at(block);  // else the offset is into the bound buffer
  p.pointers[slot] = {p.pointers[slot].enabled, int(size), int(stride), type, block, offset};
}

void parse_array_element(Parser& p, Args& a, Call& c) {
  a.usage("ArrayElement i");
  const long i = whole(p, a, "i");
  c.v = {float(i)};
  Parser::DrawCheck d{a.line().number, a.command(), {}, i, 1, {}, 0, 0, -1, -1};
  std::copy(std::begin(p.pointers), std::end(p.pointers), d.arrays);
  p.drawChecks.push_back(d);
}

void parse_draw_arrays(Parser& p, Args& a, Call& c) {
  a.usage("DrawArrays MODE first count");
  c.e = {a.enum_arg(kMode)};
  const long first = whole(p, a, "first"), count = whole(p, a, "count");
  c.v = {float(first), float(count)};
  if (!p.pointers[0].enabled)
    p.fail(a.line().number, a.command(), "DrawArrays without `EnableClientState VERTEX_ARRAY`",
           "§2.8: without the vertex array no vertex is specified; enable it and set VertexPointer");
  Parser::DrawCheck d{a.line().number, a.command(), {}, first, count, {}, 0, 0, -1, -1};
  std::copy(std::begin(p.pointers), std::end(p.pointers), d.arrays);
  p.drawChecks.push_back(d);
}

// DrawElements MODE count TYPE NAME[+OFFSET]; DrawRangeElements MODE start end count TYPE NAME[+OFFSET].
// e = {mode, type}, v = {[start, end,] count, offset}, data = the index block.
void parse_draw_elements(Parser& p, Args& a, Call& c) {
  const bool range = a.command().text == "DrawRangeElements";
  a.usage(range ? "DrawRangeElements MODE start end count TYPE NAME[+OFFSET]"
                : "DrawElements MODE count TYPE NAME[+OFFSET]");
  c.e = {a.enum_arg(kMode)};
  long start = -1, end = -1;
  if (range) {
    start = whole(p, a, "start"), end = whole(p, a, "end");
    if (end < start) p.fail(a.line().number, a.last(), "end is below start", "GL gives INVALID_VALUE");
  }
  const long count = whole(p, a, "count");
  c.e.push_back(a.enum_arg(kIndexType));
  const auto [block, offset] = block_ref(p, a, 1);
  if (offset % ref::component_bytes(c.e[1]) != 0)
    p.fail(a.line().number, a.last(), "the index offset is not a multiple of the index size", "align it");
  c.v = range ? std::vector<float>{float(start), float(end), float(count), float(offset)}
              : std::vector<float>{float(count), float(offset)};
  if (p.boundBuffer[1] == 0) c.data = p.arrays.at(block);
  if (!p.pointers[0].enabled)
    p.fail(a.line().number, a.command(), a.command().text + " without `EnableClientState VERTEX_ARRAY`",
           "§2.8: without the vertex array no vertex is specified; enable it and set VertexPointer");
  Parser::DrawCheck d{a.line().number, a.command(), {}, 0, count, block, c.e[1], offset, start, end};
  std::copy(std::begin(p.pointers), std::end(p.pointers), d.arrays);
  p.drawChecks.push_back(d);
}

// Every element a draw reads lies inside the blocks as they are at the end of the file (a read
// past a block would be a read past client memory: undefined, and a crash in a driver).
void Parser::check_draws() const {
  for (const DrawCheck& d : drawChecks) {
    long lo = d.first, hi = d.first + d.count - 1;
    if (!d.indexBlock.empty()) {
      const auto& ib = *arrays.at(d.indexBlock);
      const int isz = ref::component_bytes(d.indexType);
      if (d.indexOffset + d.count * isz > static_cast<long>(ib.size()))
        fail(d.line, d.at, "the indices run past the end of @array `" + d.indexBlock + "`",
             std::to_string(d.count) + " indices of " + std::to_string(isz) + " bytes from byte " +
                 std::to_string(d.indexOffset) + "; the block has " + std::to_string(ib.size()) + " bytes");
      lo = std::numeric_limits<long>::max(), hi = -1;
      for (long k = 0; k < d.count; ++k) {
        const long i = static_cast<long>(ref::component(d.indexType, ib.data() + d.indexOffset + k * isz, false));
        lo = std::min(lo, i), hi = std::max(hi, i);
      }
      if (d.start >= 0 && d.count > 0 && (lo < d.start || hi > d.end))
        fail(d.line, d.at, "an index lies outside [start, end]",
             "DrawRangeElements promises every index in [" + std::to_string(d.start) + ", " + std::to_string(d.end) +
                 "]");
    }
    if (hi < 0 || d.count == 0) continue;
    for (int s = 0; s < 4; ++s) {
      const Pointer& ptr = d.arrays[s];
      if (!ptr.enabled) continue;
      if (ptr.block.empty())
        fail(d.line, d.at, std::string(kSlotNames[s]) + " is enabled but has no pointer", "set its *Pointer first");
      const long elem = long(ptr.size) * ref::component_bytes(ptr.type);
      const long step = ptr.stride != 0 ? ptr.stride : elem;
      const long need = ptr.offset + hi * step + elem;
      const long have = static_cast<long>(arrays.at(ptr.block)->size());
      if (need > have)
        fail(d.line, d.at,
             "element " + std::to_string(hi) + " of " + kSlotNames[s] + " lies past the end of @array `" + ptr.block +
                 "`",
             "it needs " + std::to_string(need) + " bytes; the block has " + std::to_string(have));
    }
  }
}

}  // namespace ff::parse
