// The affine rank of a point set from a rank-revealing QR of its centred points.
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pqh/min_norm.h"

namespace pqh {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;
// Rows of the centred n x d matrix folded into the running triangle at a time: large enough that
// the fold's overhead is small, small enough that n = 2^26 points need no n x d copy.
constexpr Eigen::Index kBlockRows = 1024;

}  // namespace

int affine_rank(const Points& points) { return affine_rank(points, AffineRankOptions{}); }

int affine_rank(const Points& points, const AffineRankOptions& options) {
  if (!validate_points(points).is_ok()) return -1;
  const Eigen::Index d = points.rows();
  const Eigen::Index n = points.cols();
  const double s = points.cwiseAbs().maxCoeff();
  if (n == 1 || s == 0.0) return 0;
  // A power-of-two scaling is exact and keeps the Householder norms clear of over- and underflow.
  const int exponent = std::ilogb(s);
  const double scaled_s = std::ldexp(s, -exponent);
  const auto scaled = [&](Eigen::Index j) -> Eigen::VectorXd {
    return points.col(j).unaryExpr([exponent](double v) { return std::ldexp(v, -exponent); });
  };
  Eigen::VectorXd centroid = Eigen::VectorXd::Zero(d);
  for (Eigen::Index j = 0; j < n; ++j) centroid += scaled(j);
  centroid /= static_cast<double>(n);

  // Tall-skinny QR: orthogonal transformations keep the singular values, so the d x d triangle of
  // the stacked [R; next rows] carries the rank of the whole centred matrix. Column pivoting on
  // that triangle then reveals it (|R_kk| is non-increasing).
  Eigen::MatrixXd triangle = Eigen::MatrixXd::Zero(0, d);
  for (Eigen::Index start = 0; start < n; start += kBlockRows) {
    const Eigen::Index rows = std::min(kBlockRows, n - start);
    Eigen::MatrixXd stack(triangle.rows() + rows, d);
    stack.topRows(triangle.rows()) = triangle;
    for (Eigen::Index j = 0; j < rows; ++j) {
      stack.row(triangle.rows() + j) = (scaled(start + j) - centroid).transpose();
    }
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(stack);
    const Eigen::Index kept = std::min(stack.rows(), d);
    triangle = qr.matrixQR().topRows(kept).triangularView<Eigen::Upper>();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivoted(triangle);
  const double threshold = options.rounding_factor * static_cast<double>(std::max(n, d)) *
                           kUnitRoundoff * scaled_s;
  int rank = 0;
  const Eigen::Index diagonal = std::min(triangle.rows(), d);
  for (Eigen::Index k = 0; k < diagonal; ++k) {
    if (std::abs(pivoted.matrixQR()(k, k)) > threshold) ++rank;
  }
  return rank;
}

}  // namespace pqh
