// Tests for core/src/objects.cpp: deterministic sampling on each object's surface.
#include <gtest/gtest.h>

#include <cmath>

#include "pqh/objects.h"

namespace pqh {
namespace {

constexpr double kSurfaceTolerance = 1e-15;  // points are built on the surface to a few ulps

TEST(Random, IsAPureFunctionOfTheSeed) {
  Random a(42);
  Random b(42);
  Random c(43);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
  // SplitMix64's first output for seed 0 (Steele et al. 2014 reference value).
  EXPECT_EQ(Random(0).next(), 0xe220a8397b1dcdafULL);
  Random u(7);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform();
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
}

TEST(SampleGrasp, BarContactsLieOnTheBarWithInwardNormals) {
  const Grasp grasp = sample_grasp(Object::bar, 500, 8, 0.5, 3);
  ASSERT_EQ(grasp.contacts.size(), 500u);
  const Eigen::Vector3d half(0.5, 0.05, 0.05);
  for (const Contact& c : grasp.contacts) {
    EXPECT_EQ(c.normal.norm(), 1.0);
    // The normal is minus the outward axis of the face the point lies on.
    int axis = 0;
    c.normal.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(std::abs(c.position[axis]), half[axis], kSurfaceTolerance);
    EXPECT_LT(c.position[axis] * c.normal[axis], 0.0) << "normal must point inward";
    EXPECT_TRUE((c.position.cwiseAbs() - half).maxCoeff() <= kSurfaceTolerance);
  }
}

TEST(SampleGrasp, SphereAndCylinderContactsAreOnTheSurface) {
  for (const Contact& c : sample_grasp(Object::sphere, 200, 8, 0.5, 5).contacts) {
    EXPECT_NEAR(c.position.norm(), 0.1, kSurfaceTolerance);
    EXPECT_NEAR((c.position.normalized() + c.normal).norm(), 0.0, 1e-14);
  }
  int caps = 0;
  for (const Contact& c : sample_grasp(Object::cylinder, 400, 8, 0.5, 6).contacts) {
    const double radius = std::hypot(c.position.x(), c.position.y());
    if (std::abs(c.normal.z()) == 1.0) {
      ++caps;
      EXPECT_NEAR(std::abs(c.position.z()), 0.1, kSurfaceTolerance);
      EXPECT_LE(radius, 0.05 + kSurfaceTolerance);
      EXPECT_LT(c.position.z() * c.normal.z(), 0.0);
    } else {
      EXPECT_NEAR(radius, 0.05, kSurfaceTolerance);
      EXPECT_LE(std::abs(c.position.z()), 0.1);
    }
  }
  // Caps hold 2 pi r^2 / (2 pi r^2 + 4 pi r h) = 0.2 of the area; 400 samples give about 80.
  EXPECT_GT(caps, 40);
  EXPECT_LT(caps, 130);
}

TEST(SampleGrasp, SameSeedSameGrasp) {
  const Grasp a = sample_grasp(Object::box, 4, 8, 0.5, 11);
  const Grasp b = sample_grasp(Object::box, 4, 8, 0.5, 11);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a.contacts[i].position, b.contacts[i].position);
    EXPECT_EQ(a.contacts[i].normal, b.contacts[i].normal);
  }
  EXPECT_NE(sample_grasp(Object::box, 4, 8, 0.5, 12).contacts[0].position, a.contacts[0].position);
}

TEST(ParseObject, KnowsTheFourObjects) {
  Object object{};
  EXPECT_TRUE(parse_object("cylinder", object));
  EXPECT_EQ(object, Object::cylinder);
  EXPECT_FALSE(parse_object("torus", object));
}

}  // namespace
}  // namespace pqh
