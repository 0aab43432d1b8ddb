// The three expansion policies against each other: agreement, effort, and the paper's claims.
#include <gtest/gtest.h>

#include <cmath>

#include "hull_test_support.h"
#include "pqh/wrench.h"

namespace pqh {
namespace {

using test::run_checked;
using test::uniform_cube;

// pqh and quickhull end on different facets of equal hyperplanes (or the same facet triangulated
// differently), whose offsets are rounded differently: a few eps of data scale 0.5.
constexpr double kPolicyAgreement = 1e-12;

Points random_grasp(std::uint64_t seed, int edges = 8) {
  const Grasp grasp = sample_grasp(Object::bar, 4, edges, 0.5, seed);
  WrenchResult wrenches = build_wrenches(grasp);
  EXPECT_TRUE(wrenches.outcome.is_ok()) << wrenches.outcome.message;
  return wrenches.wrenches;
}

void expect_policies_agree(const Points& points, const std::string& label, int& inside, int& outside) {
  const Result full = run_checked(points, Algorithm::quickhull);
  const Result partial = run_checked(points, Algorithm::pqh);
  const Result heap = run_checked(points, Algorithm::pqh_heap);
  if (full.status == Status::not_full_dimensional) {
    // A grasp can be flat (contacts that span too little); then all go the same min-norm way.
    EXPECT_EQ(partial.status, full.status) << label;
    EXPECT_EQ(partial.quality, full.quality) << label;
    EXPECT_EQ(heap.quality, full.quality) << label;
    return;
  }
  ASSERT_EQ(full.status, Status::ok) << label << ": " << full.message;
  ASSERT_EQ(partial.status, Status::ok) << label;
  ASSERT_EQ(heap.status, Status::ok) << label;
  EXPECT_NEAR(partial.quality, full.quality, kPolicyAgreement) << label;
  EXPECT_EQ(partial.force_closure, full.force_closure) << label;
  // The heap pops the same (offset, slot) minimum the scan finds: the same run, bit for bit.
  EXPECT_EQ(heap.quality, partial.quality) << label;
  EXPECT_EQ(heap.stats.points_added, partial.stats.points_added) << label;
  EXPECT_EQ(heap.stats.hyperplanes_created, partial.stats.hyperplanes_created) << label;
  if (full.quality < 0.0) {
    // Sec. V: when the origin is outside, PQH "behaves exactly like QuickHull".
    ++outside;
    EXPECT_EQ(partial.quality, full.quality) << label;
    EXPECT_EQ(partial.stats.points_added, full.stats.points_added) << label;
    EXPECT_EQ(partial.stats.hyperplanes_created, full.stats.hyperplanes_created) << label;
    EXPECT_EQ(partial.stats.iterations, full.stats.iterations) << label;
    EXPECT_FALSE(partial.stats.terminated_early) << label;
    EXPECT_EQ(partial.definition4_distance, full.definition4_distance) << label;
  } else if (full.quality > 0.0) {
    ++inside;
  }
}

TEST(Policies, AgreeOn200RandomCubeSets) {
  int inside = 0;
  int outside = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const int d = 2 + static_cast<int>(seed % 5);
    const int n = 20 + static_cast<int>(seed % 7) * 12;
    // One set in four is shifted so that the origin may fall outside.
    const double shift = seed % 4 == 0 ? 0.45 : 0.0;
    expect_policies_agree(uniform_cube(d, n, seed, 0.5, shift), "cube seed " + std::to_string(seed), inside,
                          outside);
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 5);
}

TEST(Policies, AgreeOn200RandomGrasps) {
  int inside = 0;
  int outside = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    expect_policies_agree(random_grasp(seed), "bar grasp seed " + std::to_string(seed), inside, outside);
  }
  // A random 4-contact bar grasp is force closure about half of the time.
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 20);
}

