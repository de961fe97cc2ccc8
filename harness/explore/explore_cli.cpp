#include "harness/explore/explore_cli.h"

#include <cstdio>
#include <stdexcept>

#include "harness/explore/explore.h"
#include "harness/explore/generator.h"

namespace ff::explore {

int explore_command(ExploreOptions o, const std::vector<std::string>& classify, bool classifying, long printIndex) {
  if (o.backends.empty()) throw std::invalid_argument("explore: --backend needs at least one backend");
  if (printIndex >= 0) {  // one generated scene's text, to read or to run as a case
    std::fputs(generate_scene(o.seed, static_cast<std::uint64_t>(printIndex)).c_str(), stdout);
    return 0;
  }
  if (classifying) {
    if (classify.empty()) throw std::invalid_argument("explore --classify needs case files");
    return classify_files(classify, o);
  }
  if ((o.seconds > 0) == (o.scenes > 0))
    throw std::invalid_argument("explore: give exactly one of --seconds N, --scenes N");
  if (o.jobs < 1) throw std::invalid_argument("explore: -j must be at least 1");
  ExploreSummary s;
  int rc = run_explore(o, &s);
  long known = 0;
  for (const Found& f : s.found) known += f.known != nullptr;
  std::fprintf(stderr,
               "explore: %ld scenes in %.1fs (%.2f/s), %zu signatures (%zu new, %ld known) -> %s/explore.html\n",
               s.scenes, s.searchSeconds, s.searchSeconds > 0 ? s.scenes / s.searchSeconds : 0, s.found.size(),
               s.found.size() - static_cast<size_t>(known), known, o.outDir.c_str());
  for (const std::string& e : s.invalidExamples)
    std::fprintf(stderr, "explore: invalid generated scene: %s\n", e.c_str());
  return rc;
}

}  // namespace ff::explore
