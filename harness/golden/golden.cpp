// Golden files: writing, reading and staleness (format in harness/golden/golden.h).
#include "harness/golden/golden.h"

#include <OpenImageIO/imageio.h>

#include <cctype>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "harness/base/atomic_file.h"
#include "harness/base/excerpt.h"
#include "harness/base/read_file.h"

namespace ff {
namespace fs = std::filesystem;

namespace {

// A double as text that strtod reads back bit for bit: "0", "1", or C99 hex float. NaN loses its
// payload (strtod gives the default quiet NaN); the reference produces no NaN on conformance cases.
std::string hex_double(double d) {
  if (d == 0 && !std::signbit(d)) return "0";
  if (d == 1) return "1";
  char b[40];
  std::snprintf(b, sizeof b, "%a", d);
  return b;
}

double parse_double(const std::string& tok, const std::string& where, int line) {
  char* end = nullptr;
  double d = std::strtod(tok.c_str(), &end);
  if (tok.empty() || *end != '\0')
    throw std::runtime_error(where + ":" + std::to_string(line) + ": bad number '" + excerpt(tok) + "'");
  return d;
}

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;

std::uint64_t fnv1a64(std::string_view s, std::uint64_t h = kFnvOffset) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool has_image(const Image& img) {
  return img.width > 0 && img.height > 0 && img.rgba.size() == size_t(img.width) * img.height * 4;
}

bool image_is_zero(const Image& img) {
  for (float f : img.rgba)
    if (f != 0.0f || std::signbit(f)) return false;
  return true;
}

// Run-length encoding of a per-pixel byte map (the coverage classes, the writer counts):
// "<name> <runs>" then "<value>:<count>" tokens, 16 per line.
template <class T>
std::string rle_record(const char* name, const std::vector<T>& values) {
  std::vector<std::pair<int, size_t>> runs;
  for (T c : values) {
    if (!runs.empty() && runs.back().first == int(c))
      ++runs.back().second;
    else
      runs.push_back({int(c), 1});
  }
  std::string s = std::string(name) + " " + std::to_string(runs.size()) + "\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    s += std::to_string(runs[i].first) + ":" + std::to_string(runs[i].second);
    s += (i % 16 == 15 || i + 1 == runs.size()) ? "\n" : " ";
  }
  return s;
}

std::string image_hex_record(const Image& img) {
  std::string body;
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.at(x, y);
      if (p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0 && !std::signbit(p[0] + p[1] + p[2] + p[3])) continue;
      ++n;
      body += std::to_string(x) + " " + std::to_string(y);
      for (int k = 0; k < 4; ++k) {
        body += ' ';
        body += hex_double(p[k]);
      }
      body += "\n";
    }
  return std::string("image hex ") + std::to_string(n) + "\n" + body;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

void write_exr(const Image& img, const std::string& path) {
  replace_file_atomic(path, ".exr", [&](const std::string& tmp) {
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out) throw std::runtime_error(std::string("OpenImageIO cannot write EXR: ") + OIIO::geterror());
    OIIO::ImageSpec spec(img.width, img.height, 4, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    spec.attribute("DateTime", "");  // OpenImageIO stamps the time otherwise: re-blessing must not churn bytes
    if (!out->open(tmp, spec)) throw std::runtime_error(tmp + ": " + out->geterror());
    // EXR rows run top to bottom; ff::Image row 0 is the bottom.
    const std::ptrdiff_t row = std::ptrdiff_t(img.width) * 4 * sizeof(float);
    const float* last = img.rgba.data() + size_t(img.height - 1) * img.width * 4;
    if (!out->write_image(OIIO::TypeDesc::FLOAT, last, OIIO::AutoStride, -row))
      throw std::runtime_error(tmp + ": " + out->geterror());
    out->close();
  });
}

void read_exr(const std::string& path, Image& img) {
  // Regular files only, and no bigger than the float image itself could need (plus headers): a
  // link to /dev/zero or a FIFO in golden/ must not reach the decoder.
  const std::string kind = file_kind(path);
  if (kind != "regular file")
    throw std::runtime_error(path + ": " +
                             (kind.empty() ? std::string("cannot open") : "not a regular file (a " + kind + ")"));
  const std::uintmax_t limit = std::uintmax_t(img.width) * img.height * 16 * 2 + (1u << 20);
  if (fs::file_size(path) > limit)
    throw std::runtime_error(path + ": " + std::to_string(fs::file_size(path)) + " bytes, over the limit of " +
                             std::to_string(limit) + " bytes for a " + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + " image");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != img.width || spec.height != img.height || spec.nchannels != 4)
    throw std::runtime_error(path + ": image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                             "x" + std::to_string(spec.nchannels) + ", golden says " + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + "x4");
  const std::ptrdiff_t row = std::ptrdiff_t(img.width) * 4 * sizeof(float);
  float* last = img.rgba.data() + size_t(img.height - 1) * img.width * 4;
  if (!in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, last, OIIO::AutoStride, -row))
    throw std::runtime_error(path + ": " + in->geterror());
  in->close();
}

