#pragma once
// A Vec3 compared component by component, each failure naming the component.
#include <gtest/gtest.h>
#include <SimTKcommon.h>

namespace gaitforge {

inline void expectNear(const SimTK::Vec3& actual, const SimTK::Vec3& expected, double tolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

}  // namespace gaitforge
