// The worker: fork, pin, play, serialize, _exit in the child; poll, time out, classify in the parent.
// No GL header here: the child reaches GL only through make_gl_context (harness/play/gl/gl_context.h).
#include "harness/worker/worker.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>

#include "harness/play/gl/gl_context.h"
#include "harness/worker/serialize.h"

namespace ff {

const char* to_string(WorkerStatus s) {
  switch (s) {
    case WorkerStatus::Ok: return "OK";
    case WorkerStatus::Crash: return "CRASH";
    case WorkerStatus::Timeout: return "TIMEOUT";
    case WorkerStatus::BadOutput: return "BAD-OUTPUT";
    case WorkerStatus::Unsupported: return "UNSUPPORTED";
  }
  return "?";
}

void pin_gl_environment(const BackendSpec& b) {
  const bool software = b.driver == "llvmpipe" || b.driver == "softpipe";
  if (software) {
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    setenv("GALLIUM_DRIVER", b.driver.c_str(), 0);
  }
  if (b.name == "egl" && b.platform != "device") setenv("EGL_PLATFORM", "surfaceless", 0);
  setenv("LP_NUM_THREADS", "1", 0);
  setenv("LP_PERF", "no_rast_linear", 0);
}

namespace {

// The child's answer on the pipe: "FFW1", one tag byte, then the body up to EOF.
// 'O' = serialized Outputs, 'U' = "unsupported: ..." text, 'X' = text of another failure.
constexpr char kFrameMagic[4] = {'F', 'F', 'W', '1'};
constexpr std::size_t kStderrTailBytes = 4096;

std::string frame(char tag, const std::string& body) {
  std::string f(kFrameMagic, sizeof kFrameMagic);
  f.push_back(tag);
  return f + body;
}

void write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) _exit(4);  // the parent went away; nothing left to tell
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

std::string active_hook(const Scene& s) {
  const char* hook = std::getenv("FFCONFORM_WORKER_HOOK");
  if (!hook || !*hook) return "";
  const char* only = std::getenv("FFCONFORM_WORKER_HOOK_CASE");
  if (only && *only && s.name != only) return "";
  return hook;
}

std::string random_bytes(std::size_t n) {
  std::mt19937 rng(12345);
  std::string b(n, '\0');
  for (char& c : b) c = static_cast<char>(rng() & 0xff);
  return b;
}

std::unique_ptr<Context> open_context(const BackendSpec& b) {
#ifdef FFCONFORM_WITH_GL
  return make_gl_context(b);
#else
  throw std::runtime_error("unsupported: built with FFCONFORM_WITH_GL=OFF (backend " + b.label() + ")");
#endif
}

// Misbehaves as the hook asks (before the scene plays); returns only for "", "truncate" and
// "kill-mid-write" (which act on the answer, in child_main).
void apply_hook(const std::string& hook, int fd) {
  if (hook == "crash") { signal(SIGSEGV, SIG_DFL); raise(SIGSEGV); }
  if (hook == "hang") for (;;) pause();
  if (hook == "exit") _exit(3);
  if (hook == "garbage") {
    const std::string g = random_bytes(4096);
    write_all(fd, g.data(), g.size());
    _exit(0);
  }
}

[[noreturn]] void child_main(const Scene& scene, const BackendSpec& b, int fd) {
  pin_gl_environment(b);
  const std::string hook = active_hook(scene);
  try {
    std::unique_ptr<Context> ctx = open_context(b);
    apply_hook(hook, fd);
    std::string f = frame('O', serialize(play(scene, *ctx)));
    if (hook == "truncate") f.resize(f.size() / 2);
    if (hook == "kill-mid-write") {   // half the answer on the pipe, then death by SIGKILL
      write_all(fd, f.data(), f.size() / 2);
      raise(SIGKILL);
    }
    write_all(fd, f.data(), f.size());
    _exit(0);
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    const bool unsupported = msg.rfind("unsupported:", 0) == 0;
    const std::string f = frame(unsupported ? 'U' : 'X', msg);
    write_all(fd, f.data(), f.size());
    _exit(unsupported ? 0 : 1);
  } catch (...) {
    const std::string f = frame('X', "unknown exception");
    write_all(fd, f.data(), f.size());
    _exit(1);
  }
}

// Stderr/stdout to the parent's pipe; no core files; die with the parent.
void prepare_child(int errFd) {
  dup2(errFd, STDERR_FILENO);
  dup2(errFd, STDOUT_FILENO);
  close(errFd);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  const rlimit noCore{0, 0};
  setrlimit(RLIMIT_CORE, &noCore);
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int ms_left(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1 << 30));
}

// Appends what is readable; returns false at EOF or on an error other than EINTR/EAGAIN.
bool drain(int fd, std::string& into) {
  char buf[16384];
  for (;;) {
    const ssize_t k = read(fd, buf, sizeof buf);
    if (k > 0) { into.append(buf, static_cast<std::size_t>(k)); continue; }
    if (k < 0 && errno == EINTR) continue;
    if (k < 0 && errno == EAGAIN) return true;
    return false;
  }
}

