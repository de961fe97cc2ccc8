#include "harness/run/lifetime.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>

namespace ff {
namespace {

constexpr int kMaxHelpers = 256;
std::atomic<pid_t> gHelpers[kMaxHelpers];  // 0 = free slot; read by the signal handler
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction gOld[3];

extern "C" void end_helpers_and_die(int sig) {
  for (auto& h : gHelpers) {
    const pid_t p = h.load();
    if (p > 0) kill(p, SIGKILL);
  }
  signal(sig, SIG_DFL);  // async-signal-safe: kill, signal, raise
  raise(sig);
}

}  // namespace

void die_with_parent(pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);  // the parent died before prctl took effect
  for (int sig : kSignals) signal(sig, SIG_DFL);
}

HelperGuard::HelperGuard() {
  struct sigaction sa {};
  sa.sa_handler = end_helpers_and_die;
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &sa, &gOld[i]);
}

HelperGuard::~HelperGuard() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &gOld[i], nullptr);
  for (auto& h : gHelpers) h.store(0);
}

void HelperGuard::add(pid_t pid) {
  for (auto& h : gHelpers) {
    pid_t free = 0;
    if (h.compare_exchange_strong(free, pid)) return;
  }
}

void HelperGuard::remove(pid_t pid) {
  for (auto& h : gHelpers) {
    pid_t p = pid;
    h.compare_exchange_strong(p, 0);
  }
}

}  // namespace ff
