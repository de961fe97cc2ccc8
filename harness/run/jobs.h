// Parallel jobs of one run: forked processes, each writing its share to a file private to this run.
// A run owns <out>/.ffconform.lock (OutputDir, harness/run/output.h) while it writes into <out>, so a second run into
// the same folder refuses rather than interleaving; its job files live in <out>/.run-<run id>/, which only this run
// reads and which it removes at its end, so files of a killed earlier run are never merged.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "harness/report/results.h"

namespace ff {

// A unique id for this run: "<pid>-<time>-<random>".
std::string make_run_id();

struct JobsOutcome {
  RunResults merged;
  std::vector<std::string> problems;  // "job 1 killed by signal 9 (SIGKILL)", "job 0 lost its results: ..."
};

// Runs `work(k)` for k in [0, jobs) in forked processes (dying with the parent), each writing its
// RunResults to the run's private folder; merges what came back and removes the folder.
JobsOutcome run_jobs(int jobs, const std::string& outDir, const std::string& runId,
                     const std::function<RunResults(int)>& work, const std::function<void()>& onTick);

}  // namespace ff
