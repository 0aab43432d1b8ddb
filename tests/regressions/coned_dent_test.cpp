// Inputs whose origin lies inside only with a point the dent rule would set aside: the engine cones
// over the dent instead (Options::cone_dents, which quality() tries when a run set points aside
// and its answer is not certified), and the certificate proves the answer.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"

namespace pqh {
namespace {

// Three sets (6-D with 24 points, a duplicate pair and coordinates of 1e-14 and 1e-316; 4-D with
// 16 points in five near-duplicate pairs; 6-D with 24 points at s = 1.8e-4 in three near-duplicate
// pairs) whose exact Q is 0.882, 0.00119 and 3.7e-8. Adding one or more
// of their points makes a dent that no absorption repairs, and each such point is essential: the
// hull of the others leaves the origin outside (the first set: exact Q -1.06 without point 14).
// Set aside, every algorithm answered 0, uncertified. Coned over the dent, the winding-number
// certificate, which needs no convexity, proves the exact answer.
TEST(ConedDentRegression, EssentialApexBehindADentIsConedAndTheAnswerCertified) {
  for (const char* file : {"corpus/lemmas/regression-essential-apex-behind-a-dent-6d-1.bin",
                           "corpus/lemmas/regression-essential-apexes-behind-dents-4d.bin",
                           "corpus/quality_diff/regression-essential-apexes-behind-dents-6d.bin"}) {
    const Points points = decoded(file);
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    ASSERT_GT(exact.quality, 1e-9 * points.cwiseAbs().maxCoeff()) << file << ": the premise, the origin inside";
    Options coned;
    coned.cone_dents = true;
    coned.keep_hull = true;
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      const std::string name = std::string(file) + " " + std::string(to_string(algorithm));
      const Result first = quality(points, algorithm, coned);
      ASSERT_EQ(first.status, Status::ok) << name << ": " << first.message;
      EXPECT_FALSE(first.coned_dents.empty()) << name << ": the premise, an apex coned over a dent";
      EXPECT_TRUE(first.skipped_points.empty()) << name;
      EXPECT_TRUE(first.certified) << name << " [" << first.lower_bound << ", " << first.upper_bound << "]";
      // On these sets the dents lie within check_hull()'s tolerance (the rule sets an apex aside
      // at the new facets' thickness, far below it).
      const HullCheck check = check_hull(points, first, coned);
      EXPECT_TRUE(check.ok()) << name << "\n" << check.summary();
    }
    // The default options: the first run sets the point aside, and quality() cones the dent.
    expect_exact_and_certified(points, exact);
  }
}

}  // namespace
}  // namespace pqh
