// The bench's llvmpipe anchor (docs/bench.md): llvmpipe driven the way a fast program drives it — the
// rig's state set once, client vertex and normal arrays (then the same data in a buffer object),
// glDrawArrays(GL_POINTS) into a small target, glFinish. The first draw (shader JIT included) is timed
// apart; steady state is the best of several draws. All GL work happens in a forked child that sets
// LP_NUM_THREADS before the context exists; the parent never touches GL (harness/worker/worker.h).
#include <GL/gl.h>
#include <GL/glext.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "bench/bench_anchor.h"
#include "harness/play/gl/gl_context.h"

namespace ff {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void set_rig_state(const LightRig& rig) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  for (int i = 0; i < rig.lights; ++i) {
    const RigLight l = rig_light(rig, i);
    const GLenum L = GLenum(GL_LIGHT0 + i);
    glEnable(L);
    glLightfv(L, GL_POSITION, l.position);
    glLightfv(L, GL_SPOT_DIRECTION, l.spotDirection);
    glLightfv(L, GL_AMBIENT, l.ambient);
    glLightfv(L, GL_DIFFUSE, l.diffuse);
    glLightfv(L, GL_SPECULAR, l.specular);
    glLightf(L, GL_SPOT_CUTOFF, l.cutoff);
    glLightf(L, GL_SPOT_EXPONENT, l.exponent);
    glLightf(L, GL_CONSTANT_ATTENUATION, l.k0);
    glLightf(L, GL_LINEAR_ATTENUATION, l.k1);
    glLightf(L, GL_QUADRATIC_ATTENUATION, l.k2);
  }
  const RigMaterial m = rig_material(rig);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m.specular);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m.emission);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

// Child: one context, the rig, then "first best_client best_vbo renderer" on fd.
[[noreturn]] void child(const LightRig& rig, int n, int px, const char* lpThreads, int reps, int fd) {
  std::string answer;
  try {
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    if (lpThreads)
      setenv("LP_NUM_THREADS", lpThreads, 1);
    else
      unsetenv("LP_NUM_THREADS");
    BackendSpec be;
    be.name = "osmesa";
    be.driver = "llvmpipe";
    auto platform = make_osmesa_platform(be);
    platform->create_fresh(px, px);
    auto genBuffers = reinterpret_cast<PFNGLGENBUFFERSPROC>(platform->proc("glGenBuffers"));
    auto bindBuffer = reinterpret_cast<PFNGLBINDBUFFERPROC>(platform->proc("glBindBuffer"));
    auto bufferData = reinterpret_cast<PFNGLBUFFERDATAPROC>(platform->proc("glBufferData"));
    if (!genBuffers || !bindBuffer || !bufferData) throw std::runtime_error("no buffer objects");
    set_rig_state(rig);
    const std::vector<RigVertex> vs = rig_vertices(n);  // interleaved position, normal: 24 bytes a vertex
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    auto draw = [&] {
      glClear(GL_COLOR_BUFFER_BIT);
      const auto t0 = Clock::now();
      glDrawArrays(GL_POINTS, 0, n);
      glFinish();
      return since(t0);
    };
    glVertexPointer(3, GL_FLOAT, sizeof(RigVertex), vs[0].pos);
    glNormalPointer(GL_FLOAT, sizeof(RigVertex), vs[0].normal);
    const double first = draw();
    double bestClient = 1e30;
    for (int r = 0; r < reps; ++r) bestClient = std::min(bestClient, draw());
    GLuint buf = 0;
    genBuffers(1, &buf);
    bindBuffer(GL_ARRAY_BUFFER, buf);
    bufferData(GL_ARRAY_BUFFER, GLsizeiptr(vs.size() * sizeof(RigVertex)), vs.data(), GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, sizeof(RigVertex), reinterpret_cast<const void*>(offsetof(RigVertex, pos)));
    glNormalPointer(GL_FLOAT, sizeof(RigVertex), reinterpret_cast<const void*>(offsetof(RigVertex, normal)));
    draw();  // the buffer's first use
    double bestVbo = 1e30;
    for (int r = 0; r < reps; ++r) bestVbo = std::min(bestVbo, draw());
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("GL error during the anchor draws");
    const char* ren = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    char b[128];
    std::snprintf(b, sizeof b, "%.9g %.9g %.9g ", first, bestClient, bestVbo);
    answer = std::string("ok ") + b + (ren ? ren : "?");
  } catch (const std::exception& e) {
    answer = std::string("error ") + e.what();
  }
  const char* p = answer.data();
  size_t left = answer.size();
  while (left > 0) {
    const ssize_t w = write(fd, p, left);
    if (w <= 0) break;
    p += w;
    left -= size_t(w);
  }
  _exit(0);
}

}  // namespace

AnchorResult run_llvmpipe_anchor(const LightRig& rig, int n, int px, const char* lpThreads, int reps) {
  AnchorResult r;
  r.vertices = n;
  r.lpThreads = lpThreads ? lpThreads : "default";
  int fds[2];
  if (pipe(fds) != 0) {
    r.error = "pipe failed";
    return r;
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    r.error = "fork failed";
    return r;
  }
  if (pid == 0) {
    close(fds[0]);
    child(rig, n, px, lpThreads, reps, fds[1]);
  }
  close(fds[1]);
  std::string answer;
  char buf[512];
  for (ssize_t k; (k = read(fds[0], buf, sizeof buf)) > 0;) answer.append(buf, size_t(k));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (answer.rfind("ok ", 0) != 0) {
    r.error = answer.empty() ? "the anchor child died (status " + std::to_string(status) + ")" : answer;
    return r;
  }
  char ren[256] = {0};
  if (std::sscanf(answer.c_str() + 3, "%lf %lf %lf %255[^\n]", &r.firstDrawS, &r.bestClientS, &r.bestVboS, ren) < 3) {
    r.error = "unreadable anchor answer: " + answer;
    return r;
  }
  r.renderer = ren;
  r.ok = true;
  return r;
}

}  // namespace ff