// The golden's bytes before any parsing: no BOM, NUL or carriage return (the writer makes none),
// each refused with its line.
void check_plain_text(const std::string& text, const std::string& where) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0)
    throw std::runtime_error(where + ":1: byte-order mark (not written by bless)");
  int line = 1;
  for (char c : text) {
    if (c == '\n') ++line;
    if (c == '\0') throw std::runtime_error(where + ":" + std::to_string(line) + ": NUL byte");
    if (c == '\r') throw std::runtime_error(where + ":" + std::to_string(line) + ": carriage return (CRLF line ends?)");
  }
}

}  // namespace

// The text and the calls it expands to: a change in what @mesh generates for the same text (a
// generator fix, or a compiler that rounds differently) makes the golden stale instead of silently
// comparing the oracle of one input with a run on another.
std::string case_input_hash(const Scene& s) {
  std::uint64_t h = fnv1a64(s.text);
  for (const Call& c : s.calls) {
    const int op = static_cast<int>(c.op);
    h = fnv1a64(std::string_view(reinterpret_cast<const char*>(&op), sizeof op), h);
    for (gl::Enum e : c.e) h = fnv1a64(std::string_view(reinterpret_cast<const char*>(&e), sizeof e), h);
    for (float f : c.v) h = fnv1a64(std::string_view(reinterpret_cast<const char*>(&f), sizeof f), h);
  }
  char b[32];
  std::snprintf(b, sizeof b, "fnv1a64:%016" PRIx64, h);
  return b;
}

std::string golden_dir(const std::string& root) { return root + "/golden/cases"; }
std::string golden_path(const std::string& root, const Scene& s) { return golden_dir(root) + "/" + s.name + ".golden"; }

