// `ffconform explore`: differential random search. Generates scenes (generator.h), judges each on
// every backend exactly as `ffconform run` does (scene_runner.h), classifies each non-PASS outcome by
// its signature (signature.h), reduces the first scene of each new signature (reducer.h) and writes
// DIR/found/<signature>.case, DIR/explore.json and DIR/explore.html.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "harness/explore/signature.h"

namespace ff::explore {

struct ExploreOptions {
  std::vector<std::string> backends = {"osmesa"};
  double seconds = 0;  // search budget (wall clock); 0: use `scenes`
  long scenes = 0;     // exactly scenes 0..scenes-1 (deterministic for a seed)
  std::uint64_t seed = 1;
  std::string outDir = "out/explore";
  std::string root = ".";  // repository root: cases/ and golden/deviations/
  int jobs = 1;
  double timeoutSeconds = 10;  // per worker run
  int reduceTests = 300;       // oracle runs per reduction at most
  double reduceSeconds = 120;  // and wall clock per reduction
  int maxReductions = 40;      // new signatures reduced at most (the rest are listed unreduced)
  bool quiet = false;
  std::string command;
};

// A known deviation of a backend: a case listed in golden/deviations/<backend>.txt, run here so its
// signature is known.
struct KnownClass {
  std::string caseName, section, reason;
  Signature sig;
};

// One signature found: the first scene showing it, its reduction, and how many scenes it explains.
struct Found {
  Signature sig;    // of the reduced case (the unreduced one's when not reduced)
  Signature first;  // of the first scene, unreduced
  long firstScene = -1;
  double firstSeconds = 0;  // search time when that scene finished
  long count = 0;           // scenes (per backend) it explains
  const KnownClass* known = nullptr;
  bool reduced = false;
  int callsBefore = 0, callsAfter = 0, tests = 0;
  double reduceSeconds = 0;
  std::string message;  // the reduced case's one-line difference
  std::string text;     // the reduced case as written to found/
  std::string file;     // DIR/found/<name>.case
};

struct ExploreSummary {
  long scenes = 0;  // scenes generated and run on every backend
  double searchSeconds = 0, totalSeconds = 0;
  long failingOutcomes = 0;  // (scene, backend) pairs with a signature
  long invalidScenes = 0;    // generated text the parser rejected (a generator bug)
  std::vector<std::string> invalidExamples;
  std::vector<KnownClass> knownClasses;
  std::vector<Found> found;
};

// Runs the whole exploration; returns 0 when it ran (whatever it found), 1 when the generator made
// an invalid scene.
int run_explore(const ExploreOptions& opt, ExploreSummary* out = nullptr);

// The signature of each case file on each backend, one line each: "<file> <signature>" ("PASS" when
// none), for checking that a found case still reproduces under `ffconform run`'s rules.
int classify_files(const std::vector<std::string>& files, const ExploreOptions& opt);

// explore.json and explore.html, from a summary (exposed for tests).
std::string summary_json(const ExploreSummary& s, const ExploreOptions& opt);
std::string summary_html(const ExploreSummary& s, const ExploreOptions& opt);

}  // namespace ff::explore
