#include "min_norm_exact.h"

#include <Eigen/LU>

#include <algorithm>
#include <limits>

namespace pqh::oracle::detail {
namespace {

// The float run only guesses a corral, so its tolerances only decide when to stop guessing; they
// are relative to the unit scale of the points (|p_ij| <= 1).
constexpr double kFloatOptimality = 1e-13;  // Wolfe's Z1: |x|^2 - min x.p_j below this stops
constexpr double kFloatWeight = 1e-13;      // Wolfe's Z2: a weight below this leaves the corral
constexpr int kFloatCycleFactor = 20;       // major cycles at most 20 (n + d) + 100

// Affine min-norm weights of the corral in doubles: alpha with sum 1 and x.(p_i - p_0) = 0.
bool float_affine_weights(const Points& points, const std::vector<std::int32_t>& corral,
                          Eigen::VectorXd& alpha) {
  const auto m = static_cast<Eigen::Index>(corral.size());
  Eigen::MatrixXd system(m, m);
  for (Eigen::Index j = 0; j < m; ++j) system(0, j) = 1.0;
  for (Eigen::Index i = 1; i < m; ++i) {
    const Eigen::VectorXd difference = points.col(corral[static_cast<std::size_t>(i)]) - points.col(corral[0]);
    for (Eigen::Index j = 0; j < m; ++j) system(i, j) = difference.dot(points.col(corral[static_cast<std::size_t>(j)]));
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
  if (!lu.isInvertible()) return false;
  Eigen::VectorXd right = Eigen::VectorXd::Zero(m);
  right(0) = 1.0;
  alpha = lu.solve(right);
  return alpha.allFinite();
}

// Exact affine min-norm weights of the corral; false when the corral is affinely dependent.
bool exact_affine_weights(const IntegerPoints& points, const std::vector<std::int32_t>& corral,
                          std::vector<mpq_class>& alpha) {
  const std::size_t m = corral.size();
  const int d = points.d;
  std::vector<mpz_class> gram(m * m);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i; j < m; ++j) {
      mpz_class dot = 0;
      const mpz_class* a = points.column(corral[i]);
      const mpz_class* b = points.column(corral[j]);
      for (int k = 0; k < d; ++k) mpz_addmul(dot.get_mpz_t(), a[k].get_mpz_t(), b[k].get_mpz_t());
      gram[i * m + j] = dot;
      gram[j * m + i] = dot;
    }
  }
  // Rows: sum alpha = 1, then (q_i - q_0) . x = 0. Gaussian elimination in rationals, m <= 9.
  std::vector<mpq_class> system(m * (m + 1));
  auto at = [&](std::size_t row, std::size_t column) -> mpq_class& { return system[row * (m + 1) + column]; };
  for (std::size_t j = 0; j < m; ++j) at(0, j) = 1;
  at(0, m) = 1;
  for (std::size_t i = 1; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) at(i, j) = gram[i * m + j] - gram[j];
    at(i, m) = 0;
  }
  for (std::size_t column = 0; column < m; ++column) {
    std::size_t pivot = column;
    while (pivot < m && sgn(at(pivot, column)) == 0) ++pivot;
    if (pivot == m) return false;
    if (pivot != column) {
      for (std::size_t k = 0; k <= m; ++k) std::swap(at(pivot, k), at(column, k));
    }
    const mpq_class inverse = 1 / at(column, column);
    for (std::size_t k = column; k <= m; ++k) at(column, k) *= inverse;
    for (std::size_t i = 0; i < m; ++i) {
      if (i == column || sgn(at(i, column)) == 0) continue;
      const mpq_class factor = at(i, column);
      for (std::size_t k = column; k <= m; ++k) at(i, k) -= factor * at(column, k);
    }
  }
  alpha.resize(m);
  for (std::size_t i = 0; i < m; ++i) alpha[i] = at(i, m);
  return true;
}

