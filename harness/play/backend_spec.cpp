#include "harness/play/backend_spec.h"

#include <stdexcept>

namespace ff {

std::string BackendSpec::label() const {
  if (platform == "device") return name + "-device";
  return driver.empty() ? name : name + "-" + driver;
}

namespace {

bool is_software_driver(const std::string& d) { return d == "llvmpipe" || d == "softpipe"; }

[[noreturn]] void reject(const std::string& s, const std::string& why) {
  throw std::invalid_argument("unknown backend '" + s + "' (" + why +
                              "); expected osmesa, osmesa:softpipe, egl, egl:softpipe or egl-device");
}

}  // namespace

BackendSpec parse_backend(const std::string& s) {
  if (s == "egl-device") return {"egl", "", "device"};
  const auto colon = s.find(':');
  const std::string name = s.substr(0, colon);
  const std::string driver = colon == std::string::npos ? "llvmpipe" : s.substr(colon + 1);
  if (name != "osmesa" && name != "egl") reject(s, "window system must be osmesa or egl");
  if (!is_software_driver(driver)) reject(s, "driver must be llvmpipe or softpipe");
  return {name, driver, name == "egl" ? "surfaceless" : ""};
}

}  // namespace ff
