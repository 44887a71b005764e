#pragma once
/// \file
/// Symmetric banded matrices and their LDL^T factorisation, for the finite-element catenary.
/// The degrees of freedom of the FE model are numbered by position along the line, so its
/// matrices are banded with a half-bandwidth of a few entries (5 for two wires); a dedicated
/// band solver is several times faster per step than a general sparse one (docs/fe-model.md).

#include <cstddef>
#include <vector>

namespace pantosim {

/// Symmetric n x n matrix with A(i, j) = 0 for |i - j| > b. The lower band is stored by rows:
/// row i holds A(i, i-b) ... A(i, i-1) contiguously (entries left of column 0 are zero).
class BandedMatrix {
 public:
  BandedMatrix() = default;
  /// Zero matrix of size n, half-bandwidth b >= 0.
  BandedMatrix(int n, int bandwidth);

  int size() const { return n_; }
  int bandwidth() const { return b_; }
  /// A(i, i).
  double diagonal(int i) const { return diag_[static_cast<std::size_t>(i)]; }
  /// A(i, j) for any i, j (0 outside the band).
  double operator()(int i, int j) const;
  /// A(i, j) += value and A(j, i) += value (once for i == j). Precondition: |i - j| <= b.
  void add(int i, int j, double value);
  /// y = A x (x and y of length n, not aliased).
  void multiply(const double* x, double* y) const;
  /// this += s * other (same size and bandwidth).
  void add_scaled(const BandedMatrix& other, double s);

  const std::vector<double>& diagonal_entries() const { return diag_; }
  const std::vector<double>& lower_entries() const { return lower_; }

 private:
  friend class BandedTwoSidedLdlt;
  int n_ = 0;
  int b_ = 0;
  std::vector<double> diag_;          ///< n
  std::vector<double> lower_;         ///< n b, row i at [i b, (i+1) b)
};

/// The same matrix stored as full rows (2b + 1 entries each), for a fast product: each y_i is
/// an independent dot product (no scatter), which the compiler vectorises.
class BandedRows {
 public:
  BandedRows() = default;
  explicit BandedRows(const BandedMatrix& a);
  int size() const { return n_; }
  /// y = A x (x and y of length n, not aliased).
  void multiply(const double* x, double* y) const;

 private:
  int n_ = 0;
  int b_ = 0;
  std::vector<double> rows_;          ///< n (2b + 1), row i holds A(i, i-b) ... A(i, i+b)
};

/// In-place LDL^T of a symmetric positive-definite banded matrix (no pivoting: the FE
/// iteration matrices M + c1 C + c2 K are positive definite). Solving does not allocate.
class BandedLdlt {
 public:
  /// Factorise; returns false (and leaves the object unusable) if a pivot is not positive.
  /// Allocates only the first time (or when the size grows).
  bool factor(const BandedMatrix& a);
  bool ok() const { return ok_; }
  int size() const { return n_; }

  /// x <- A^{-1} x, x of length n.
  void solve(double* x) const;

  /// Solve A x = r for a right-hand side r with few entries (rhs_index[k], rhs_value[k]),
  /// truncating the exponentially decaying tails of the solution where |x| < tol max|x| over
  /// a whole band (docs/fe-model.md, "local responses"). Writes x into `out` (length n, zero on
  /// entry outside the returned range, which the caller clears after use) and returns the
  /// range [first, last] it wrote. `work` is scratch of length n, zero on entry and on exit.
  void solve_local(const int* rhs_index, const double* rhs_value, int count, double tol,
                   double* out, double* work, int& first, int& last) const;

 private:
  friend class BandedTwoSidedLdlt;
  int n_ = 0;
  int b_ = 0;
  bool ok_ = false;
  std::vector<double> inv_diag_;      ///< 1 / D
  std::vector<double> lower_;         ///< unit lower factor L, rows as in BandedMatrix
  std::vector<double> pivot_;         ///< D (scratch of factor(), kept to avoid allocation)
  std::vector<double> row_work_;      ///< b + 1, scratch of factor()
};

/// Two-sided ("twisted") LDL^T of the same kind of matrix, for a faster full solve: the upper
/// half is factorised from the top, the lower half from the bottom (reversed order), and the b
/// unknowns in the middle, which separate them, by a small dense Cholesky of their Schur
/// complement. Forward and backward substitution then run as two independent recurrences,
/// interleaved, which halves the latency chain of the single-sided solve (the band solve is
/// latency-bound, not bandwidth-bound, at b of a few). Same arithmetic cost as BandedLdlt;
/// results agree with it to round-off. Falls back to BandedLdlt for small n or large b.
class BandedTwoSidedLdlt {
 public:
  /// Factorise; returns false if the matrix is not positive definite. Allocates only the
  /// first time (or when the size grows).
  bool factor(const BandedMatrix& a);
  bool ok() const { return ok_; }
  int size() const { return n_; }
  /// x <- A^{-1} x, x of length n. Does not allocate.
  void solve(double* x) const;

 private:
  int n_ = 0;
  int b_ = 0;
  int split_ = 0;                     ///< k: rows [0, k) top, [k, k + b) middle, [k + b, n) bottom
  bool two_sided_ = false;            ///< false: `top_` holds the whole matrix
  bool ok_ = false;
  BandedMatrix top_matrix_;           ///< rows [0, k + b), natural order
  BandedMatrix bottom_matrix_;        ///< rows [k, n), reversed order
  BandedLdlt top_;                    ///< of top_matrix_ (its last b rows give the coupling)
  BandedLdlt bottom_;                 ///< of bottom_matrix_
  std::vector<double> middle_;        ///< b x b, Cholesky factor of the middle Schur complement
};

}  // namespace pantosim
