// Wall-clock seconds on the steady clock, for elapsed times (never for dates).
#pragma once
#include <chrono>

namespace ff {

inline double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace ff
