#include "harness/run/jobs.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace fs = std::filesystem;

namespace ff {

std::string make_run_id() {
  std::random_device rd;
  const auto t = std::chrono::system_clock::now().time_since_epoch().count();
  return std::to_string(::getpid()) + "-" + std::to_string(t) + "-" + std::to_string(rd() & 0xffffu);
}

namespace {

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "killed by signal " + std::to_string(sig) + " (" + std::string(strsignal(sig)) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended abnormally";
}

}  // namespace

JobsOutcome run_jobs(int jobs, const std::string& outDir, const std::string& runId,
                     const std::function<RunResults(int)>& work, const std::function<void()>& onTick) {
  const fs::path dir = fs::path(outDir) / (".run-" + runId);
  fs::create_directories(dir);
  const pid_t parent = ::getpid();
  std::vector<pid_t> kids;
  for (int k = 0; k < jobs; ++k) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      // A job outlives no parent: a killed run leaves no process writing into its folder.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(70);
      int rc = 0;
      try {
        write_results_json(work(k), (dir / ("job-" + std::to_string(k) + ".json")).string());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ffconform: job %d: %s\n", k, e.what());
        rc = 71;
      }
      ::_exit(rc);
    }
    kids.push_back(pid);
  }
  JobsOutcome out;
  std::vector<int> status(kids.size(), 0);
  std::vector<bool> done(kids.size(), false);
  for (size_t left = kids.size(); left > 0;) {
    for (size_t k = 0; k < kids.size(); ++k) {
      if (done[k] || kids[k] < 0) {
        if (!done[k]) done[k] = true, --left;
        continue;
      }
      const pid_t r = ::waitpid(kids[k], &status[k], WNOHANG);
      if (r == kids[k] || (r < 0 && errno == ECHILD)) done[k] = true, --left;
    }
    if (onTick) onTick();
    if (left) ::usleep(200000);
  }
  std::vector<RunResults> parts;
  for (size_t k = 0; k < kids.size(); ++k) {
    const fs::path p = dir / ("job-" + std::to_string(k) + ".json");
    if (kids[k] < 0) {
      out.problems.push_back("job " + std::to_string(k) + " could not start (fork failed)");
      continue;
    }
    const bool clean = WIFEXITED(status[k]) && WEXITSTATUS(status[k]) == 0;
    if (!clean) {
      out.problems.push_back("job " + std::to_string(k) + " " + describe_status(status[k]));
      continue;  // a dead job's file, if any, may be half its share: none of it is used
    }
    try {
      parts.push_back(read_results_json(p.string()));
    } catch (const std::exception& e) {
      out.problems.push_back("job " + std::to_string(k) + " lost its results (" + e.what() + ")");
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  out.merged = merge_results(parts);
  return out;
}

}  // namespace ff
