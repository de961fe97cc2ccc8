// One GL-shaped interface, two kinds of implementation (dEQP sglr::Context pattern):
// RefContext<S> plays calls into the clean-room reference; GLContext forwards them to real GL.
// A case never knows which side it runs on.
#pragma once
#include <memory>
#include <string>

#include "harness/case/scene.h"
#include "ref/outputs.h"

namespace ff {

class Context {
 public:
  virtual ~Context() = default;
  // Sets the render-target size; called once before any GL call.
  virtual void begin_scene(int width, int height) = 0;
  // @expect feedback TYPE (§5.3): real GL adds a feedback pass of that type (Outputs::feedback);
  // the reference's primitives already say what every type reports.
  virtual void feedback_type(gl::Enum) {}
  // Replays one call; arguments already validated by the parser (counts, enum classes).
  virtual void call(const Call& c) = 0;
  // Finishes the scene and hands back everything it produced.
  virtual Outputs finish() = 0;
};

// Replays a whole scene into a context.
inline Outputs play(const Scene& s, Context& ctx) {
  ctx.begin_scene(s.width, s.height);
  if (s.expect.feedbackType) ctx.feedback_type(s.expect.feedbackType);
  for (const Call& c : s.calls) ctx.call(c);
  return ctx.finish();
}

}  // namespace ff
