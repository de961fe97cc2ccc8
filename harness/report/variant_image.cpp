#include "harness/report/variant_image.h"

#include <filesystem>
#include <stdexcept>

#include "harness/judge/image_stats.h"

namespace ff {

std::string_view variant_name(NamedVariant v) {
  switch (v) {
#define FF_X(id, label, doc) \
  case NamedVariant::id: return #id;
    FF_NAMED_VARIANTS(FF_X)
#undef FF_X
  }
  return "?";
}

std::string_view variant_label(NamedVariant v) {
  switch (v) {
#define FF_X(id, label, doc) \
  case NamedVariant::id: return label;
    FF_NAMED_VARIANTS(FF_X)
#undef FF_X
  }
  return "?";
}

ref::Variants variants_for(NamedVariant v) {
  ref::Variants r;
  switch (v) {
    case NamedVariant::phong: r.shading = ref::Shading::Phong; break;
  }
  return r;
}

NamedVariant parse_named_variant(const std::string& name) {
  std::string known;
#define FF_X(id, label, doc)                \
  if (name == #id) return NamedVariant::id; \
  known += std::string(" ") + #id + " (" + doc + ")";
  FF_NAMED_VARIANTS(FF_X)
#undef FF_X
  throw std::invalid_argument("unknown variant '" + name + "'; known:" + known);
}

void write_variant_image(const Scene& s, NamedVariant v, Tier tier, const std::string& dir, const std::string& stem,
                         CaseResult& c) {
  RefOptions ro;
  ro.tier = tier;
  ro.variants = variants_for(v);
  const Outputs out = run_reference(s, ro).out;
  if (!has_pixels(out.image)) return;
  std::filesystem::create_directories(dir);
  const std::string path = (std::filesystem::path(dir) / (stem + ".variant.png")).string();
  write_png(out.image, path);
  c.extraImages[std::string(variant_label(v))] = path;
}

}  // namespace ff
