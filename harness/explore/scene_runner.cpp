#include "harness/explore/scene_runner.h"

#include <filesystem>

#include "harness/base/atomic_file.h"
#include "harness/play/backend_spec.h"

namespace ff::explore {

SceneRunner::SceneRunner(const std::string& root, double timeoutSeconds, std::string workFile)
    : work_(std::move(workFile)) {
  ctx_.root = root;
  ctx_.timeoutSeconds = timeoutSeconds;
  std::filesystem::create_directories(std::filesystem::path(work_).parent_path());
}

CaseResult SceneRunner::run_text(const std::string& caseText, const std::string& backend) const {
  write_file_atomic(work_, caseText);
  CaseContext live = ctx_;
  live.liveReference = true;  // a generated scene has no golden
  return run_one(work_, parse_any_backend(backend), live);
}

CaseResult SceneRunner::run_file(const std::string& caseFile, const std::string& backend) const {
  return run_one(caseFile, parse_any_backend(backend), ctx_);
}

std::string SceneRunner::label(const std::string& backend) { return parse_any_backend(backend).label(); }

}  // namespace ff::explore
