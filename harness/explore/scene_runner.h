// The one place explore touches the runner: a thin adapter over harness/run's run_one, so a change
// of run_one's shape is re-pointed here and nowhere else. A scene is judged exactly as `ffconform run`
// judges a case file: the same workers, comparison layers, bounds, verdict function and deviation
// rules (the live reference at double, since a generated scene has no golden).
#pragma once
#include <string>

#include "harness/report/results.h"
#include "harness/run/runner.h"

namespace ff::explore {

class SceneRunner {
 public:
  // `workFile` is where the scene text is written for run_one (one per process: jobs never share it).
  SceneRunner(const std::string& root, double timeoutSeconds, std::string workFile);
  CaseResult run_text(const std::string& caseText, const std::string& backend) const;
  // A case file as `ffconform run` runs it (its golden).
  CaseResult run_file(const std::string& caseFile, const std::string& backend) const;
  // The backend's label as results name it ("osmesa" -> "osmesa-llvmpipe").
  static std::string label(const std::string& backend);

 private:
  CaseContext ctx_;
  std::string work_;
};

}  // namespace ff::explore
