#include "harness/explore/scene_runner.h"

#include <filesystem>

#include "harness/base/atomic_file.h"
#include "harness/play/backend_spec.h"

namespace ff::explore {

SceneRunner::SceneRunner(const RunOptions& base, std::string workFile) : opt_(base), work_(std::move(workFile)) {
  opt_.useGolden = false;  // a generated scene has none; a found case is judged as explore judged it
  std::filesystem::create_directories(std::filesystem::path(work_).parent_path());
}

CaseResult SceneRunner::run_text(const std::string& caseText, const std::string& backend) const {
  write_file_atomic(work_, caseText);
  return run_one(work_, backend, opt_, false);
}

CaseResult SceneRunner::run_file(const std::string& caseFile, const std::string& backend) const {
  RunOptions o = opt_;
  o.useGolden = true;  // a catalogue case: judged as `ffconform run` judges it
  return run_one(caseFile, backend, o, false);
}

std::string SceneRunner::label(const std::string& backend) {
  if (backend.rfind("ref", 0) == 0 || backend.rfind("mutant:", 0) == 0) return backend;
  return parse_backend(backend).label();
}

}  // namespace ff::explore
