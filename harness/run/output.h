// The output folder of a run: checked before the first case runs, owned by one run at a time, and
// published all at once (results.json, junit.xml and report.html together, or none of them).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ff {

// Estimated bytes a run of `results` results writes (JSON, JUnit, report, images): 256 KiB per
// result plus 16 MiB; a rough, generous figure (the catalogue writes about 1/10 of it).
std::uint64_t estimated_output_bytes(long results);

// "" when `freeBytes` holds the estimate for `results` results, else a message saying both figures.
std::string space_problem(const std::string& dir, std::uint64_t freeBytes, long results);

class OutputDir {
 public:
  // Creates `dir` if needed, takes its lock (<dir>/.ffconform.lock: a second run into the same
  // folder is refused, not interleaved), removes temporaries left by an interrupted run
  // (".*.tmp.*", ".job-*.json", ".staged-*" in the folder and under images/), writes and removes a
  // probe file, and checks the free space for `results` results. Throws std::runtime_error with a
  // message naming the folder and the reason.
  OutputDir(const std::string& dir, long results);
  ~OutputDir();  // releases the lock
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::string& dir() const { return dir_; }
  // How many stale temporaries the constructor removed.
  int removed() const { return removed_; }

 private:
  std::string dir_;
  int lockFd_ = -1;
  int removed_ = 0;
};

// One output file: its name in the folder and a writer that writes it (atomically) to a given path.
struct OutputFile {
  std::string name;
  std::function<void(const std::string& path)> write;
};

// Writes every file under a staged name in `dir` (".staged-<pid>.<name>"), then renames them all
// onto their names. If a writer throws, the staged files are removed, the files already in `dir`
// are left as they were, and std::runtime_error says which file failed and that nothing was
// published.
void publish_together(const std::string& dir, const std::vector<OutputFile>& files);

}  // namespace ff
