// Runs one scene on a real-GL backend in a forked child, so a driver crash or hang becomes that
// case's verdict and the suite goes on. The parent never touches GL.
#pragma once
#include <string>

#include "harness/play/backend_spec.h"
#include "harness/case/scene.h"
#include "ref/outputs.h"

namespace ff {

enum class WorkerStatus { Ok, Crash, Timeout, BadOutput, Unsupported };
const char* to_string(WorkerStatus s);

struct WorkerResult {
  WorkerStatus status = WorkerStatus::BadOutput;
  Outputs out;              // valid only when status == Ok
  int signal = 0;           // the signal that ended the child (Crash), or 0
  int exitCode = 0;         // the child's exit status when it exited normally
  std::string message;      // why, in words ("killed by SIGSEGV (Segmentation fault)", ...)
  std::string stderrTail;   // the last ~4 KiB the child wrote to stderr/stdout
  double seconds = 0;       // fork to reap, wall clock
};

// Forks a child that pins the driver environment (pin_gl_environment), creates the GL context,
// plays the scene, serializes Outputs into a pipe and _exits. The parent polls with the timeout:
// signal -> Crash (signal name in message); no answer in time -> SIGKILL + Timeout; malformed or
// truncated bytes -> BadOutput; the child's "unsupported: ..." -> Unsupported; any other exception
// in the child -> Crash with its text; non-zero exit without an answer -> Crash with the exit code.
//
// Test hook: FFCONFORM_WORKER_HOOK=crash|hang|garbage|truncate|kill-mid-write|exit makes the CHILD misbehave
// (crash: SIGSEGV after context creation; hang: sleep forever; garbage: random bytes; truncate: half
// the answer then _exit(0); kill-mid-write: half the answer, then SIGKILL; exit: _exit(3)); FFCONFORM_WORKER_HOOK_CASE=<scene name> limits it to one.
WorkerResult run_in_worker(const Scene& scene, const BackendSpec& backend, double timeoutSeconds);

// The environment a GL child sets before GL initialises, each only if the user has not set it:
// LIBGL_ALWAYS_SOFTWARE=1 and GALLIUM_DRIVER=<driver> (software drivers only), EGL_PLATFORM=surfaceless
// (egl surfaceless), LP_NUM_THREADS=1, LP_PERF=no_rast_linear (mesa-internals.md, "State to pin").
void pin_gl_environment(const BackendSpec& backend);

}  // namespace ff
