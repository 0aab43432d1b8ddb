// A program outside the pqh tree, built against the installed package.
#include <iostream>

#include "pqh/oracle.h"
#include "pqh/wrench.h"

int main() {
  pqh::Grasp grasp;
  grasp.contacts.push_back({Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(-1, 0, 0)});
  const pqh::WrenchResult wrenches = pqh::build_wrenches(grasp);
  pqh::Points simplex = pqh::Points::Zero(2, 3);
  simplex(0, 1) = 1;
  simplex(1, 2) = 1;
  const int sign = pqh::oracle::exact_orientation(simplex);
  const bool ok = wrenches.outcome.is_ok() && wrenches.wrenches.cols() == 8 && sign != 0;
  std::cout << "consumer: " << (ok ? "1 passed, 0 failed" : "0 passed, 1 failed") << '\n';
  return ok ? 0 : 1;
}
