// Helper processes of a run (the progress ticker, the job processes, and through them the workers)
// end with the run: each dies when its parent does (PR_SET_PDEATHSIG), and a SIGINT, SIGTERM or SIGHUP
// to the run's parent first ends every helper it registered, then the parent itself by the same
// signal, so no helper is left behind as an orphan.
#pragma once
#include <sys/types.h>

namespace ff {

// In a freshly forked helper: SIGKILL when the parent ends, and exit now if it already has.
void die_with_parent(pid_t parent);

// While alive, SIGINT/SIGTERM/SIGHUP in this process SIGKILL every registered helper, then end the
// process by the signal's default action. The previous handlers come back on destruction.
class HelperGuard {
 public:
  HelperGuard();
  ~HelperGuard();
  HelperGuard(const HelperGuard&) = delete;
  HelperGuard& operator=(const HelperGuard&) = delete;
  void add(pid_t pid);     // at most 256 helpers are remembered
  void remove(pid_t pid);  // after the helper was reaped
};

}  // namespace ff
