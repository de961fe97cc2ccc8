// The reference computed in a child of its own, under the same limits as a GL worker: a scene that
// would rasterize for minutes, allocate gigabytes or crash the reference ends as that case's
// TIMEOUT, RESOURCE-LIMIT or failure, and the run goes on.
#pragma once
#include <functional>
#include <string>

#include "harness/play/ref_context.h"
#include "harness/worker/worker.h"

namespace ff {

// Runs `produce` (which returns the reference's RefRun and sets a one-line note, e.g. where the
// outputs came from) in a forked child under `limits`; on Ok fills `run` (outputs and bounds; not
// the per-vertex features) and `note`. Any other status: the child's fate, as run_contained says.
WorkerResult run_reference_contained(const std::function<RefRun(std::string& note)>& produce,
                                     const WorkerLimits& limits, RefRun& run, std::string& note);

}  // namespace ff
