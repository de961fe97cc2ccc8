#include "harness/worker/contained_reference.h"

#include "harness/worker/serialize.h"

namespace ff {

WorkerResult run_reference_contained(const std::function<RefRun(std::string& note)>& produce,
                                     const WorkerLimits& limits, RefRun& run, std::string& note) {
  std::string payload;
  WorkerResult w = run_contained(
      [&] {
        std::string n;
        RefRun r = produce(n);
        return serialize_ref_answer(r.out, r.bounds, r.magnitudes, n);
      },
      limits, payload);
  if (w.status != WorkerStatus::Ok) return w;
  std::string err;
  run = RefRun{};
  if (!deserialize_ref_answer(payload, run.out, run.bounds, run.magnitudes, note, err)) {
    w.status = WorkerStatus::BadOutput;
    w.message = "malformed reference answer (" + std::to_string(payload.size()) + " bytes): " + err;
  }
  return w;
}

}  // namespace ff
