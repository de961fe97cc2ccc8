#include "harness/worker/serialize.h"

#include <map>
#include <memory>

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace ff {
namespace {

constexpr char kMagic[6] = {'F', 'F', 'O', 'U', 'T', '\0'};
constexpr std::size_t kHeaderBytes = sizeof kMagic + 4 + 8;
constexpr std::size_t kVertexBytes = 12 * 8;  // x y z w, colour[4], secondary[4] as doubles
constexpr int kMaxImageSide = 1 << 15;

// FNV-1a, 64 bit: detects garbage and bit flips; not a cryptographic hash.
std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 0x100000001b3ull;
  return h;
}

class Writer {
 public:
  void u8(std::uint8_t v) { s_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(int v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void str(const std::string& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    s_ += v;
  }
  std::string& bytes() { return s_; }

 private:
  std::string s_;
};

struct Malformed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Reader {
 public:
  Reader(const char* p, std::size_t n) : p_(p), n_(n) {}
  std::uint8_t u8() {
    need(1, "byte");
    return static_cast<std::uint8_t>(p_[pos_++]);
  }
  std::uint32_t u32() {
    need(4, "u32");
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{static_cast<unsigned char>(p_[pos_++])} << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    const std::uint64_t lo = u32();
    return lo | (std::uint64_t{u32()} << 32);
  }
  int i32() { return static_cast<int>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  float f32() { return std::bit_cast<float>(u32()); }
  std::string str() {
    const std::uint32_t n = count(1, "string");
    std::string v(p_ + pos_, n);
    pos_ += n;
    return v;
  }
  // A count of items of `itemBytes` each; rejected if the remaining bytes cannot hold them.
  std::uint32_t count(std::size_t itemBytes, const char* what) {
    const std::uint32_t n = u32();
    if (static_cast<std::uint64_t>(n) * itemBytes > left())
      throw Malformed(std::string("count of ") + what + " (" + std::to_string(n) + ") exceeds the bytes left (" +
                      std::to_string(left()) + ")");
    return n;
  }
  std::size_t left() const { return n_ - pos_; }

 private:
  void need(std::size_t k, const char* what) {
    if (left() < k) throw Malformed(std::string("truncated while reading a ") + what);
  }
  const char* p_;
  std::size_t n_, pos_ = 0;
};

void write_vertex(Writer& w, const OutVertex& v) {
  for (double d : {v.x, v.y, v.z, v.w}) w.f64(d);
  for (double d : v.color) w.f64(d);
  for (double d : v.secondary) w.f64(d);
}

OutVertex read_vertex(Reader& r) {
  OutVertex v;
  v.x = r.f64();
  v.y = r.f64();
  v.z = r.f64();
  v.w = r.f64();
  for (double& d : v.color) d = r.f64();
  for (double& d : v.secondary) d = r.f64();
  return v;
}

void write_body(Writer& w, const Outputs& o) {
  w.u32(static_cast<std::uint32_t>(o.primitives.size()));
  for (const OutPrimitive& p : o.primitives) {
    w.u8(static_cast<std::uint8_t>(p.kind));
    w.i32(p.drawIndex);
    w.u32(static_cast<std::uint32_t>(p.v.size()));
    for (const OutVertex& v : p.v) write_vertex(w, v);
  }
  w.i32(o.image.width);
  w.i32(o.image.height);
  w.u32(static_cast<std::uint32_t>(o.image.rgba.size()));
  for (float f : o.image.rgba) w.f32(f);
  w.u32(static_cast<std::uint32_t>(o.coverage.size()));
  for (Coverage c : o.coverage) w.u8(static_cast<std::uint8_t>(c));
  w.u32(static_cast<std::uint32_t>(o.writers.size()));
  for (std::uint8_t n : o.writers) w.u8(n);
  w.u32(static_cast<std::uint32_t>(o.rasterPos.size()));
  for (const RasterPosRecord& p : o.rasterPos) {
    w.u8(p.valid ? 1 : 0);
    for (const double* a : {p.pos, p.color, p.secondary})
      for (int k = 0; k < 4; ++k) w.f64(a[k]);
    for (double d : {p.distance, p.zDistance, p.wBound, p.distanceBound}) w.f64(d);
  }
  w.u32(o.feedbackType);
  w.u32(static_cast<std::uint32_t>(o.feedback.size()));
  for (float f : o.feedback) w.f32(f);
  w.u32(static_cast<std::uint32_t>(o.glErrors.size()));
  for (std::uint32_t e : o.glErrors) w.u32(e);
  w.u32(static_cast<std::uint32_t>(o.info.size()));
  for (const auto& [k, v] : o.info) {
    w.str(k);
    w.str(v);
  }
}

OutPrimitive read_primitive(Reader& r) {
  OutPrimitive p;
  const std::uint8_t kind = r.u8();
  if (kind > static_cast<std::uint8_t>(PrimKind::Polygon))
    throw Malformed("primitive kind " + std::to_string(kind) + " is not a PrimKind");
  p.kind = static_cast<PrimKind>(kind);
  p.drawIndex = r.i32();
  const std::uint32_t n = r.count(kVertexBytes, "vertices");
  for (std::uint32_t i = 0; i < n; ++i) p.v.push_back(read_vertex(r));
  return p;
}

void read_image(Reader& r, Image& img) {
  img.width = r.i32();
  img.height = r.i32();
  if (img.width < 0 || img.height < 0 || img.width > kMaxImageSide || img.height > kMaxImageSide)
    throw Malformed("image size " + std::to_string(img.width) + "x" + std::to_string(img.height) + " out of range");
  const std::uint32_t n = r.count(4, "image floats");
  if (n != static_cast<std::uint64_t>(img.width) * img.height * 4)
    throw Malformed("image holds " + std::to_string(n) + " floats, not width*height*4");
  img.rgba.resize(n);
  for (float& f : img.rgba) f = r.f32();
}

void read_body(Reader& r, Outputs& o) {
  const std::uint32_t prims = r.count(9, "primitives");  // kind + drawIndex + vertex count
  for (std::uint32_t i = 0; i < prims; ++i) o.primitives.push_back(read_primitive(r));
  read_image(r, o.image);
  const std::uint32_t cov = r.count(1, "coverage entries");
  for (std::uint32_t i = 0; i < cov; ++i) {
    const std::uint8_t c = r.u8();
    if (c > static_cast<std::uint8_t>(Coverage::Must))
      throw Malformed("coverage value out of range");  // Must is the largest
    o.coverage.push_back(static_cast<Coverage>(c));
  }
  const std::uint32_t writers = r.count(1, "writer counts");
  for (std::uint32_t i = 0; i < writers; ++i) o.writers.push_back(r.u8());
  const std::uint32_t rasters = r.count(1 + 16 * 8, "raster positions");
  for (std::uint32_t i = 0; i < rasters; ++i) {
    RasterPosRecord p;
    const std::uint8_t valid = r.u8();
    if (valid > 1) throw Malformed("raster position valid flag " + std::to_string(valid));
    p.valid = valid == 1;
    for (double* a : {p.pos, p.color, p.secondary})
      for (int k = 0; k < 4; ++k) a[k] = r.f64();
    for (double* d : {&p.distance, &p.zDistance, &p.wBound, &p.distanceBound}) *d = r.f64();
    o.rasterPos.push_back(p);
  }
  o.feedbackType = r.u32();
  const std::uint32_t fb = r.count(4, "feedback floats");
  o.feedback.resize(fb);
  for (float& f : o.feedback) f = r.f32();
  const std::uint32_t errs = r.count(4, "glErrors");
  for (std::uint32_t i = 0; i < errs; ++i) o.glErrors.push_back(r.u32());
  const std::uint32_t infos = r.count(8, "info pairs");
  for (std::uint32_t i = 0; i < infos; ++i) {
    std::string k = r.str();
    o.info.emplace_back(std::move(k), r.str());
  }
  if (r.left() != 0) throw Malformed(std::to_string(r.left()) + " stray bytes after the body");
}

void check_header(const std::string& bytes, std::uint64_t& bodyLen) {
  if (bytes.size() < kHeaderBytes)
    throw Malformed("truncated: " + std::to_string(bytes.size()) + " bytes, header needs " +
                    std::to_string(kHeaderBytes));
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) throw Malformed("bad magic (not an Outputs payload)");
  Reader r(bytes.data() + sizeof kMagic, bytes.size() - sizeof kMagic);
  const std::uint32_t version = r.u32();
  if (version != kSerializeVersion)
    throw Malformed("version " + std::to_string(version) + ", expected " + std::to_string(kSerializeVersion));
  bodyLen = r.u64();
  const std::uint64_t have = bytes.size() - kHeaderBytes;
  if (have < 8 || bodyLen > have - 8)
    throw Malformed("truncated: body needs " + std::to_string(bodyLen) + " bytes plus an 8-byte checksum, " +
                    std::to_string(have) + " left");
  if (bodyLen + 8 != have) throw Malformed(std::to_string(have - 8 - bodyLen) + " stray bytes after the checksum");
}

// A frame of another kind of payload: 4-byte magic, u64 body length, body, u64 FNV-1a of the body.
std::string framed(const char (&magic)[4], const std::string& body) {
  Writer w;
  w.bytes().append(magic, 4);
  w.u64(body.size());
  w.bytes() += body;
  w.u64(fnv1a(body.data(), body.size()));
  return std::move(w.bytes());
}

// The body of a frame made by framed(); throws Malformed.
std::string unframed(const char (&magic)[4], const std::string& bytes) {
  if (bytes.size() < 20 || std::memcmp(bytes.data(), magic, 4) != 0)
    throw Malformed("bad magic or truncated (" + std::to_string(bytes.size()) + " bytes)");
  Reader r(bytes.data() + 4, 8);
  const std::uint64_t n = r.u64();
  if (n != bytes.size() - 20) throw Malformed("body length " + std::to_string(n) + " does not match the frame");
  Reader tail(bytes.data() + 12 + n, 8);
  if (tail.u64() != fnv1a(bytes.data() + 12, n)) throw Malformed("checksum mismatch (corrupted payload)");
  return bytes.substr(12, n);
}

constexpr char kSceneMagic[4] = {'F', 'F', 'S', '2'};
constexpr char kRefMagic[4] = {'F', 'F', 'R', '2'};

}  // namespace

std::string serialize_scene(const Scene& s) {
  Writer w;
  w.str(s.file);
  w.str(s.name);
  w.i32(s.width);
  w.i32(s.height);
  w.u32(s.expect.feedbackType);  // the only expectation that changes what GL is asked to produce
  w.u32(static_cast<std::uint32_t>(s.calls.size()));
  // An array block (Call::data, shared by the calls that point into it) travels once: its number, then
  // its bytes the first time it is met; 0 for a call without one.
  std::map<const std::vector<std::uint8_t>*, std::uint32_t> blocks;
  for (const Call& c : s.calls) {
    w.u8(static_cast<std::uint8_t>(c.op));
    w.u32(static_cast<std::uint32_t>(c.e.size()));
    for (gl::Enum e : c.e) w.u32(static_cast<std::uint32_t>(e));
    w.u32(static_cast<std::uint32_t>(c.v.size()));
    for (float f : c.v) w.f32(f);
    w.i32(c.line);
    w.i32(c.column);
    if (!c.data) {
      w.u32(0);
      continue;
    }
    const auto [it, fresh] = blocks.emplace(c.data.get(), static_cast<std::uint32_t>(blocks.size() + 1));
    w.u32(it->second);
    if (fresh) w.str(std::string(c.data->begin(), c.data->end()));
  }
  return framed(kSceneMagic, w.bytes());
}

bool deserialize_scene(const std::string& bytes, Scene& s, std::string& err) {
  try {
    const std::string body = unframed(kSceneMagic, bytes);
    Reader r(body.data(), body.size());
    s = Scene{};
    s.file = r.str();
    s.name = r.str();
    s.width = r.i32();
    s.height = r.i32();
    s.expect.feedbackType = r.u32();
    const std::uint32_t n = r.count(21, "calls");  // op + two counts + line + column + block number
    s.calls.reserve(n);
    std::vector<std::shared_ptr<const std::vector<std::uint8_t>>> blocks;
    for (std::uint32_t i = 0; i < n; ++i) {
      Call c;
      c.op = static_cast<Op>(r.u8());
      const std::uint32_t ne = r.count(4, "enum arguments");
      for (std::uint32_t k = 0; k < ne; ++k) c.e.push_back(static_cast<gl::Enum>(r.u32()));
      const std::uint32_t nv = r.count(4, "numeric arguments");
      for (std::uint32_t k = 0; k < nv; ++k) c.v.push_back(r.f32());
      c.line = r.i32();
      c.column = r.i32();
      const std::uint32_t block = r.u32();
      if (block == blocks.size() + 1) {
        const std::string bytes = r.str();
        blocks.push_back(std::make_shared<const std::vector<std::uint8_t>>(bytes.begin(), bytes.end()));
      } else if (block > blocks.size()) {
        throw Malformed("array block " + std::to_string(block) + " used before it was sent");
      }
      if (block) c.data = blocks[block - 1];
      s.calls.push_back(std::move(c));
    }
    if (r.left() != 0) throw Malformed(std::to_string(r.left()) + " stray bytes after the scene");
    return true;
  } catch (const Malformed& e) {
    err = e.what();
    return false;
  }
}

std::string serialize_ref_answer(const Outputs& out, const ref::ErrorBounds& b, const ref::Magnitudes& m,
                                 const std::string& note) {
  Writer w;
  for (double d : {b.color, b.position, b.depth, b.gradient, b.clipW}) w.f64(d);
  w.str(b.derivation);
  w.u32(static_cast<std::uint32_t>(b.colorTieDraws.size()));
  for (int d : b.colorTieDraws) w.u32(static_cast<std::uint32_t>(d));
  for (double d : {m.clip, m.eye, m.extent}) w.f64(d);
  w.u32(static_cast<std::uint32_t>(m.subpixelBits));
  w.str(note);
  w.bytes() += serialize(out);
  return framed(kRefMagic, w.bytes());
}

bool deserialize_ref_answer(const std::string& bytes, Outputs& out, ref::ErrorBounds& b, ref::Magnitudes& m,
                            std::string& note, std::string& err) {
  try {
    const std::string body = unframed(kRefMagic, bytes);
    Reader r(body.data(), body.size());
    b.color = r.f64();
    b.position = r.f64();
    b.depth = r.f64();
    b.gradient = r.f64();
    b.clipW = r.f64();
    b.derivation = r.str();
    const std::uint32_t ties = r.u32();
    if (ties > r.left() / 4) throw Malformed("colour-tie count " + std::to_string(ties) + " beyond the answer");
    b.colorTieDraws.clear();
    for (std::uint32_t i = 0; i < ties; ++i) b.colorTieDraws.push_back(r.i32());
    m.clip = r.f64();
    m.eye = r.f64();
    m.extent = r.f64();
    m.subpixelBits = r.i32();
    note = r.str();
    return deserialize(body.substr(body.size() - r.left()), out, err);
  } catch (const Malformed& e) {
    err = e.what();
    return false;
  }
}

std::string serialize(const Outputs& out) {
  Writer body;
  write_body(body, out);
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.u32(kSerializeVersion);
  w.u64(body.bytes().size());
  w.bytes() += body.bytes();
  w.u64(fnv1a(body.bytes().data(), body.bytes().size()));
  return std::move(w.bytes());
}

bool deserialize(const std::string& bytes, Outputs& out, std::string& err) {
  try {
    std::uint64_t bodyLen = 0;
    check_header(bytes, bodyLen);
    const char* body = bytes.data() + kHeaderBytes;
    Reader tail(body + bodyLen, 8);
    if (tail.u64() != fnv1a(body, bodyLen)) throw Malformed("checksum mismatch (corrupted payload)");
    out = Outputs{};
    Reader r(body, bodyLen);
    read_body(r, out);
    return true;
  } catch (const Malformed& e) {
    err = e.what();
    return false;
  } catch (const std::bad_alloc&) {
    err = "allocation failed while decoding";
    return false;
  }
}

}  // namespace ff
