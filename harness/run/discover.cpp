#include "harness/run/discover.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "harness/base/excerpt.h"
#include "harness/base/read_file.h"
#include "harness/case/parser.h"
#include "harness/run/runner.h"

namespace fs = std::filesystem;

namespace ff {
namespace {

std::string link_target(const std::string& path) {
  std::error_code ec;
  const fs::path t = fs::read_symlink(path, ec);
  return ec ? std::string("?") : excerpt(t.string());
}

// Why a path whose stat() failed (errno e) cannot be read.
std::string stat_failure(const std::string& path, int e) {
  struct stat l {};
  const bool isLink = ::lstat(path.c_str(), &l) == 0 && S_ISLNK(l.st_mode);
  if (e == ELOOP) return "symbolic link loop (too many levels of symbolic links)";
  if (isLink && e == ENOENT) return "dangling symbolic link to '" + link_target(path) + "'";
  if (e == ENOENT) return "no such file";
  return std::strerror(e);
}

struct Walker {
  std::vector<DiscoveredInput> found;

  void add(const std::string& path, std::string problem) {
    found.push_back({fs::path(path).lexically_normal().string(), std::move(problem)});
  }

  // One folder's entries; sub-folders recursively (not through links).
  void walk(const fs::path& dir) {
    std::error_code ec;
    fs::directory_iterator it(dir, ec), end;
    if (ec) {
      add(dir.string(), "cannot read folder: " + ec.message());
      return;
    }
    for (; it != end; it.increment(ec)) {
      if (ec) {
        add(dir.string(), "cannot read folder: " + ec.message());
        return;
      }
      const std::string p = it->path().string();
      struct stat l {};
      if (::lstat(p.c_str(), &l) != 0) {
        add(p, stat_failure(p, errno));
        continue;
      }
      if (S_ISDIR(l.st_mode)) {
        walk(it->path());
        continue;
      }
      const bool caseName = it->path().extension() == ".case";
      if (S_ISREG(l.st_mode)) {
        if (caseName) add(p, "");
        continue;
      }
      if (S_ISLNK(l.st_mode)) {
        struct stat t {};
        if (::stat(p.c_str(), &t) != 0) {
          add(p, stat_failure(p, errno));
          continue;
        }
        if (S_ISDIR(t.st_mode)) continue;  // links to folders are not followed
        if (S_ISREG(t.st_mode)) {
          if (caseName) add(p, "");
          continue;
        }
        add(p, "symbolic link to a " + file_kind(p) + ", not a regular file");
        continue;
      }
      add(p, "a " + file_kind(p) + ", not a regular file");  // FIFO, device, socket
    }
  }
};

}  // namespace

std::string entry_problem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return stat_failure(path, errno);
  if (S_ISREG(st.st_mode)) return "";
  struct stat l {};
  const bool isLink = ::lstat(path.c_str(), &l) == 0 && S_ISLNK(l.st_mode);
  return std::string(isLink ? "symbolic link to a " : "a ") + file_kind(path) + ", not a regular file";
}

std::vector<DiscoveredInput> discover_inputs(const std::vector<std::string>& inputs) {
  Walker w;
  for (const std::string& in : inputs) {
    struct stat st {};
    if (::stat(in.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      w.walk(in);
    else
      w.add(in, entry_problem(in));  // a missing or unreadable file becomes that entry's error
  }
  std::sort(w.found.begin(), w.found.end(),
            [](const DiscoveredInput& a, const DiscoveredInput& b) { return a.path < b.path; });
  std::vector<DiscoveredInput> out;
  std::set<std::string> paths;
  std::set<std::pair<dev_t, ino_t>> files;
  for (DiscoveredInput& d : w.found) {
    if (!paths.insert(d.path).second) continue;
    struct stat st {};
    if (d.problem.empty() && ::stat(d.path.c_str(), &st) == 0 && !files.insert({st.st_dev, st.st_ino}).second)
      continue;  // the same file by another path
    out.push_back(std::move(d));
  }
  return out;
}

std::string duplicate_case_names(const std::vector<DiscoveredInput>& found) {
  std::map<std::string, std::string> byName;
  for (const DiscoveredInput& d : found) {
    const std::string name = scene_name_for(d.path);
    auto [it, fresh] = byName.emplace(name, d.path);
    if (!fresh)
      return "'" + it->second + "' and '" + d.path + "' are both case '" + name +
             "'; their results would collide: run them separately (different --out)";
  }
  return "";
}

std::string duplicate_backends(const std::vector<std::string>& backends, std::string (*labelOf)(const std::string&)) {
  std::map<std::string, std::string> byLabel;
  for (const std::string& b : backends) {
    std::string label;
    try {
      label = labelOf(b);
    } catch (const std::exception&) {
      continue;  // an unknown backend is that backend's error, per case
    }
    auto [it, fresh] = byLabel.emplace(label, b);
    if (!fresh)
      return "backend '" + b + "' is given twice" +
             (it->second == b ? std::string() : " (as '" + it->second + "' and '" + b + "')") +
             "; each (case, backend) has one result";
  }
  return "";
}

std::vector<std::string> discover_cases(const std::vector<std::string>& inputs) {
  // Unreadable entries (a FIFO, a device, a link loop) stay in the list: each becomes its own input
  // error when run or checked (harness/run/discover.h), and the rest of the run goes on.
  std::vector<std::string> files;
  for (DiscoveredInput& d : discover_inputs(inputs)) files.push_back(std::move(d.path));
  return files;
}

}  // namespace ff
