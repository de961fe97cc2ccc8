// Which project root the cases' goldens and deviation lists come from.
#include <filesystem>
#include <set>
#include <stdexcept>

#include "harness/run/runner.h"

namespace fs = std::filesystem;

namespace ff {
namespace {

bool is_root(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p / "cases", ec) && fs::is_directory(p / "golden", ec);
}

// The nearest ancestor of `file` (itself excluded) holding cases/ and golden/, or "".
fs::path root_above(const std::string& file) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(file, ec), ec);
  for (p = p.parent_path(); !p.empty(); p = p.parent_path()) {
    if (is_root(p)) return p;
    if (p == p.root_path()) break;
  }
  return {};
}

}  // namespace

std::string find_project_root(const std::vector<std::string>& caseFiles, const std::string& explicitRoot) {
  if (!explicitRoot.empty()) {
    std::error_code ec;
    if (!fs::is_directory(fs::path(explicitRoot) / "golden", ec))
      throw std::invalid_argument("--root " + explicitRoot + " holds no golden/ folder");
    return fs::weakly_canonical(fs::absolute(explicitRoot), ec).string();
  }
  fs::path root;
  std::string first;
  for (const std::string& f : caseFiles) {
    const fs::path r = root_above(f);
    if (r.empty()) continue;
    if (root.empty()) {
      root = r;
      first = f;
    } else if (r != root) {
      throw std::invalid_argument("the cases come from two project roots (" + root.string() + " for " + first + ", " +
                                  r.string() + " for " + f + "); run them separately or pass --root");
    }
  }
  return root.string();
}

}  // namespace ff
