#include "harness/play/backend_spec.h"

#include <span>
#include <stdexcept>

#include "harness/base/suggest.h"

namespace ff {
namespace {

struct GlRow {
  const char* spelling;
  BackendSpec spec;
};

const GlRow kGlBackends[] = {
#define FF_X(spelling, name, driver, platform) {spelling, {name, driver, platform}},
    FF_GL_BACKENDS(FF_X)
#undef FF_X
};

// The mutant families: wrong references, legal controls, sensitivity mutants (ref/variant.h).
constexpr int kMutantFamilies = 3;
std::span<const ref::Mutant> mutant_list(int k) {
  using Span = std::span<const ref::Mutant>;
  return k == 0 ? Span(ref::kAllMutants) : k == 1 ? Span(ref::kLegalControls) : Span(ref::kSensitivityMutants);
}

[[noreturn]] void reject(const std::string& s, const std::vector<std::string>& valid, const std::string& what) {
  throw std::invalid_argument("unknown " + what + " '" + s + "'; " + did_you_mean(s, valid) + "expected " +
                              join_names(valid));
}

}  // namespace

std::string BackendSpec::label() const {
  if (platform == "device") return name + "-device";
  return driver.empty() ? name : name + "-" + driver;
}

std::string Backend::label() const {
  if (const auto* g = std::get_if<GlBackend>(&kind)) return g->label();
  if (const auto* t = std::get_if<RefTierBackend>(&kind)) return "ref:" + std::string(tier_name(t->tier));
  return "mutant:" + std::string(ref::mutant_name(std::get<MutantBackend>(kind).mutant));
}

std::vector<std::string> backend_spellings() {
  std::vector<std::string> out;
  for (const GlRow& r : kGlBackends) out.emplace_back(r.spelling);
  out.emplace_back("ref");
  for (Tier t : kAllTiers) out.push_back("ref:" + std::string(tier_name(t)));
  for (int k = 0; k < kMutantFamilies; ++k)
    for (ref::Mutant m : mutant_list(k)) out.push_back("mutant:" + std::string(ref::mutant_name(m)));
  return out;
}

Backend parse_any_backend(const std::string& s) {
  for (const GlRow& r : kGlBackends)
    if (s == r.spelling) return {r.spec};
  if (s == "ref") return {RefTierBackend{Tier::Double}};
  for (Tier t : kAllTiers)
    if (s == "ref:" + std::string(tier_name(t))) return {RefTierBackend{t}};
  for (int k = 0; k < kMutantFamilies; ++k)
    for (ref::Mutant m : mutant_list(k))
      if (s == "mutant:" + std::string(ref::mutant_name(m))) return {MutantBackend{m}};
  reject(s, backend_spellings(), "backend");
}

BackendSpec parse_backend(const std::string& s) {
  for (const GlRow& r : kGlBackends)
    if (s == r.spelling) return r.spec;
  std::vector<std::string> gl;
  for (const GlRow& r : kGlBackends) gl.emplace_back(r.spelling);
  reject(s, gl, "GL backend");
}

}  // namespace ff
