// Discovery: which case files a run, `list` or `check` works on, and which entries it cannot read.
// A symbolic-link loop, a dangling link, a FIFO, a device or a socket among the inputs is reported
// as an input error for that entry, and the rest of the inputs are still found.
#pragma once
#include <string>
#include <vector>

namespace ff {

struct DiscoveredInput {
  std::string path;     // lexically normal
  std::string problem;  // "" for a readable case file; else why the entry cannot be read, in words
};

// Every *.case regular file under the folders (recursively; links to folders are not followed, so a
// loop of folders cannot recur), every path named directly, and every entry met that cannot be read
// as a file or folder. Sorted by path; one file reached by two paths (a link, "a/../a") is listed
// once, under the first of its paths in that order.
std::vector<DiscoveredInput> discover_inputs(const std::vector<std::string>& inputs);

// Why `path` cannot be read as a case file ("symbolic link loop", "dangling symbolic link to
// 'x'", "a FIFO, not a regular file", "no such file", ...), or "" when it is a regular file.
std::string entry_problem(const std::string& path);

// Two inputs that would produce results with the same (case name, backend): "" when none, else a
// message naming both files (a case name comes from scene_name_for()).
std::string duplicate_case_names(const std::vector<DiscoveredInput>& found);

// The same backend twice (as labelled in results: "ref:double,ref:double", "osmesa,osmesa:llvmpipe"):
// "" when none, else a message naming both spellings. `labelOf` gives a backend's result label.
std::string duplicate_backends(const std::vector<std::string>& backends, std::string (*labelOf)(const std::string&));

}  // namespace ff
