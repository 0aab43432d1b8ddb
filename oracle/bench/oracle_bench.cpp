// Oracle speed benchmark (issue 4, item 5; not a test): median exact_quality() time on the paper's
// 4-contact x 8-edge bar grasps (32 wrenches in 6-D) and on 16-point random 6-D sets, with the
// split between the CGAL triangulation, the facet planes and exact Wolfe.
//   usage: pqh_oracle_bench [samples]   (default 200; seeds 1..samples, printed)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pqh/objects.h"
#include "pqh/oracle.h"
#include "pqh/wrench.h"

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

struct Summary {
  std::vector<double> total, hull, facets, distance, hull_facets, exact_facets, tests, dd_tests, exact_tests, fallback_tests;
  int inside{0}, outside{0}, other{0};

  void add(const pqh::oracle::ExactResult& r) {
    total.push_back(r.seconds.total);
    hull.push_back(r.seconds.hull);
    facets.push_back(r.seconds.facets);
    distance.push_back(r.seconds.distance);
    hull_facets.push_back(static_cast<double>(r.hull_facets));
    exact_facets.push_back(static_cast<double>(r.exact_facets));
    tests.push_back(static_cast<double>(r.orientation_tests));
    dd_tests.push_back(static_cast<double>(r.double_double_tests));
    exact_tests.push_back(static_cast<double>(r.exact_orientation_tests));
    fallback_tests.push_back(static_cast<double>(r.fallback_orientation_tests));
    (r.sign > 0 ? inside : r.sign < 0 ? outside : other) += 1;
  }

  void print(const char* name) const {
    std::printf("%-28s n=%zu  inside=%d outside=%d zero=%d\n", name, total.size(), inside, outside, other);
    std::printf("  median ms: total %.3f  hull %.3f  facets %.3f  exact-wolfe %.3f  (max total %.3f)\n",
                1e3 * median(total), 1e3 * median(hull), 1e3 * median(facets), 1e3 * median(distance),
                1e3 * *std::max_element(total.begin(), total.end()));
    std::printf("  median hull facets %.0f, facets evaluated exactly %.0f\n", median(hull_facets),
                median(exact_facets));
    std::printf("  median orientation tests %.0f: %.0f needed double-double, %.0f GMP, %.0f uncached\n",
                median(tests), median(dd_tests), median(exact_tests), median(fallback_tests));
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 200;
  if (samples <= 0) {
    std::fprintf(stderr, "usage: pqh_oracle_bench [samples > 0]\n");
    return 2;
  }
  std::printf("seeds 1..%d\n", samples);
  Summary grasps;
  for (int seed = 1; seed <= samples; ++seed) {
    const pqh::Grasp grasp = pqh::sample_grasp(pqh::Object::bar, 4, 8, 0.5, static_cast<std::uint64_t>(seed));
    const pqh::WrenchResult wrenches = pqh::build_wrenches(grasp);
    if (!wrenches.outcome.is_ok()) continue;
    grasps.add(pqh::oracle::exact_quality(wrenches.wrenches));
  }
  grasps.print("bar 4 contacts x 8 edges");
  Summary random;
  for (int seed = 1; seed <= samples; ++seed) {
    pqh::Random generator(static_cast<std::uint64_t>(seed));
    pqh::Points points(6, 16);
    for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = generator.uniform(-0.5, 0.5);
    random.add(pqh::oracle::exact_quality(points));
  }
  random.print("random 16 points in [-.5,.5]^6");
  return 0;
}
