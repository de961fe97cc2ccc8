// Test helper: two reference runs of one scene drawn two ways give the same outputs, bit for bit
// (the image, and every fed-back primitive's draw, position and colour).
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "harness/play/ref_context.h"

namespace ff {

inline void expect_same_outputs(const RefRun& r, const RefRun& base, const std::string& name) {
  EXPECT_EQ(r.out.image.rgba, base.out.image.rgba) << name;
  ASSERT_EQ(r.out.primitives.size(), base.out.primitives.size()) << name;
  for (std::size_t i = 0; i < r.out.primitives.size(); ++i) {
    EXPECT_EQ(r.out.primitives[i].drawIndex, base.out.primitives[i].drawIndex) << name;
    ASSERT_EQ(r.out.primitives[i].v.size(), base.out.primitives[i].v.size()) << name;
    for (std::size_t k = 0; k < r.out.primitives[i].v.size(); ++k) {
      const OutVertex &a = r.out.primitives[i].v[k], &b = base.out.primitives[i].v[k];
      EXPECT_EQ(a.x, b.x) << name;
      EXPECT_EQ(a.y, b.y) << name;
      EXPECT_EQ(a.z, b.z) << name;
      for (int c = 0; c < 4; ++c) EXPECT_EQ(a.color[c], b.color[c]) << name;
    }
  }
}

}  // namespace ff