std::string golden_text(const Golden& g, const std::string& imageRecord) {
  std::string t = std::string("ffconform-golden ") + std::to_string(kGoldenFormat) + "\n";
  t += std::string("case ") + g.caseName + "\n";
  t += std::string("input-hash ") + g.inputHash + "\n";
  t += std::string("ref-version ") + g.refVersion + "\n";
  t += std::string("tier ") + g.tier + "\n";
  t += std::string("size ") + std::to_string(g.out.image.width) + " " + std::to_string(g.out.image.height) + "\n";
  t += std::string("bounds ") + hex_double(g.bounds.color) + " " + hex_double(g.bounds.position) + " " +
       hex_double(g.bounds.depth) + " " + hex_double(g.bounds.gradient) + " " + hex_double(g.bounds.clipW) + "\n";
  t += std::string("derivation ") + one_line(g.bounds.derivation) + "\n";
  t += std::string("color-ties ") + std::to_string(g.bounds.colorTieDraws.size());
  for (int d : g.bounds.colorTieDraws) t += " " + std::to_string(d);
  t += "\n";
  t += std::string("errors ") + std::to_string(g.out.glErrors.size());
  for (auto e : g.out.glErrors) t += std::string(" ") + std::to_string(e);
  t += std::string("\nprimitives ") + std::to_string(g.out.primitives.size()) + "\n";
  for (const OutPrimitive& p : g.out.primitives) {
    t += std::string("p ") + std::to_string(int(p.kind)) + " " + std::to_string(p.drawIndex) + " " +
         std::to_string(p.v.size()) + "\n";
    for (const OutVertex& v : p.v) {
      t += std::string("v ") + hex_double(v.x) + " " + hex_double(v.y) + " " + hex_double(v.z) + " " + hex_double(v.w);
      for (double c : v.color) {
        t += ' ';
        t += hex_double(c);
      }
      for (double c : v.secondary) {
        t += ' ';
        t += hex_double(c);
      }
      t += "\n";
    }
  }
  t += std::string("raster ") + std::to_string(g.out.rasterPos.size()) + "\n";
  for (const RasterPosRecord& r : g.out.rasterPos) {
    t += std::string("r ") + (r.valid ? "1" : "0");
    for (const double* a : {r.pos, r.color, r.secondary})
      for (int k = 0; k < 4; ++k) t += " " + hex_double(a[k]);
    for (double d : {r.distance, r.zDistance, r.wBound, r.distanceBound}) t += " " + hex_double(d);
    t += "\n";
  }
  t += rle_record("coverage", g.out.coverage);
  t += rle_record("writers", g.out.writers);
  t += imageRecord;
  if (!imageRecord.empty() && imageRecord.back() != '\n') t += "\n";
  t += "end\n";
  return t;
}

