#include "harness/explore/explore_cli.h"

#include <cstdio>
#include <stdexcept>

#include "harness/explore/explore.h"
#include "harness/explore/generator.h"

namespace ff::explore {

namespace {

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  size_t p = 0;
  while (p <= s.size()) {
    size_t q = s.find(',', p);
    if (q == std::string::npos) q = s.size();
    if (q > p) out.push_back(s.substr(p, q - p));
    p = q + 1;
  }
  return out;
}

template <class T>
T number(const std::string& opt, const std::string& v) {
  size_t used = 0;
  T x{};
  try {
    if constexpr (std::is_floating_point_v<T>)
      x = static_cast<T>(std::stod(v, &used));
    else
      x = static_cast<T>(std::stoull(v, &used));
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty()) throw std::invalid_argument("option " + opt + ": '" + v + "' is not a number");
  return x;
}

}  // namespace

int explore_main(const std::vector<std::string>& args) {
  ExploreOptions o;
  o.command = "ffconform explore";
  for (const std::string& a : args) o.command += " " + a;
  std::vector<std::string> classify;
  bool classifying = false;
  long printIndex = -1;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto need = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument("option " + a + " needs a value");
      return args[++i];
    };
    if (a == "--backend" || a == "--backends")
      o.backends = split_commas(need());
    else if (a == "--seconds")
      o.seconds = number<double>(a, need());
    else if (a == "--scenes")
      o.scenes = number<long>(a, need());
    else if (a == "--seed")
      o.seed = number<std::uint64_t>(a, need());
    else if (a == "--out")
      o.outDir = need();
    else if (a == "-j" || a == "--jobs")
      o.jobs = number<int>(a, need());
    else if (a == "--timeout")
      o.timeoutSeconds = number<double>(a, need());
    else if (a == "--reduce-runs")
      o.reduceTests = number<int>(a, need());
    else if (a == "--reduce-seconds")
      o.reduceSeconds = number<double>(a, need());
    else if (a == "--max-reductions")
      o.maxReductions = number<int>(a, need());
    else if (a == "--root")
      o.root = need();
    else if (a == "--quiet")
      o.quiet = true;
    else if (a == "--classify")
      classifying = true;
    else if (a == "--print")
      printIndex = number<long>(a, need());
    else if (classifying && a.rfind("-", 0) != 0)
      classify.push_back(a);
    else
      throw std::invalid_argument("explore: unknown option '" + a + "'");
  }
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
