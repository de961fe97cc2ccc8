// The worker survives every way a child can misbehave, and says which way it was.
#include "harness/case/testing.h"
#include "harness/worker/worker.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <stdexcept>

namespace ff {
namespace {

// Sets FFCONFORM_WORKER_HOOK (and _CASE) for one scope; the child inherits it through fork.
class HookScope {
 public:
  explicit HookScope(const char* hook, const char* onlyCase = nullptr) {
    setenv("FFCONFORM_WORKER_HOOK", hook, 1);
    if (onlyCase) setenv("FFCONFORM_WORKER_HOOK_CASE", onlyCase, 1);
  }
  ~HookScope() {
    unsetenv("FFCONFORM_WORKER_HOOK");
    unsetenv("FFCONFORM_WORKER_HOOK_CASE");
  }
};

const BackendSpec kOSMesa{"osmesa", "llvmpipe", ""};

// One point scene through OSMesa with the hook set for the child (and unset again afterwards).
WorkerResult run_hooked(const char* hook, const std::string& name, double timeoutSeconds = 30) {
  HookScope h(hook);
  return run_in_worker(point_scene(name), kOSMesa, timeoutSeconds);
}

// Tests that need a real GL child skip in a build without the GL backends.
#ifdef FFCONFORM_WITH_GL
#define FF_REQUIRE_GL() (void)0
#else
#define FF_REQUIRE_GL() GTEST_SKIP() << "built with FFCONFORM_WITH_GL=OFF"
#endif

// After any misbehaving child the parent must still run a good case to completion.
void expect_parent_still_works() {
  const WorkerResult r = run_in_worker(point_scene("worker_test/after"), kOSMesa, 30);
  ASSERT_EQ(r.status, WorkerStatus::Ok) << r.message << "\n" << r.stderrTail;
  ASSERT_EQ(r.out.primitives.size(), 1u);
  EXPECT_NEAR(r.out.primitives[0].v[0].x, 10.25, 1e-4);
  EXPECT_FLOAT_EQ(r.out.image.at(10, 20)[0], 1.f);
}

TEST(Worker, CrashHookGivesCrashWithSigsegv) {
  FF_REQUIRE_GL();
  const WorkerResult r = run_hooked("crash", "worker_test/crash");
  EXPECT_EQ(r.status, WorkerStatus::Crash);
  EXPECT_EQ(r.signal, SIGSEGV);
  EXPECT_NE(r.message.find("SIGSEGV"), std::string::npos) << r.message;
  expect_parent_still_works();
}

TEST(Worker, HangHookGivesTimeoutWithinTheLimit) {
  FF_REQUIRE_GL();
  const WorkerResult r = run_hooked("hang", "worker_test/hang", 1.5);
  EXPECT_EQ(r.status, WorkerStatus::Timeout) << r.message;
  EXPECT_GE(r.seconds, 1.5);
  EXPECT_LT(r.seconds, 2.5);  // the limit plus the kill and reap, not the child's whim
  expect_parent_still_works();
}

TEST(Worker, GarbageHookGivesBadOutput) {
  FF_REQUIRE_GL();
  const WorkerResult r = run_hooked("garbage", "worker_test/garbage");
  EXPECT_EQ(r.status, WorkerStatus::BadOutput);
  EXPECT_NE(r.message.find("malformed"), std::string::npos) << r.message;
  EXPECT_TRUE(r.out.primitives.empty());
  expect_parent_still_works();
}

TEST(Worker, TruncateHookGivesBadOutput) {
  FF_REQUIRE_GL();
  const WorkerResult r = run_hooked("truncate", "worker_test/truncate");
  EXPECT_EQ(r.status, WorkerStatus::BadOutput);
  EXPECT_NE(r.message.find("truncated"), std::string::npos) << r.message;
  EXPECT_EQ(r.exitCode, 0);
  expect_parent_still_works();
}

// Killed while writing its answer: the half frame on the pipe is not taken for output; the
// signal decides (CRASH, SIGKILL).
TEST(Worker, KilledMidWriteGivesCrashWithSigkill) {
  FF_REQUIRE_GL();
  const WorkerResult r = run_hooked("kill-mid-write", "worker_test/kill_mid_write");
  EXPECT_EQ(r.status, WorkerStatus::Crash) << r.message;
  EXPECT_EQ(r.signal, SIGKILL);
  EXPECT_TRUE(r.out.primitives.empty());
  expect_parent_still_works();
}

TEST(Worker, ExitHookGivesCrashWithTheExitCode) {
  FF_REQUIRE_GL();
  const WorkerResult r = run_hooked("exit", "worker_test/exit");
  EXPECT_EQ(r.status, WorkerStatus::Crash);
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.message.find("code 3"), std::string::npos) << r.message;
  expect_parent_still_works();
}

TEST(Worker, HookCaseLimitsTheHookToOneScene) {
  FF_REQUIRE_GL();
  HookScope h("crash", "worker_test/victim");
  EXPECT_EQ(run_in_worker(point_scene("worker_test/victim"), kOSMesa, 30).status, WorkerStatus::Crash);
  EXPECT_EQ(run_in_worker(point_scene("worker_test/bystander"), kOSMesa, 30).status, WorkerStatus::Ok);
}

TEST(Worker, UnknownWindowSystemIsUnsupported) {
  const WorkerResult r = run_in_worker(point_scene("worker_test/vk"), BackendSpec{"vulkan", "", ""}, 30);
  EXPECT_EQ(r.status, WorkerStatus::Unsupported);
  EXPECT_EQ(r.message.rfind("unsupported:", 0), 0u) << r.message;
}

// On a machine without a GPU the device platform has only Mesa's software device: Unsupported.
// Where a GPU driver is present the scene must run and give the hand-calculated point.
TEST(Worker, EglDeviceRunsOrIsUnsupported) {
  FF_REQUIRE_GL();
  const WorkerResult r = run_in_worker(point_scene("worker_test/device"), parse_backend("egl-device"), 60);
  std::cout << "[egl-device] " << to_string(r.status) << ": " << r.message << "\n";
  for (const auto& [k, v] : r.out.info)
    if (k == "GL_RENDERER" || k == "GL_VERSION" || k == "GL_SUBPIXEL_BITS" || k == "egl.device")
      std::cout << "  " << k << " = " << v << "\n";
  if (r.status == WorkerStatus::Ok) {
    ASSERT_EQ(r.out.primitives.size(), 1u);
    EXPECT_NEAR(r.out.primitives[0].v[0].x, 10.25, 1e-4);
    EXPECT_NEAR(r.out.primitives[0].v[0].y, 20.75, 1e-4);
    EXPECT_FLOAT_EQ(r.out.image.at(10, 20)[0], 1.f);
  } else {
    EXPECT_EQ(r.status, WorkerStatus::Unsupported) << r.message << "\n" << r.stderrTail;
  }
}

TEST(Worker, CapturesTheChildsStderrTail) {
  FF_REQUIRE_GL();
  setenv("EGL_LOG_LEVEL", "debug", 1);  // Mesa's EGL then writes its init log to stderr
  const WorkerResult r = run_in_worker(point_scene("worker_test/log"), parse_backend("egl"), 30);
  unsetenv("EGL_LOG_LEVEL");
  ASSERT_EQ(r.status, WorkerStatus::Ok) << r.message;
  EXPECT_FALSE(r.stderrTail.empty());
  EXPECT_LE(r.stderrTail.size(), 4096u);
}

// User + system CPU of all reaped children: a figure that a loaded machine inflates less than wall time.
double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Per-case overhead (fork, context creation, two passes, pipe) for a one-point scene; printed for
// the report, checked only against a loose ceiling so a broken backend shows up as a hang here.
TEST(Worker, PerCaseOverhead) {
  FF_REQUIRE_GL();
  for (const char* b : {"osmesa", "egl", "osmesa:softpipe", "egl:softpipe"}) {
    const BackendSpec spec = parse_backend(b);
    double total = 0;
    const int n = spec.driver == "softpipe" ? 2 : 5;
    int ok = 0;
    const double cpu0 = children_cpu_seconds();
    for (int i = 0; i < n; ++i) {
      const WorkerResult r = run_in_worker(point_scene("worker_test/overhead"), spec, 30);
      total += r.seconds;
      ok += r.status == WorkerStatus::Ok;
    }
    std::cout << "[overhead] " << spec.label() << ": " << total / n * 1e3 << " ms wall, "
              << (children_cpu_seconds() - cpu0) / n * 1e3 << " ms child CPU per case (" << ok << "/" << n << " OK)\n";
    EXPECT_LT(total / n, 10.0);
  }
}

TEST(BackendSpec, ParsesEverySpelling) {
  EXPECT_EQ(parse_backend("osmesa").label(), "osmesa-llvmpipe");
  EXPECT_EQ(parse_backend("osmesa:softpipe").label(), "osmesa-softpipe");
  EXPECT_EQ(parse_backend("egl").label(), "egl-llvmpipe");
  EXPECT_EQ(parse_backend("egl").platform, "surfaceless");
  EXPECT_EQ(parse_backend("egl:softpipe").driver, "softpipe");
  const BackendSpec d = parse_backend("egl-device");
  EXPECT_EQ(d.platform, "device");
  EXPECT_EQ(d.driver, "");
  EXPECT_EQ(d.label(), "egl-device");
}

TEST(BackendSpec, RejectsUnknownSpellingsWithAHint) {
  for (const char* bad : {"", "gl", "egl:zink", "osmesa:", "egl-devices", "EGL"}) {
    try {
      parse_backend(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected osmesa"), std::string::npos) << e.what();
    }
  }
}

TEST(PinEnvironment, SetsOnlyWhatTheUserLeftUnset) {
  // Runs in this process: save the variables and put them back afterwards.
  const char* vars[] = {"GALLIUM_DRIVER", "LP_NUM_THREADS", "LIBGL_ALWAYS_SOFTWARE", "EGL_PLATFORM", "LP_PERF"};
  std::vector<std::pair<std::string, std::optional<std::string>>> saved;
  for (const char* v : vars) {
    const char* now = std::getenv(v);
    saved.emplace_back(v, now ? std::optional<std::string>(now) : std::nullopt);
    unsetenv(v);
  }
  setenv("LP_NUM_THREADS", "3", 1);
  pin_gl_environment(parse_backend("egl:softpipe"));
  EXPECT_STREQ(std::getenv("GALLIUM_DRIVER"), "softpipe");
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "3");
  EXPECT_STREQ(std::getenv("LIBGL_ALWAYS_SOFTWARE"), "1");
  EXPECT_STREQ(std::getenv("EGL_PLATFORM"), "surfaceless");
  EXPECT_STREQ(std::getenv("LP_PERF"), "no_rast_linear");
  for (const auto& [k, v] : saved) {
    if (v)
      setenv(k.c_str(), v->c_str(), 1);
    else
      unsetenv(k.c_str());
  }
}

}  // namespace
}  // namespace ff
