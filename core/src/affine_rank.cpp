// The affine rank of a point set from a rank-revealing QR of its centred points, and the
// hyperplane a (numerically) flat set lies in.
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

#include "flat.h"
#include "pqh/min_norm.h"

namespace pqh {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;
// Rows of the centred n x d matrix folded into the running triangle at a time: large enough that
// the fold's overhead is small, small enough that n = 2^26 points need no n x d copy.
constexpr Eigen::Index kBlockRows = 1024;

}  // namespace

int affine_rank(const Points& points) { return affine_rank(points, AffineRankOptions{}); }

namespace {

// The centred points' d x d triangle R (A = Q R for the n x d centred matrix A, in units of
// 2^exponent), by a tall-skinny QR: orthogonal transformations keep the singular values, so R
// carries the rank and the singular directions of the whole centred matrix.
struct CentredTriangle {
  int exponent{0};
  double scaled_s{0.0};
  Eigen::VectorXd centroid;
  Eigen::MatrixXd triangle;
};

CentredTriangle centred_triangle(const Points& points) {
  const Eigen::Index d = points.rows();
  const Eigen::Index n = points.cols();
  CentredTriangle result;
  const double s = points.cwiseAbs().maxCoeff();
  // A power-of-two scaling is exact and keeps the Householder norms clear of over- and underflow.
  result.exponent = std::ilogb(s);
  result.scaled_s = std::ldexp(s, -result.exponent);
  const int exponent = result.exponent;
  const auto scaled = [&](Eigen::Index j) -> Eigen::VectorXd {
    return points.col(j).unaryExpr([exponent](double v) { return std::ldexp(v, -exponent); });
  };
  result.centroid = Eigen::VectorXd::Zero(d);
  for (Eigen::Index j = 0; j < n; ++j) result.centroid += scaled(j);
  result.centroid /= static_cast<double>(n);
  Eigen::MatrixXd triangle = Eigen::MatrixXd::Zero(0, d);
  for (Eigen::Index start = 0; start < n; start += kBlockRows) {
    const Eigen::Index rows = std::min(kBlockRows, n - start);
    Eigen::MatrixXd stack(triangle.rows() + rows, d);
    stack.topRows(triangle.rows()) = triangle;
    for (Eigen::Index j = 0; j < rows; ++j) {
      stack.row(triangle.rows() + j) = (scaled(start + j) - result.centroid).transpose();
    }
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(stack);
    const Eigen::Index kept = std::min(stack.rows(), d);
    triangle = qr.matrixQR().topRows(kept).triangularView<Eigen::Upper>();
  }
  result.triangle = std::move(triangle);
  return result;
}

}  // namespace

int affine_rank(const Points& points, const AffineRankOptions& options) {
  if (!validate_points(points).is_ok()) return -1;
  const Eigen::Index d = points.rows();
  const Eigen::Index n = points.cols();
  if (n == 1 || points.cwiseAbs().maxCoeff() == 0.0) return 0;
  const CentredTriangle centred = centred_triangle(points);
  const Eigen::MatrixXd& triangle = centred.triangle;
  // Column pivoting on the triangle reveals the rank (|R_kk| is non-increasing).
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivoted(triangle);
  const double threshold = options.rounding_factor * static_cast<double>(std::max(n, d)) *
                           kUnitRoundoff * centred.scaled_s;
  int rank = 0;
  const Eigen::Index diagonal = std::min(triangle.rows(), d);
  for (Eigen::Index k = 0; k < diagonal; ++k) {
    if (std::abs(pivoted.matrixQR()(k, k)) > threshold) ++rank;
  }
  return rank;
}

FlatPlane least_spread_plane(const Points& points) {
  FlatPlane plane;
  const Eigen::Index d = points.rows();
  if (!validate_points(points).is_ok() || points.cwiseAbs().maxCoeff() == 0.0) return plane;
  const CentredTriangle centred = centred_triangle(points);
  Eigen::MatrixXd square = Eigen::MatrixXd::Zero(d, d);
  square.topRows(centred.triangle.rows()) = centred.triangle;
  // The right singular vector of the smallest singular value: the direction the points spread
  // least along (JacobiSVD orders singular values decreasingly).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(square, Eigen::ComputeFullV);
  plane.normal = svd.matrixV().col(d - 1);
  plane.offset = std::ldexp(plane.normal.dot(centred.centroid), centred.exponent);
  plane.valid = plane.normal.allFinite() && std::isfinite(plane.offset);
  return plane;
}

}  // namespace pqh
