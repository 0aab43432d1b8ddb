// Tests for core/src/wrench.cpp: wrench construction against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "pqh/objects.h"
#include "pqh/wrench.h"

namespace pqh {
namespace {

// cos(pi/2) evaluates to 6.1e-17, so hand values match to a few ulps of 1, not exactly.
constexpr double kTolerance = 8 * std::numeric_limits<double>::epsilon();

Grasp one_contact(ContactModel model) {
  Grasp grasp;
  grasp.contacts.push_back({Eigen::Vector3d(1, 2, 0), Eigen::Vector3d(0, 0, 1)});
  grasp.friction = 0.5;
  grasp.edges = 4;
  grasp.model = model;
  grasp.torque_scale = 2.0;
  return grasp;
}

TEST(BuildWrenches, HardContactMatchesHandComputedValues) {
  // n = z, so the Duff basis is o = x, t = y; f_j = n + 0.5 (cos, sin) at 0, 90, 180, 270 degrees.
  const WrenchResult result = build_wrenches(one_contact(ContactModel::hard));
  ASSERT_EQ(result.outcome.status, Status::ok) << result.outcome.message;
  ASSERT_EQ(result.wrenches.rows(), 6);
  ASSERT_EQ(result.wrenches.cols(), 4);
  Eigen::Matrix<double, 6, 4> expected;
  // Column j: [f; (p x f) / 2] with p = (1, 2, 0).
  // f0 = ( .5,  0, 1): p x f0 = (2, -1, -1)     f1 = (0,  .5, 1): p x f1 = (2, -1, .5)
  // f2 = (-.5,  0, 1): p x f2 = (2, -1,  1)     f3 = (0, -.5, 1): p x f3 = (2, -1, -.5)
  expected << 0.5, 0, -0.5, 0,   //
      0, 0.5, 0, -0.5,           //
      1, 1, 1, 1,                //
      1, 1, 1, 1,                //
      -0.5, -0.5, -0.5, -0.5,    //
      -0.5, 0.25, 0.5, -0.25;
  EXPECT_LE((result.wrenches - expected).cwiseAbs().maxCoeff(), kTolerance) << result.wrenches;
}

TEST(BuildWrenches, FrictionlessGivesTheNormalWrenchOnly) {
  const WrenchResult result = build_wrenches(one_contact(ContactModel::frictionless));
  ASSERT_EQ(result.outcome.status, Status::ok);
  ASSERT_EQ(result.wrenches.cols(), 1);
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0, 0, 1, 1, -0.5, 0;  // [n; (p x n) / 2] = [z; (2, -1, 0) / 2]
  EXPECT_EQ(result.wrenches.col(0), expected);
}

TEST(BuildWrenches, SoftAddsPlusMinusTorsionAboutTheNormal) {
  Grasp grasp = one_contact(ContactModel::soft);
  grasp.torsion = 0.2;
  const WrenchResult soft = build_wrenches(grasp);
  const WrenchResult hard = build_wrenches(one_contact(ContactModel::hard));
  ASSERT_EQ(soft.outcome.status, Status::ok);
  ASSERT_EQ(soft.wrenches.cols(), 8);
  for (int j = 0; j < 4; ++j) {
    Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
    twist(5) = 0.2 / 2.0;  // torsion * n, divided by the torque scale
    EXPECT_LE((soft.wrenches.col(2 * j) - (hard.wrenches.col(j) + twist)).norm(), kTolerance);
    EXPECT_LE((soft.wrenches.col(2 * j + 1) - (hard.wrenches.col(j) - twist)).norm(), kTolerance);
  }
}

TEST(BuildWrenches, MinkowskiHasKToTheNPointsEachASumOfOnePerContact) {
  Grasp grasp = sample_grasp(Object::box, 3, 5, 0.4, 7);
  const WrenchResult edges = build_wrenches(grasp);
  grasp.wrench_set = WrenchSet::minkowski;
  const WrenchResult sum = build_wrenches(grasp);
  ASSERT_EQ(sum.outcome.status, Status::ok);
  ASSERT_EQ(sum.wrenches.cols(), 125);  // k^n = 5^3
  for (int j0 = 0; j0 < 5; ++j0) {
    for (int j1 = 0; j1 < 5; ++j1) {
      for (int j2 = 0; j2 < 5; ++j2) {
        const auto expected = edges.wrenches.col(j0) + edges.wrenches.col(5 + j1) + edges.wrenches.col(10 + j2);
        EXPECT_LE((sum.wrenches.col(j0 + 5 * j1 + 25 * j2) - expected).norm(), 1e-15);
      }
    }
  }
}

TEST(BuildWrenches, MinkowskiBeyondTheCapIsRefused) {
  Grasp grasp = sample_grasp(Object::bar, 8, 8, 0.5, 1, WrenchSet::minkowski);  // 8^8 = 2^24 > 2^22
  const WrenchResult result = build_wrenches(grasp);
  EXPECT_EQ(result.outcome.status, Status::invalid_input);
  EXPECT_NE(result.outcome.message.find("minkowski needs 8^8 points, more than the limit of 4194304"),
            std::string::npos)
      << result.outcome.message;
  grasp.contacts.resize(7);  // 8^7 = 2^21 fits
  EXPECT_EQ(validate_grasp(grasp).status, Status::ok);
}

TEST(ValidateGrasp, NamesEachInvalidField) {
  const auto message_of = [](const Grasp& g) { return validate_grasp(g).message; };
  Grasp grasp = one_contact(ContactModel::hard);
  EXPECT_EQ(validate_grasp(grasp).status, Status::ok);
  Grasp g = grasp;
  g.contacts[0].normal = Eigen::Vector3d::Zero();
  EXPECT_EQ(message_of(g), "contacts[0].normal: zero normal");
  g = grasp;
  g.contacts[0].position.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of(g), "contacts[0].position: not finite");
  g = grasp;
  g.friction = -0.1;
  EXPECT_EQ(message_of(g), "friction: mu must be finite and >= 0");
  g = grasp;
  g.edges = 2;
  EXPECT_EQ(message_of(g), "edges: k must be >= 3");
  g.model = ContactModel::frictionless;  // k is irrelevant without friction
  EXPECT_EQ(validate_grasp(g).status, Status::ok);
  g = grasp;
  g.torque_scale = 0.0;
  EXPECT_EQ(message_of(g), "torque_scale: must be finite and > 0");
  g = grasp;
  g.contacts.clear();
  EXPECT_EQ(message_of(g), "contacts: a grasp needs at least one contact");
}

TEST(BuildWrenches, OverflowingTorqueIsInvalidInputNotInf) {
  Grasp grasp = one_contact(ContactModel::hard);
  grasp.contacts[0].position = Eigen::Vector3d(1e300, 1e300, 0);
  grasp.torque_scale = 1e-10;  // torque / scale overflows
  const WrenchResult result = build_wrenches(grasp);
  EXPECT_EQ(result.outcome.status, Status::invalid_input);
  EXPECT_EQ(result.outcome.message, "contacts: a wrench overflows a double (positions too large)");
}

TEST(BuildWrenches, NonUnitNormalIsNormalised) {
  Grasp scaled = one_contact(ContactModel::hard);
  scaled.contacts[0].normal = Eigen::Vector3d(0, 0, 1e-200);
  EXPECT_LE((build_wrenches(scaled).wrenches - build_wrenches(one_contact(ContactModel::hard)).wrenches)
                .cwiseAbs()
                .maxCoeff(),
            kTolerance);
}

// The cone is a property of the normal, not of the tangent basis: whichever way the contact frame
// is rotated, every edge has normal component 1 and tangential length mu, consecutive edges are
// 2 pi / k apart, counter-clockwise about n.
TEST(ConeEdges, RotatedFramesGiveTheSameCone) {
  Random random(20261213);
  std::vector<Eigen::Vector3d> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0},
                                          Eigen::Vector3d(1e-300, 0, -1).normalized(),
                                          Eigen::Vector3d(0, 1e-17, -1).normalized()};
  for (int i = 0; i < 200; ++i) {
    normals.push_back(Eigen::Vector3d(random.normal(), random.normal(), random.normal()).normalized());
  }
  const double mu = 0.7;
  const int k = 7;
  for (const Eigen::Vector3d& n : normals) {
    Eigen::Vector3d o;
    Eigen::Vector3d t;
    tangent_basis(n, o, t);
    ASSERT_TRUE(o.allFinite() && t.allFinite()) << n.transpose();
    EXPECT_NEAR(o.dot(n), 0.0, kTolerance);
    EXPECT_NEAR(t.dot(n), 0.0, kTolerance);
    EXPECT_NEAR(o.norm(), 1.0, kTolerance);
    EXPECT_LE((o.cross(t) - n).norm(), kTolerance) << "basis is not right-handed for " << n.transpose();
    const Eigen::Matrix3Xd edges = cone_edges(n, mu, k);
    for (int j = 0; j < k; ++j) {
      const Eigen::Vector3d f = edges.col(j);
      EXPECT_NEAR(f.dot(n), 1.0, kTolerance);
      EXPECT_NEAR((f - n).norm(), mu, kTolerance);
      const Eigen::Vector3d a = f - n;
      const Eigen::Vector3d b = edges.col((j + 1) % k) - n;
      EXPECT_NEAR(std::atan2(a.cross(b).dot(n), a.dot(b)), 2 * std::numbers::pi / k, 1e-12);
    }
  }
}

}  // namespace
}  // namespace pqh