std::int32_t least_norm_point(const IntegerPoints& points) {
  std::int32_t best = 0;
  mpz_class best_norm;
  mpz_class norm;
  for (std::int64_t j = 0; j < points.n; ++j) {
    norm = 0;
    const mpz_class* q = points.column(j);
    for (int k = 0; k < points.d; ++k) mpz_addmul(norm.get_mpz_t(), q[k].get_mpz_t(), q[k].get_mpz_t());
    if (j == 0 || norm < best_norm) {
      best_norm = norm;
      best = static_cast<std::int32_t>(j);
    }
  }
  return best;
}

}  // namespace

void common_denominator(const IntegerPoints& points, const std::vector<std::int32_t>& indices,
                        const std::vector<mpq_class>& weights, std::vector<mpz_class>& numerator,
                        mpz_class& denominator) {
  denominator = 1;
  for (const mpq_class& w : weights) mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), w.get_den_mpz_t());
  numerator.assign(static_cast<std::size_t>(points.d), mpz_class(0));
  mpz_class scaled;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    mpz_divexact(scaled.get_mpz_t(), denominator.get_mpz_t(), weights[i].get_den_mpz_t());
    scaled *= weights[i].get_num();
    const mpz_class* q = points.column(indices[i]);
    for (int k = 0; k < points.d; ++k) {
      mpz_addmul(numerator[static_cast<std::size_t>(k)].get_mpz_t(), scaled.get_mpz_t(), q[k].get_mpz_t());
    }
  }
}

std::vector<std::int32_t> float_corral(const Points& points) {
  const Eigen::Index n = points.cols();
  Eigen::Index start = 0;
  points.colwise().squaredNorm().minCoeff(&start);
  std::vector<std::int32_t> corral{static_cast<std::int32_t>(start)};
  std::vector<double> weights{1.0};
  Eigen::VectorXd x = points.col(start);
  const std::int64_t cap = kFloatCycleFactor * (n + points.rows()) + 100;
  for (std::int64_t cycle = 0; cycle < cap; ++cycle) {
    Eigen::Index entering = 0;
    const double lowest = (x.transpose() * points).minCoeff(&entering);
    if (x.squaredNorm() - lowest <= kFloatOptimality) break;
    if (std::find(corral.begin(), corral.end(), entering) != corral.end()) break;
    if (corral.size() > static_cast<std::size_t>(points.rows())) break;
    corral.push_back(static_cast<std::int32_t>(entering));
    weights.push_back(0.0);
    for (;;) {
      Eigen::VectorXd alpha;
      if (!float_affine_weights(points, corral, alpha)) return corral;
      if (alpha.minCoeff() > kFloatWeight) {
        weights.assign(alpha.data(), alpha.data() + alpha.size());
        break;
      }
      double theta = 1.0;
      for (std::size_t i = 0; i < corral.size(); ++i) {
        if (alpha(static_cast<Eigen::Index>(i)) <= kFloatWeight) {
          theta = std::min(theta, weights[i] / (weights[i] - alpha(static_cast<Eigen::Index>(i))));
        }
      }
      std::vector<std::int32_t> kept;
      std::vector<double> kept_weights;
      for (std::size_t i = 0; i < corral.size(); ++i) {
        const double w = weights[i] + theta * (alpha(static_cast<Eigen::Index>(i)) - weights[i]);
        if (w > kFloatWeight) {
          kept.push_back(corral[i]);
          kept_weights.push_back(w);
        }
      }
      if (kept.empty()) return corral;
      corral.swap(kept);
      weights.swap(kept_weights);
    }
    x = Eigen::VectorXd::Zero(points.rows());
    for (std::size_t i = 0; i < corral.size(); ++i) x += weights[i] * points.col(corral[i]);
  }
  return corral;
}

