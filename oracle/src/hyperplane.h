#pragma once
// Hyperplanes through d points, from the maximal minors of the d x (d+1) matrix B = [p_i^T 1].
// g(x) = det[B; x^T 1] = a . x + a0 vanishes on the points, and by Laplace expansion along the last
// row a_k = (-1)^(d+k) M_k and a0 = M_d, where M_k is the minor of B without column k. All minors
// come from one division-free recursion over column subsets (MinorSchedule), run in doubles with a
// rigorous error bound (the filter) and in GMP integers (the exact path).

#include <gmpxx.h>

#include <cstdint>
#include <vector>

namespace pqh::oracle::detail {

/// The recursion, precomputed for one d: minor(mask) = sum of (+/-) B[row][column] * minor(mask
/// without column) over the columns in mask, row = |mask| - 1 (Laplace along the last row).
/// Column d is the column of ones. Minors are listed in increasing mask order, so every minor a
/// term needs is computed before it.
struct MinorSchedule {
  struct Term {
    std::uint16_t below;  ///< mask without the column
    std::uint8_t column;
    bool negative;
  };
  struct Minor {
    std::uint16_t mask;
    std::uint8_t row;
    bool has_one;          ///< the last term is the column of ones
    std::uint32_t first;   ///< terms [first, last) of `terms`
    std::uint32_t last;
  };
  MinorSchedule(int d, int highest_order);
  int d;
  std::vector<Minor> minors;
  std::vector<Term> terms;
};

/// The filter's view of g: value and a rigorous bound on its error, per coefficient.
struct FloatPlane {
  double normal[9]{};        ///< a (first d entries)
  double normal_error[9]{};  ///< |computed a_k - exact a_k| <= normal_error[k]
  double magnitude[10]{};    ///< the absolute recursion of each coefficient (k = d: a0), for later bounds
  double a0{0.0};
  double a0_error{0.0};
};

/// The exact g: integer coefficients (in the units of the integer points).
struct ExactPlane {
  std::vector<mpz_class> normal;  ///< a
  mpz_class a0;
};

/// A sign decided by the filter: -1, +1, or `kUnknownSign` (0 is never certain in floating point).
inline constexpr int kUnknownSign = 2;
/// @return the sign of value when |value| > error, else kUnknownSign.
inline int certain_sign(double value, double error) {
  if (value > error) return 1;
  if (value < -error) return -1;
  return kUnknownSign;
}

/// Error bounds of the floating-point recursion. Entries must satisfy |b_ij| <= 1 (the points are
/// pre-scaled by a power of two), so no minor overflows.
struct FloatFilterBounds {
  /// A minor of order r is a sum of r! products, each of which went through at most
  /// K_r = r(r+1)/2 roundings (one product and r-1 additions per level), so
  /// |computed - exact| <= gamma_{K_r} * (the same recursion on |b_ij|) (Higham, Accuracy and
  /// Stability, Lemma 3.1 and Sec. 3.1). relative_factor(r) = 4 K_r u covers gamma_K/(1-gamma_K) and
  /// the rounding of the absolute recursion itself with room to spare.
  static double relative_factor(int order);
  /// Absolute slack for underflow: a product below 2^-1022 loses up to 2^-1075, and an entry scaled
  /// below 2^-1022 as much; with at most 9! * 45 < 2^24 such losses the total stays below 2^-1050.
  /// 2^-500 is far above that and also keeps every square in the distance filter normal.
  /// Anything smaller than this is simply decided exactly.
  static constexpr double kAbsoluteSlack = 0x1p-500;
};

/// Computes the maximal minors in doubles with error bounds.
class FloatPlaneEngine {
 public:
  explicit FloatPlaneEngine(int d);
  /// rows[i] points to the d coordinates of the i-th point (|entries| <= 1).
  void compute(const double* const* rows, FloatPlane& plane);
  [[nodiscard]] const MinorSchedule& schedule() const { return schedule_; }

 private:
  MinorSchedule schedule_;
  std::vector<double> value_;
  std::vector<double> magnitude_;
};

/// Computes the maximal minors exactly, reusing its GMP storage from call to call.
class ExactPlaneEngine {
 public:
  explicit ExactPlaneEngine(int d);
  void compute(const mpz_class* const* rows, ExactPlane& plane);

 private:
  MinorSchedule schedule_;
  std::vector<mpz_class> value_;
};

/// a . q + a0 for an integer point q.
mpz_class evaluate(const ExactPlane& plane, const mpz_class* q);

/// The squared distance a0^2 / |a|^2 from the origin to {g = 0}, in integer units.
/// @pre the normal is non-zero.
mpq_class squared_offset(const ExactPlane& plane);

/// The affine rank of the integer points (fraction-free Gaussian elimination on their
/// differences): d exactly when they span R^d.
int affine_rank(const std::vector<const mpz_class*>& points, int d);

}  // namespace pqh::oracle::detail
