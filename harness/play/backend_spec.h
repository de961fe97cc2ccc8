// What a run targets, parsed once from its spelling: a real GL driver (window system + Gallium
// driver), a reference tier played as the implementation, or a mutant reference. Every spelling comes
// from one list per kind (FF_GL_BACKENDS here, FF_TIERS in tier.h, ref::kAllMutants), and so do the
// help text and the did-you-mean of a misspelt one.
#pragma once
#include <string>
#include <variant>
#include <vector>

#include "harness/play/tier.h"
#include "ref/variant.h"

namespace ff {

// spelling, window system, Gallium driver ("" = the device's own GPU driver), EGL platform
#define FF_GL_BACKENDS(X)                             \
  X("osmesa", "osmesa", "llvmpipe", "")               \
  X("osmesa:llvmpipe", "osmesa", "llvmpipe", "")      \
  X("osmesa:softpipe", "osmesa", "softpipe", "")      \
  X("egl", "egl", "llvmpipe", "surfaceless")          \
  X("egl:llvmpipe", "egl", "llvmpipe", "surfaceless") \
  X("egl:softpipe", "egl", "softpipe", "surfaceless") \
  X("egl-device", "egl", "", "device")

// A real-GL backend: the worker opens it (harness/worker).
struct BackendSpec {
  std::string name;      // "osmesa" | "egl"
  std::string driver;    // "llvmpipe" | "softpipe" (sets GALLIUM_DRIVER) | "" (egl device: GPU driver)
  std::string platform;  // egl: "surfaceless" | "device"; empty for osmesa
  // Readable id used in reports and deviation lists: "osmesa-llvmpipe", "egl-softpipe", "egl-device".
  std::string label() const;
};
using GlBackend = BackendSpec;

// A reference tier played as the implementation under test ("ref:<tier>", "ref" = ref:double).
struct RefTierBackend {
  Tier tier = Tier::Double;
};
// A deliberately wrong (or legal-control) reference, played at float as a GL implementation would.
struct MutantBackend {
  ref::Mutant mutant = ref::Mutant::None;
};

struct Backend {
  std::variant<GlBackend, RefTierBackend, MutantBackend> kind;
  bool is_gl() const { return std::holds_alternative<GlBackend>(kind); }
  // "osmesa-llvmpipe", "ref:float", "mutant:no-normalize": the name in results and deviation lists.
  std::string label() const;
};

// Every accepted spelling ("ref:<tier>" and "mutant:<name>" spelt out), for help and hints.
std::vector<std::string> backend_spellings();

// Parses any spelling; throws std::invalid_argument with a did-you-mean over backend_spellings().
Backend parse_any_backend(const std::string& s);

// A real-GL spelling only (the worker's and the GL tests' entry); throws std::invalid_argument.
BackendSpec parse_backend(const std::string& s);

}  // namespace ff