Golden parse_golden_text(const std::string& text, const std::string& where, std::string* exrName) {
  Golden g;
  std::istringstream in(text);
  std::string lineText;
  int line = 0;
  auto fail = [&](const std::string& why) -> std::runtime_error {
    return std::runtime_error(where + ":" + std::to_string(line) + ": " + why);
  };
  check_plain_text(text, where);
  // Strict: the key at the very start of the line, then one space and the value, or nothing.
  auto next = [&](const char* key) {
    if (!std::getline(in, lineText)) throw fail(std::string("truncated: expected '") + key + "'");
    ++line;
    const std::size_t n = std::strlen(key);
    if (lineText.compare(0, n, key) != 0 || (lineText.size() > n && lineText[n] != ' '))
      throw fail(std::string("expected '") + key + "', found '" + excerpt(lineText.substr(0, lineText.find(' '))) +
                 "'");
    return lineText.size() > n ? lineText.substr(n + 1) : std::string();
  };
  auto words = [](const std::string& s) {
    std::vector<std::string> w;
    std::istringstream ss(s);
    for (std::string t; ss >> t;) w.push_back(t);
    return w;
  };
  auto num = [&](const std::string& t) { return parse_double(t, where, line); };
  auto count = [&](const std::string& t) {
    char* end = nullptr;
    long long v = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || !std::isdigit(static_cast<unsigned char>(t[0])) || *end || v < 0 || v > (1ll << 40))
      throw fail(std::string("bad count '") + excerpt(t) + "'");
    return static_cast<size_t>(v);
  };
  // Format 3 (no clip-w bound, no raster record) stays readable: its cases use neither.
  const std::string format = next("ffconform-golden");
  if (format != std::to_string(kGoldenFormat) && format != "3") throw fail("unsupported golden format");
  const bool v3 = format == "3";
  g.caseName = next("case");
  g.inputHash = next("input-hash");
  g.refVersion = next("ref-version");
  g.tier = next("tier");
  auto sz = words(next("size"));
  if (sz.size() != 2) throw fail("size needs 2 numbers");
  const size_t w = count(sz[0]), h = count(sz[1]);
  if (w < 1 || w > kMaxGoldenSide || h < 1 || h > kMaxGoldenSide)
    throw fail("size " + sz[0] + "x" + sz[1] + " outside 1.." + std::to_string(kMaxGoldenSide) + " (the @size range)");
  g.out.image.width = int(w);
  g.out.image.height = int(h);
  const size_t pixels = size_t(g.out.image.width) * g.out.image.height;
  g.out.image.rgba.assign(pixels * 4, 0.0f);
  auto b = words(next("bounds"));
  if (b.size() != (v3 ? 4u : 5u)) throw fail(v3 ? "bounds needs 4 numbers" : "bounds needs 5 numbers");
  if (!v3) g.bounds.clipW = num(b[4]);
  g.bounds.color = num(b[0]);
  g.bounds.position = num(b[1]);
  g.bounds.depth = num(b[2]);
  g.bounds.gradient = num(b[3]);
  g.bounds.derivation = next("derivation");
  auto ties = words(next("color-ties"));
  if (ties.empty() || count(ties[0]) != ties.size() - 1) throw fail("color-ties: count does not match");
  for (size_t i = 1; i < ties.size(); ++i) g.bounds.colorTieDraws.push_back(int(count(ties[i])));
  auto e = words(next("errors"));
  if (e.empty() || count(e[0]) != e.size() - 1) throw fail("errors: count does not match");
  for (size_t i = 1; i < e.size(); ++i) g.out.glErrors.push_back(std::uint32_t(count(e[i])));
  size_t np = count(next("primitives"));
  for (size_t i = 0; i < np; ++i) {
    auto p = words(next("p"));
    if (p.size() != 3 || count(p[0]) > 3) throw fail("p needs kind (0-3), drawIndex, nverts");
    OutPrimitive prim;
    prim.kind = PrimKind(count(p[0]));
    prim.drawIndex = int(count(p[1]));
    size_t nv = count(p[2]);
    for (size_t j = 0; j < nv; ++j) {
      auto v = words(next("v"));
      if (v.size() != 12) throw fail("v needs 12 numbers");
      OutVertex o;
      o.x = num(v[0]);
      o.y = num(v[1]);
      o.z = num(v[2]);
      o.w = num(v[3]);
      for (int k = 0; k < 4; ++k) {
        o.color[k] = num(v[4 + k]);
        o.secondary[k] = num(v[8 + k]);
      }
      prim.v.push_back(o);
    }
    g.out.primitives.push_back(std::move(prim));
  }
  const size_t nr = v3 ? 0 : count(next("raster"));
  for (size_t i = 0; i < nr; ++i) {
    auto v = words(next("r"));
    if (v.size() != 17 || (v[0] != "0" && v[0] != "1")) throw fail("r needs valid (0/1) and 16 numbers");
    RasterPosRecord r;
    r.valid = v[0] == "1";
    for (int k = 0; k < 4; ++k) {
      r.pos[k] = num(v[1 + k]);
      r.color[k] = num(v[5 + k]);
      r.secondary[k] = num(v[9 + k]);
    }
    r.distance = num(v[13]);
    r.zDistance = num(v[14]);
    r.wBound = num(v[15]);
    r.distanceBound = num(v[16]);
    g.out.rasterPos.push_back(r);
  }
  // A run-length record of per-pixel values no larger than maxValue (rle_record).
  auto rle = [&](const char* key, size_t maxValue, auto& out) {
    using T = typename std::decay_t<decltype(out)>::value_type;
    const size_t runs = count(next(key));
    for (size_t r = 0; r < runs;) {
      if (!std::getline(in, lineText)) throw fail(std::string("truncated ") + key);
      ++line;
      for (const auto& tok : words(lineText)) {
        auto colon = tok.find(':');
        if (colon == std::string::npos) throw fail(std::string(key) + " run '" + tok + "' is not value:count");
        size_t v = count(tok.substr(0, colon)), n = count(tok.substr(colon + 1));
        if (v > maxValue || out.size() + n > pixels) throw fail(std::string(key) + " run '" + tok + "' out of range");
        out.insert(out.end(), n, T(v));
        ++r;
      }
    }
    if (runs && out.size() != pixels)
      throw fail(std::string(key) + " covers " + std::to_string(out.size()) + " of " + std::to_string(pixels) +
                 " pixels");
  };
  rle("coverage", static_cast<size_t>(Coverage::Must), g.out.coverage);
  rle("writers", 255, g.out.writers);
  auto im = words(next("image"));
  if (im.empty()) throw fail("image needs none|exr|hex");
  if (im[0] == "exr") {
    if (im.size() != 2) throw fail("image exr needs a file name");
    // Only the golden's own <stem>.exr beside it: no other path is ever opened.
    const std::string own = fs::path(where).stem().string() + ".exr";
    if (im[1] != own) throw fail("image exr names '" + excerpt(im[1]) + "', not this golden's own '" + own + "'");
    if (exrName) *exrName = im[1];
  } else if (im[0] == "hex") {
    if (im.size() != 2) throw fail("image hex needs a count");
    size_t n = count(im[1]);
    for (size_t i = 0; i < n; ++i) {
      if (!std::getline(in, lineText)) throw fail("truncated image");
      ++line;
      auto px = words(lineText);
      if (px.size() != 6) throw fail("pixel needs x y r g b a");
      size_t x = count(px[0]), y = count(px[1]);
      if (x >= size_t(g.out.image.width) || y >= size_t(g.out.image.height)) throw fail("pixel outside the image");
      float* p = g.out.image.at(int(x), int(y));
      for (int k = 0; k < 4; ++k) p[k] = float(num(px[2 + k]));
    }
  } else if (im[0] != "none") {
    throw fail("image must be none, exr or hex");
  }
  next("end");
  if (std::getline(in, lineText)) throw fail("text after 'end'");
  return g;
}