void keep_tail(std::string& s) {
  if (s.size() > 2 * kStderrTailBytes) s.erase(0, s.size() - kStderrTailBytes);
}

// Reads both pipes until EOF on both or the deadline; true when both closed in time.
bool collect(int resFd, int errFd, Clock::time_point deadline, std::string& answer, std::string& err) {
  pollfd fds[2] = {{resFd, POLLIN, 0}, {errFd, POLLIN, 0}};
  bool open[2] = {true, true};
  while (open[0] || open[1]) {
    const int wait = ms_left(deadline);
    if (wait == 0) return false;
    for (int i = 0; i < 2; ++i) fds[i].fd = open[i] ? (i == 0 ? resFd : errFd) : -1;
    const int r = poll(fds, 2, wait);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return false;
    for (int i = 0; i < 2; ++i)
      if (open[i] && (fds[i].revents & (POLLIN | POLLHUP | POLLERR))) open[i] = drain(fds[i].fd, i == 0 ? answer : err);
    keep_tail(err);
  }
  return true;
}

// Reaps the child before the deadline; false if it is still running then.
bool reap(pid_t pid, Clock::time_point deadline, int& status) {
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return true;
    if (r < 0 && errno != EINTR) { status = 0; return true; }
    if (ms_left(deadline) == 0) return false;
    usleep(500);
  }
}

std::string signal_text(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* desc = strsignal(sig);
  return "killed by " + (abbrev ? "SIG" + std::string(abbrev) : "signal " + std::to_string(sig)) + " (" +
         (desc ? desc : "?") + ")";
}

// Turns the child's exit status and answer into a verdict.
void classify(int status, const std::string& answer, WorkerResult& r) {
  if (WIFSIGNALED(status)) {
    r.status = WorkerStatus::Crash;
    r.signal = WTERMSIG(status);
    r.message = signal_text(r.signal);
    return;
  }
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (answer.empty()) {
    r.status = r.exitCode != 0 ? WorkerStatus::Crash : WorkerStatus::BadOutput;
    r.message = "child exited with code " + std::to_string(r.exitCode) + " without an answer";
    return;
  }
  if (answer.size() < sizeof kFrameMagic + 1 || answer.compare(0, sizeof kFrameMagic, kFrameMagic, sizeof kFrameMagic) != 0) {
    r.status = WorkerStatus::BadOutput;
    r.message = "malformed answer: " + std::to_string(answer.size()) + " bytes without the worker frame magic";
    return;
  }
  const char tag = answer[sizeof kFrameMagic];
  const std::string body = answer.substr(sizeof kFrameMagic + 1);
  if (tag == 'U') { r.status = WorkerStatus::Unsupported; r.message = body; return; }
  if (tag == 'X') { r.status = WorkerStatus::Crash; r.message = "child failed: " + body; return; }
  if (tag != 'O') { r.status = WorkerStatus::BadOutput; r.message = std::string("unknown answer tag '") + tag + "'"; return; }
  std::string err;
  if (!deserialize(body, r.out, err)) {
    r.status = WorkerStatus::BadOutput;
    r.out = Outputs{};
    r.message = "malformed Outputs (" + std::to_string(body.size()) + " bytes): " + err;
    return;
  }
  r.status = r.exitCode == 0 ? WorkerStatus::Ok : WorkerStatus::Crash;
  if (r.exitCode != 0) r.message = "child answered but exited with code " + std::to_string(r.exitCode);
}

void close_fd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

}  // namespace

WorkerResult run_in_worker(const Scene& scene, const BackendSpec& backend, double timeoutSeconds) {
  WorkerResult r;
  int res[2], err[2];
  if (pipe(res) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  if (pipe(err) != 0) {
    close(res[0]); close(res[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  std::fflush(nullptr);  // no buffered parent output may be duplicated into the child
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {res[0], res[1], err[0], err[1]}) close(fd);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    close(res[0]);
    close(err[0]);
    prepare_child(err[1]);
    child_main(scene, backend, res[1]);
  }
  close_fd(res[1]);
  close_fd(err[1]);
  fcntl(res[0], F_SETFL, O_NONBLOCK);
  fcntl(err[0], F_SETFL, O_NONBLOCK);
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeoutSeconds));
  std::string answer, errText;
  int status = 0;
  const bool inTime = collect(res[0], err[0], deadline, answer, errText) && reap(pid, deadline, status);
  if (!inTime) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    drain(err[0], errText);
    r.status = WorkerStatus::Timeout;
    r.message = "no answer within " + std::to_string(timeoutSeconds) + " s; child killed";
  } else {
    classify(status, answer, r);
  }
  close_fd(res[0]);
  close_fd(err[0]);
  r.stderrTail = errText.size() > kStderrTailBytes ? errText.substr(errText.size() - kStderrTailBytes) : errText;
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace ff