// The benchmark's grasps (Sec. V, Fig. 6): 4 contacts x 32 edges, 128 wrenches on 4 ellipses. Seeds
// 170 (a pinched horizon through coplanar facets) and 182 (an apex absorbed from below a facet) are
// the regressions that shaped the absorption rule in core/src/hull/expand.h.
TEST(Policies, AgreeOnBarGraspsWith32Edges) {
  int inside = 0;
  int outside = 0;
  for (std::uint64_t seed : {105u, 170u, 182u}) {
    expect_policies_agree(random_grasp(seed, 32), "k=32 bar grasp seed " + std::to_string(seed), inside, outside);
  }
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    expect_policies_agree(random_grasp(seed, 32), "k=32 bar grasp seed " + std::to_string(seed), inside, outside);
  }
  EXPECT_GT(inside, 3);
  EXPECT_GT(outside, 3);
}

TEST(Policies, PqhAddsStrictlyFewerPointsOnCubeSetsWithTheOriginInside) {
  for (std::uint64_t seed = 300; seed < 312; ++seed) {
    const int d = 3 + static_cast<int>(seed % 3);
    const Points points = uniform_cube(d, 600, seed);
    const Result full = run_checked(points, Algorithm::quickhull);
    const Result partial = run_checked(points, Algorithm::pqh);
    ASSERT_TRUE(full.force_closure) << "seed " << seed;
    EXPECT_LT(partial.stats.points_added, full.stats.points_added) << "seed " << seed;
    EXPECT_LT(partial.stats.hyperplanes_created, full.stats.hyperplanes_created) << "seed " << seed;
    EXPECT_TRUE(partial.stats.terminated_early) << "seed " << seed;
    EXPECT_NEAR(partial.quality, full.quality, kPolicyAgreement) << "seed " << seed;
  }
}

// Algorithm 1 as printed stops when the nearest facet's outside set is empty. A QuickHull outside
// set holds each point once, so a point beyond that facet can wait in another facet's set and the
// loop stops early with too small a quality. Options::verify_lemma2 (the default) closes the gap.
TEST(Policies, AlgorithmOneAsPrintedCanStopEarly) {
  int early_and_wrong = 0;
  for (std::uint64_t seed = 400; seed < 420; ++seed) {
    const Points points = uniform_cube(6, 400, seed);
    Options printed;
    printed.verify_lemma2 = false;
    const Result literal = quality(points, Algorithm::pqh, printed);
    const Result verified = run_checked(points, Algorithm::pqh);
    const Result full = quality(points, Algorithm::quickhull);
    EXPECT_NEAR(verified.quality, full.quality, kPolicyAgreement) << "seed " << seed;
    EXPECT_LE(literal.quality, full.quality + kPolicyAgreement) << "seed " << seed;
    if (literal.quality < full.quality - 1e-6) ++early_and_wrong;
  }
  EXPECT_GT(early_and_wrong, 0);
}

// The paper's Definition 4 overstates the outside distance when the nearest point of the hull lies
// inside an edge: here the tetrahedron ABCD has the edge AB = [(-1,1,0), (1,1,0)] nearest the
// origin, at distance 1 (the point (0,1,0)). The two facets through AB have negative offsets, but
// the origin projects outside both triangles, so Definition 4 takes their nearest vertex instead,
// at sqrt(2); the other two facets face away from the origin.
TEST(Policies, Definition4DiffersFromTheTrueOutsideDistance) {
  Points points(3, 4);
  points << -1, 1, 0, 0,  //
      1, 1, 2, 2,         //
      0, 0, 1, -1;
  for (Algorithm algorithm : test::kEngineAlgorithms) {
    const Result result = run_checked(points, algorithm);
    ASSERT_EQ(result.status, Status::ok);
    EXPECT_NEAR(result.quality, -1.0, 1e-12);
    EXPECT_NEAR(result.definition4_distance, std::sqrt(2.0), 1e-12);
    ASSERT_EQ(result.witness_indices.size(), 2u);  // the min-norm point is the middle of AB
  }
}

}  // namespace
}  // namespace pqh
