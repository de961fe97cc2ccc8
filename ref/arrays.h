// Vertex array components (§2.8): the size of each component type and its conversion to float.
// §2.8: ArrayElement(i) is the sequence of Normal/Color/SecondaryColor/Vertex calls with the i-th
// element of each enabled array, so a component converts exactly as the matching immediate-mode
// command's argument: positions directly; normals and colours of an integer type by the linear map
// of Table 2.9 (§2.14): unsigned c -> c / (2^b - 1), signed c -> (2c + 1) / (2^b - 1), so the largest
// value maps to 1.0 and the most negative to -1.0 (and 0 does not map to exactly 0).
#pragma once
#include <cstdint>
#include <cstring>

#include "ref/glenum.h"

namespace ff::ref {

// Bytes per component; 0 for a type that is not an array component type.
inline int component_bytes(gl::Enum type) {
  switch (type) {
    case gl::BYTE:
    case gl::UNSIGNED_BYTE: return 1;
    case gl::SHORT:
    case gl::UNSIGNED_SHORT: return 2;
    case gl::INT:
    case gl::UNSIGNED_INT:
    case gl::FLOAT: return 4;
    case gl::DOUBLE: return 8;
    default: return 0;
  }
}

// The component at p (host byte order, as client memory holds it). `normalized`: the Table 2.9 map
// for integer types (normals, colours); otherwise the integer's value (positions, indices).
// Computed in double: every input is exact there and the map's one division is rounded once.
inline double component(gl::Enum type, const std::uint8_t* p, bool normalized) {
  auto read = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  auto map = [normalized](double c, double bits, bool isSigned) {
    if (!normalized) return c;
    const double den = bits >= 32 ? 4294967295.0 : double((std::uint64_t{1} << int(bits)) - 1);
    return isSigned ? (2 * c + 1) / den : c / den;
  };
  switch (type) {
    case gl::BYTE: return map(read(std::int8_t{}), 8, true);
    case gl::UNSIGNED_BYTE: return map(read(std::uint8_t{}), 8, false);
    case gl::SHORT: return map(read(std::int16_t{}), 16, true);
    case gl::UNSIGNED_SHORT: return map(read(std::uint16_t{}), 16, false);
    case gl::INT: return map(read(std::int32_t{}), 32, true);
    case gl::UNSIGNED_INT: return map(read(std::uint32_t{}), 32, false);
    case gl::FLOAT: return read(float{});
    case gl::DOUBLE: return read(double{});
    default: return 0;
  }
}

// One client array's pointer state (§2.8, Table 6.6). stride 0 means tightly packed.
struct ClientArray {
  bool enabled = false;
  int size = 4;
  gl::Enum type = gl::FLOAT;
  int stride = 0;
  const std::uint8_t* pointer = nullptr;
  const std::uint8_t* element(long i) const {
    const long step = stride != 0 ? stride : long(size) * component_bytes(type);
    return pointer + i * step;
  }
};

}  // namespace ff::ref
