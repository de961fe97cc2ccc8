// Which real-GL backend a run targets: window-system binding (OSMesa | EGL) plus Gallium driver.
#pragma once
#include <string>

namespace ff {

struct BackendSpec {
  std::string name;      // "osmesa" | "egl"
  std::string driver;    // "llvmpipe" | "softpipe" (sets GALLIUM_DRIVER) | "" (egl device: GPU driver)
  std::string platform;  // egl: "surfaceless" (default) | "device"; empty for osmesa
  // Readable id used in reports and deviation lists: "osmesa-llvmpipe", "egl-softpipe", "egl-device".
  std::string label() const;
};

// Accepts "osmesa", "osmesa:llvmpipe", "osmesa:softpipe", "egl", "egl:llvmpipe", "egl:softpipe",
// "egl-device". Throws std::invalid_argument naming the accepted spellings.
BackendSpec parse_backend(const std::string& s);

}  // namespace ff
