// Point parameters (§3.3 eq. 3.1): derived sizes by hand calculation.
#include "ref/point_params.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ff::ref {
namespace {

TEST(PointParams, InitialStateLeavesTheSize) {
  const PointParams p;
  EXPECT_FALSE(p.attenuated());
  EXPECT_DOUBLE_EQ(derived_point_size(3.5, 10, p), 3.5);  // sqrt(1/1) = 1, clamp [0, inf)
}

TEST(PointParams, AttenuationByDistance) {
  PointParams p;
  p.a = 0, p.b = 0, p.c = 1;  // size / d
  EXPECT_DOUBLE_EQ(derived_point_size(8, 2, p), 4);
  p.a = 0, p.b = 1, p.c = 0;  // size / sqrt(d)
  EXPECT_DOUBLE_EQ(derived_point_size(6, 9, p), 2);
  p.a = 1, p.b = 0, p.c = 1;  // 4 * sqrt(1/2) at d = 1
  EXPECT_DOUBLE_EQ(derived_point_size(4, 1, p), 4 * std::sqrt(0.5));
}

TEST(PointParams, DistanceZeroUsesOnlyA) {
  PointParams p;
  p.a = 0.25, p.b = 1, p.c = 1;
  EXPECT_DOUBLE_EQ(derived_point_size(2, 0, p), 4);  // sqrt(1 / 0.25) = 2
}

TEST(PointParams, ClampedToMinAndMax) {
  PointParams p;
  p.sizeMin = 5;
  EXPECT_DOUBLE_EQ(derived_point_size(1, 0, p), 5);
  p.sizeMin = 0, p.sizeMax = 3;
  EXPECT_DOUBLE_EQ(derived_point_size(9, 0, p), 3);
  p.sizeMin = 4, p.sizeMax = 6, p.a = 0, p.c = 1;
  EXPECT_DOUBLE_EQ(derived_point_size(16, 4, p), 4);  // exactly at min
  EXPECT_DOUBLE_EQ(derived_point_size(16, 2, p), 6);  // 8 clamped to max
}

TEST(PointParams, ZeroDenominatorGoesToTheMax) {
  PointParams p;
  p.a = 0, p.c = 1, p.sizeMax = 7;
  EXPECT_DOUBLE_EQ(derived_point_size(2, 0, p), 7);  // 2 * sqrt(1/0) = inf, clamped
}

TEST(PointParams, EyeDistance) {
  EXPECT_DOUBLE_EQ(eye_distance(3, 4, 0, 1), 5);
  EXPECT_DOUBLE_EQ(eye_distance(6, 8, 0, 2), 5);  // (3, 4, 0) after division by w
}

TEST(PointParams, FadeThresholdHasNoEffectWithoutMultisampling) {
  PointParams p;
  p.fadeThreshold = 6, p.a = 0, p.c = 1;
  EXPECT_DOUBLE_EQ(derived_point_size(8, 4, p), 2);  // below the threshold, still 2 (§3.3: fade needs MULTISAMPLE)
}

}  // namespace
}  // namespace ff::ref
