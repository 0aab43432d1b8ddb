#pragma once
// The partial hull's inscribed-ball bound, as the lemmas fuzz target records it: its smallest facet
// offset, from the Lemma 1 switch on, after each expansion. Shared by tests/regressions and
// tests/properties.
#include <algorithm>
#include <cmath>
#include <vector>

#include "pqh/quality.h"

namespace pqh {

class BallBound : public Observer {
 public:
  void on_lemma1_switch(const PartialHull& hull) override { record(hull); }
  void on_expand(const PartialHull& hull, const Facet&, std::int32_t) override {
    if (!bounds.empty()) record(hull);
  }
  std::vector<double> bounds;

 private:
  void record(const PartialHull& hull) {
    double smallest = INFINITY;
    for (const Facet& facet : hull.facets()) smallest = std::min(smallest, facet.offset);
    bounds.push_back(smallest);
  }
};

}  // namespace pqh