std::optional<Golden> load_golden(const std::string& root, const Scene& s) {
  const std::string path = golden_path(root, s);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return std::nullopt;  // a dangling link is not "absent"
  std::string exr;
  Golden g = parse_golden_text(read_regular_file(path, kMaxGoldenBytes), path, &exr);
  if (g.caseName != s.name)
    throw std::runtime_error(path + ":2: golden of case '" + excerpt(g.caseName) + "', not '" + s.name + "'");
  if (!exr.empty()) read_exr((fs::path(path).parent_path() / exr).string(), g.out.image);
  return g;
}

std::string golden_staleness(const Golden& g, const Scene& s) {
  std::string why;
  const std::string h = case_input_hash(s);
  if (g.inputHash != h)
    why = std::string("case text or its generated calls changed (") + g.inputHash + " -> " + h + ")";
  if (g.refVersion != kRefVersion)
    why += (why.empty() ? "" : "; ") + std::string("reference version ") + g.refVersion + " -> " +
           std::string(kRefVersion);
  return why;
}

bool golden_is_stale(const Golden& g, const Scene& s) { return !golden_staleness(g, s).empty(); }

void write_golden(const std::string& root, const Scene& s, const RefRun& run, Tier tier) {
  Golden g;
  g.caseName = s.name;
  g.out = run.out;
  g.bounds = run.bounds;
  g.refVersion = std::string(kRefVersion);
  g.inputHash = case_input_hash(s);
  g.tier = std::string(tier_name(tier));
  const fs::path path = golden_path(root, s);
  fs::create_directories(path.parent_path());
  const std::string exrName = path.stem().string() + ".exr";
  const fs::path exrPath = path.parent_path() / exrName;
  std::string imageRecord;
  if (!has_image(g.out.image) || image_is_zero(g.out.image)) {
    imageRecord = "image none\n";
  } else {
    const std::string hex = image_hex_record(g.out.image);
    // Sparse images (points, thin lines) are smaller as text; dense ones go to EXR.
    const size_t rawBytes = g.out.image.rgba.size() * sizeof(float);
    if (hex.size() < rawBytes / 2) {
      imageRecord = hex;
    } else {
      write_exr(g.out.image, exrPath.string());
      imageRecord = std::string("image exr ") + exrName + "\n";
    }
  }
  if (imageRecord.rfind("image exr", 0) != 0 && fs::exists(exrPath)) fs::remove(exrPath);
  write_file_atomic(path.string(), golden_text(g, imageRecord));
}

void write_golden(const std::string& root, const Scene& s, const RefRun& run) {
  write_golden(root, s, run, Tier::Mpfr);
}

}  // namespace ff
