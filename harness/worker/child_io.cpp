#include "harness/worker/child_io.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <vector>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

namespace ff::child_io {

std::string frame(char tag, const std::string& body) {
  std::string f(kFrameMagic, sizeof kFrameMagic);
  f.push_back(tag);
  for (int i = 0; i < 8; ++i) f.push_back(static_cast<char>((std::uint64_t{body.size()} >> (8 * i)) & 0xff));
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

int answer_exception(int fd) {
  std::string f;
  int code = 1;
  try {
    throw;
  } catch (const std::bad_alloc&) {
    f = frame('M', "an allocation failed");
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    const bool unsupported = msg.rfind("unsupported:", 0) == 0;
    f = frame(unsupported ? 'U' : 'X', msg);
    if (unsupported) code = 0;
  } catch (...) {
    f = frame('X', "unknown exception");
  }
  write_all(fd, f.data(), f.size());
  return code;
}

void prepare_child(int errFd, std::size_t maxMemoryBytes) {
  dup2(errFd, STDERR_FILENO);
  dup2(errFd, STDOUT_FILENO);
  close(errFd);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) signal(sig, SIG_DFL);
  const rlimit noCore{0, 0};
  setrlimit(RLIMIT_CORE, &noCore);
  if (maxMemoryBytes > 0) {
    // The limit is on what the case adds: the forked image (libraries mapped by the parent, such as
    // LLVM's and Mesa's, hundreds of MB of address space) is not the case's.
    std::size_t pages = 0;
    if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(f, "%zu", &pages) != 1) pages = 0;
      std::fclose(f);
    }
    const std::size_t now = pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const rlimit as{now + maxMemoryBytes, now + maxMemoryBytes};
    setrlimit(RLIMIT_AS, &as);
  }
}

void close_other_fds(std::initializer_list<int> keep) {
  std::vector<int> k(keep);
  std::sort(k.begin(), k.end());
  unsigned from = 3;
  for (int fd : k) {
    if (fd < 3) continue;
    if (static_cast<unsigned>(fd) > from) close_range(from, static_cast<unsigned>(fd) - 1, 0);
    from = static_cast<unsigned>(fd) + 1;
  }
  close_range(from, ~0U, 0);
}

Clock::time_point deadline_after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

int ms_left(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1 << 30));
}

bool drain(int fd, std::string& into) {
  char buf[65536];
  for (;;) {
    const ssize_t k = read(fd, buf, sizeof buf);
    if (k > 0) {
      into.append(buf, static_cast<std::size_t>(k));
      continue;
    }
    if (k < 0 && errno == EINTR) continue;
    if (k < 0 && errno == EAGAIN) return true;
    return false;
  }
}

void keep_tail(std::string& s) {
  if (s.size() > 2 * kStderrTailBytes) s.erase(0, s.size() - kStderrTailBytes);
}

std::string tail_of(const std::string& s) {
  return s.size() > kStderrTailBytes ? s.substr(s.size() - kStderrTailBytes) : s;
}

bool reap(pid_t pid, Clock::time_point deadline, int& status) {
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return true;
    if (r < 0 && errno != EINTR) {
      status = 0;
      return true;
    }
    if (ms_left(deadline) == 0) return false;
    usleep(500);
  }
}

void kill_and_reap(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
}

std::string signal_text(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* desc = strsignal(sig);
  return "killed by " + (abbrev ? "SIG" + std::string(abbrev) : "signal " + std::to_string(sig)) + " (" +
         (desc ? desc : "?") + ")";
}

void close_fd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

std::string mib(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

void classify(int status, const std::string& answer, std::size_t maxMemoryBytes, WorkerResult& r,
              std::string& payload) {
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
  if (answer.size() < kFrameHeader || answer.compare(0, sizeof kFrameMagic, kFrameMagic, sizeof kFrameMagic) != 0) {
    r.status = WorkerStatus::BadOutput;
    r.message = "malformed answer: " + std::to_string(answer.size()) + " bytes without the worker frame magic";
    return;
  }
  std::uint64_t len = 0;
  for (int i = 0; i < 8; ++i) len |= std::uint64_t{static_cast<unsigned char>(answer[5 + i])} << (8 * i);
  if (len != answer.size() - kFrameHeader) {
    r.status = WorkerStatus::BadOutput;
    r.message = "truncated answer: the frame announces " + std::to_string(len) + " bytes, " +
                std::to_string(answer.size() - kFrameHeader) + " arrived";
    return;
  }
  const char tag = answer[sizeof kFrameMagic];
  std::string body = answer.substr(kFrameHeader);
  if (tag == 'U') {
    r.status = WorkerStatus::Unsupported;
    r.message = body;
    return;
  }
  if (tag == 'X') {
    r.status = WorkerStatus::Crash;
    r.message = "child failed: " + body;
    return;
  }
  if (tag == 'M') {
    r.status = WorkerStatus::ResourceLimit;
    r.message = body + " under the per-case memory limit of " + mib(maxMemoryBytes) + " (--max-memory)";
    return;
  }
  if (tag != 'O') {
    r.status = WorkerStatus::BadOutput;
    r.message = std::string("unknown answer tag '") + tag + "'";
    return;
  }
  payload = std::move(body);
  r.status = r.exitCode == 0 ? WorkerStatus::Ok : WorkerStatus::Crash;
  if (r.exitCode != 0) r.message = "child answered but exited with code " + std::to_string(r.exitCode);
}

}  // namespace ff::child_io