ExactMinNorm exact_min_norm(const IntegerPoints& points, const std::vector<std::int32_t>& warm_corral,
                            std::int64_t cycle_cap) {
  ExactMinNorm result;
  std::vector<std::int32_t> corral = warm_corral;
  std::sort(corral.begin(), corral.end());
  corral.erase(std::unique(corral.begin(), corral.end()), corral.end());
  std::vector<mpq_class> alpha;
  const bool warm = !corral.empty() && corral.front() >= 0 && corral.back() < points.n &&
                    corral.size() <= static_cast<std::size_t>(points.d) + 1 &&
                    exact_affine_weights(points, corral, alpha);
  ++result.affine_solves;
  std::vector<mpq_class> weights;
  if (warm) {
    // Any point of the corral's relative interior is a valid start for the minor cycle.
    weights.assign(corral.size(), mpq_class(1, static_cast<unsigned long>(corral.size())));
    result.warm_start_used = true;
  } else {
    corral = {least_norm_point(points)};
    weights = {mpq_class(1)};
    alpha = weights;
  }
  std::vector<mpz_class> numerator;
  mpz_class denominator;
  mpz_class squared;
  mpz_class dot;
  mpz_class lowest;
  for (;;) {
    // Minor cycle: move towards the affine min-norm point until every weight is positive.
    for (bool first = true;; first = false) {
      if (!first) {
        if (!exact_affine_weights(points, corral, alpha)) {
          result.status = Status::numerical_failure;
          result.message = "exact Wolfe: corral became affinely dependent (internal error)";
          return result;
        }
        ++result.affine_solves;
      }
      if (std::all_of(alpha.begin(), alpha.end(), [](const mpq_class& a) { return sgn(a) > 0; })) {
        weights = alpha;
        break;
      }
      mpq_class theta = 1;
      for (std::size_t i = 0; i < corral.size(); ++i) {
        if (sgn(alpha[i]) <= 0) {
          const mpq_class step = weights[i] / (weights[i] - alpha[i]);
          if (step < theta) theta = step;
        }
      }
      std::vector<std::int32_t> kept;
      std::vector<mpq_class> kept_weights;
      for (std::size_t i = 0; i < corral.size(); ++i) {
        mpq_class w = weights[i] + theta * (alpha[i] - weights[i]);
        if (sgn(w) > 0) {
          kept.push_back(corral[i]);
          kept_weights.push_back(std::move(w));
        }
      }
      corral.swap(kept);
      weights.swap(kept_weights);
    }
    // Major cycle: Wolfe's criterion x.q_j >= |x|^2, i.e. D (X.q_j) >= |X|^2, decided exactly.
    common_denominator(points, corral, weights, numerator, denominator);
    squared = 0;
    for (const mpz_class& c : numerator) mpz_addmul(squared.get_mpz_t(), c.get_mpz_t(), c.get_mpz_t());
    std::int64_t entering = -1;
    for (std::int64_t j = 0; j < points.n; ++j) {
      dot = 0;
      const mpz_class* q = points.column(j);
      for (int k = 0; k < points.d; ++k) {
        mpz_addmul(dot.get_mpz_t(), numerator[static_cast<std::size_t>(k)].get_mpz_t(), q[k].get_mpz_t());
      }
      if (entering < 0 || dot < lowest) {
        lowest = dot;
        entering = j;
      }
    }
    ++result.major_cycles;
    if (lowest * denominator >= squared) break;
    if (result.major_cycles >= cycle_cap) {
      result.status = Status::iteration_limit;
      result.message = "exact Wolfe: major-cycle cap reached";
      return result;
    }
    corral.push_back(static_cast<std::int32_t>(entering));
    weights.emplace_back(0);
    alpha.clear();
    if (!exact_affine_weights(points, corral, alpha)) {
      result.status = Status::numerical_failure;
      result.message = "exact Wolfe: entering point is affinely dependent (internal error)";
      return result;
    }
    ++result.affine_solves;
  }
  result.squared_norm = mpq_class(squared, denominator * denominator);
  result.squared_norm.canonicalize();
  result.corral = std::move(corral);
  result.weights = std::move(weights);
  return result;
}

}  // namespace pqh::oracle::detail
