// `ffconform bench` (docs/bench.md). Work in progress.
#include "harness/bench.h"

#include <cstdio>

namespace ff {
int bench_main(const std::vector<std::string>&) {
  std::fprintf(stderr, "ffconform bench: not yet built\n");
  return 2;
}
}  // namespace ff
