#pragma once
/// \file
/// Symmetric banded matrices and their LDL^T factorisation, for the finite-element catenary.
/// The degrees of freedom of the FE model are numbered by position along the line, so its
/// matrices are banded with a half-bandwidth of a few entries (5 for two wires); a dedicated
/// band solver is several times faster per step than a general sparse one (docs/fe-model.md).

#include <cstddef>
#include <new>
#include <string>
#include <string_view>
#include <vector>

namespace pantosim {

/// The SIMD kernel variant the FE solver uses on this processor: the widest it supports
/// ("baseline", "avx2" or "avx512"), unless the environment variable PANTOSIM_SIMD names a
/// narrower one (docs/fe-model.md, "Speed").
std::string simd_variant();
/// Every variant compiled in that this processor can run, narrowest first.
std::vector<std::string> available_simd_variants();

/// Allocator of cache-line-aligned (64-byte) blocks, for the arrays the SIMD kernels stream:
/// a vector load then never straddles two cache lines.
template <class T>
struct CacheAlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheAlignedAllocator() = default;
  template <class U>
  CacheAlignedAllocator(const CacheAlignedAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlignment); }
  template <class U>
  bool operator==(const CacheAlignedAllocator<U>&) const {
    return true;
  }
};
/// A vector of doubles on a cache-line boundary.
using AlignedDoubles = std::vector<double, CacheAlignedAllocator<double>>;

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
  /// The diagonal block of rows and columns [first, first + count) (same bandwidth).
  BandedMatrix block(int first, int count) const;

  const std::vector<double>& diagonal_entries() const { return diag_; }
  const std::vector<double>& lower_entries() const { return lower_; }

 private:
  int n_ = 0;
  int b_ = 0;
  std::vector<double> diag_;   ///< n
  std::vector<double> lower_;  ///< n b, row i at [i b, (i+1) b)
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
  std::vector<double> rows_;  ///< n (2b + 1), row i holds A(i, i-b) ... A(i, i+b)
};

class BandedPartitionedLdlt;
class TaskTeam;

/// Work a solve does on its calling thread while another thread solves its part
/// (BandedPartitionedLdlt::solve_stored): call(context).
struct Alongside {
  void (*call)(void*) = nullptr;
  void* context = nullptr;

  /// The callable f() (kept by reference: it must outlive the solve).
  template <class F>
  static Alongside of(const F& f) {
    return {[](void* c) { (*static_cast<const F*>(c))(); },
            const_cast<void*>(static_cast<const void*>(&f))};
  }
};

/// y = A x for a symmetric banded A with x and y in the storage order of a
/// BandedPartitionedLdlt (no reordering, for the FE step's vectors): the entries inside one
/// interior block by the lanes kernel (all blocks at once, for the distances from the diagonal
/// at which at least 1/8 of the rows have an entry), the rest (rows and columns of the
/// separators, rare distances) from a list. The layout's kernels are used; A may have any
/// bandwidth.
class StoredBandedProduct {
 public:
  StoredBandedProduct() = default;
  StoredBandedProduct(const BandedMatrix& a, const BandedPartitionedLdlt& layout);
  /// y = A x, both of length layout.storage_size() (padding zero in x, written zero in y), not
  /// aliased. Does not allocate. With two groups of lanes and a `team` of at least two, each
  /// group's rows are multiplied by a member of its own (the same results).
  void multiply(const double* x, double* y, TaskTeam* team = nullptr) const;

 private:
  int rows_ = 0;    ///< rows per interior block (0: not partitioned, `whole_` is used)
  int lanes_ = 1;   ///< interior blocks
  int groups_ = 1;  ///< groups of lanes (the layout's)
  int size_ = 0;    ///< storage size
  const void* group_kernels_ = nullptr;  ///< the layout's simd::Kernels of one group
  BandedRows whole_;
  std::vector<int> distance_;    ///< distances from the diagonal in the lanes kernel
  AlignedDoubles lower_, diag_;  ///< compact lane layout (simd/kernels.hpp, lane_product)
  // The other entries, by storage row: y[row] += value x[column].
  std::vector<int> rest_row_, rest_column_;
  std::vector<double> rest_value_;
};

/// In-place LDL^T of a symmetric positive-definite banded matrix (no pivoting: the FE
/// iteration matrices M + c1 C + c2 K are positive definite). Solving does not allocate.
class BandedLdlt {
 public:
  /// Factorise; returns false (and leaves the object unusable) if a pivot is not positive.
  /// Allocates only the first time (or when the size grows). With `definite` false, for a
  /// symmetric indefinite matrix (still without pivoting): pivots of either sign are accepted
  /// and counted (negative_pivots()), and it fails only for a pivot that is not finite or is
  /// smaller than 1e-12 of its row's entries (the matrix then nearly singular).
  bool factor(const BandedMatrix& a, bool definite = true);
  bool ok() const { return ok_; }
  int size() const { return n_; }
  /// Negative pivots of the last factorisation: by Sylvester's law of inertia the number of
  /// negative eigenvalues of the matrix (0 after a definite one).
  int negative_pivots() const { return negative_; }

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
  friend class BandedPartitionedLdlt;
  int n_ = 0;
  int b_ = 0;
  bool ok_ = false;
  int negative_ = 0;
  std::vector<double> inv_diag_;  ///< 1 / D
  std::vector<double> lower_;     ///< unit lower factor L, rows as in BandedMatrix
  std::vector<double> pivot_;     ///< D (scratch of factor(), kept to avoid allocation)
  std::vector<double> row_work_;  ///< b + 1, scratch of factor()
};

/// The same factorisation split into independent parts, for a fast full solve
/// (docs/fe-model.md, "Speed"). The rows are cut into `lanes` interior blocks separated by
/// blocks of b rows (the separators, which decouple the interiors); each interior is
/// factorised on its own and the lanes are solved together, interleaved, so that the vector
/// unit advances `lanes` recurrences per instruction and the latency chain of the solve is
/// `lanes` times shorter. The separators are then found from the small dense Schur complement
/// of the interiors, and each interior is corrected by its spikes (its response to the
/// separators next to it), kept only where they exceed 2^-60 of their peak: the matrices of
/// the FE step have fast-decaying inverses, so the spikes are a few dozen rows long.
/// Results agree with BandedLdlt to round-off. Falls back to it for small n. The solves use
/// scratch held by the object: one object must not be solved from two threads at once.
///
/// With `groups` = 2 the blocks are stored as two groups of half the lanes each, one after the
/// other, which two threads solve at once (solve_stored() with a TaskTeam): the same blocks, the
/// same arithmetic, the same results bit for bit, each thread on its own memory.
class BandedPartitionedLdlt {
 public:
  friend class StoredBandedProduct;
  /// Factorise (allocates); returns false if the matrix is not positive definite.
  /// `variant` names the SIMD kernels to use (one of available_simd_variants(); empty: the
  /// default, simd_variant()); `groups` is 1 or 2 (2 is taken as 1 where the variant has no
  /// half-lane kernels or the matrix is too small to be partitioned).
  bool factor(const BandedMatrix& a, std::string_view variant = {}, int groups = 1);
  bool ok() const { return ok_; }
  int size() const { return n_; }
  /// Interior blocks solved together (1 when the plain factorisation is used).
  int lanes() const { return partitioned_ ? lanes_ : 1; }
  /// Groups of lanes stored apart (1 or 2).
  int groups() const { return groups_; }
  /// Storage index of the first interior row of group g <= groups() (groups(): the start of
  /// the separators, storage_size() when not partitioned). Group g owns [group_begin(g),
  /// group_begin(g + 1)).
  int group_begin(int g) const {
    return partitioned_ ? g * rows_ * (lanes_ / groups_) : (g == 0 ? 0 : n_);
  }
  /// Rows of each block that the spikes reach (from its top and from its bottom, together):
  /// the cost of the correction step, per lane and separator unknown.
  int spike_rows() const { return top_rows_ + bottom_rows_; }
  /// x <- A^{-1} x, x of length n. Does not allocate.
  void solve(double* x) const;

  /// The solver's own ordering of the unknowns, in which solve_stored() needs no reordering:
  /// the interior blocks interleaved (row r of block j at r lanes + j, the last block padded
  /// with rows that must hold zero), then the separators. Identity when not partitioned.
  int storage_size() const { return partitioned_ ? rows_ * lanes_ + (lanes_ - 1) * b_ : n_; }
  /// Where unknown i (natural order) is stored.
  int storage_index(int i) const;
  /// x = A^{-1} rhs with both in the storage order (length storage_size(); padding zero in rhs,
  /// and then in x), rhs and x distinct. Does not allocate. With two groups and a `team` of at
  /// least two, the groups' lanes are solved by two of its members at once. `alongside`, if
  /// given, is called once on the calling thread while the interiors are solved (after its own
  /// group, while the other member finishes): work of the caller's that touches neither rhs,
  /// x nor this object.
  void solve_stored(const double* rhs, double* x, TaskTeam* team = nullptr,
                    const Alongside* alongside = nullptr) const;

 private:
  /// Index of entry `unit` (< `units`, per lane) of `lane` in an array interleaved by lanes
  /// within each group, the groups one after the other: unit * lanes + lane for one group.
  size_t lane_at(size_t unit, int lane, size_t units) const {
    const size_t width = static_cast<size_t>(lanes_ / groups_);
    const size_t g = static_cast<size_t>(lane) / width;
    return (g * units + unit) * width + static_cast<size_t>(lane) % width;
  }

  int n_ = 0;
  int b_ = 0;
  int lanes_ = 1;
  int groups_ = 1;
  /// The simd::Kernels of one group: the variant's, or its half-lane ones with two groups.
  const void* group_kernels_ = nullptr;
  int rows_ = 0;              ///< rows per interior block (the last one padded)
  bool partitioned_ = false;  ///< false: `whole_` holds the factor
  bool ok_ = false;
  BandedLdlt whole_;
  std::vector<int> start_;        ///< first row of each interior block
  std::vector<int> count_;        ///< its real rows (<= rows_)
  std::vector<int> separator_;    ///< first row of each separator block
  BandedMatrix block_matrix_;     ///< scratch of factor()
  BandedLdlt block_factor_;       ///< scratch of factor()
  AlignedDoubles lane_lower_;     ///< (rows_ + b) b lanes, interleaved (simd/kernels.hpp)
  AlignedDoubles lane_inv_diag_;  ///< rows_ lanes
  mutable AlignedDoubles stored_rhs_, stored_x_;  ///< storage_size(), scratch of solve()
  std::vector<int> storage_;                      ///< storage_index() of every unknown
  // Couplings A(i, g) of separator rows g to interior rows i (storage index): row g's entries
  // at [coupling_begin_[s], coupling_begin_[s + 1]) for separator unknown s.
  std::vector<int> coupling_begin_, coupling_row_;
  std::vector<double> coupling_value_;
  std::vector<double> schur_;          ///< Cholesky factor L of the separators' Schur complement
  std::vector<double> schur_inverse_;  ///< the Schur complement's inverse, by columns
  mutable std::vector<double> separator_x_;  ///< solve scratch
  // Truncated spikes, as dense blocks interleaved like the factor: the top rows of block j
  // respond to the separator above it, top_spikes_[(r b + q) lanes + j] to its unknown q (rows
  // r < top_rows_); the bottom rows to the one below, bottom_spikes_ likewise for rows
  // rows_ - bottom_rows_ + r. Zero where a block has no such separator.
  int top_rows_ = 0;
  int bottom_rows_ = 0;
  AlignedDoubles top_spikes_, bottom_spikes_;
  mutable AlignedDoubles side_x_;  ///< 2 b lanes: separator values seen by each block
};

/// Solves (A + sum_k c_k g_k g_k^T) x = r with A factorised once, for the FE step's slack
/// droppers (docs/fe-model.md, "Dynamics"): g_k = e_{i_k} - e_{j_k} (either index -1 when that
/// end is fixed), c_k the change of the dropper's stiffness term. By the Woodbury identity,
///   x = y - Z H^{-1} G^T y,  y = A^{-1} r,  Z = A^{-1} G,  H = diag(1 / c_k) + G^T Z,
/// with the columns of Z local responses (BandedLdlt::solve_local), so a dropper changing state
/// costs a few local solves and a small dense factorisation instead of a new factorisation of
/// A. Results agree with factorising the updated matrix to the local solves' truncation.
class BandedUpdatedSolver {
 public:
  /// Factorise A (both factors: partitioned for full solves, in `groups` groups of lanes, and
  /// one-sided for local ones); returns false if A is not positive definite. Clears the updates.
  bool factor(const BandedMatrix& a, std::string_view variant = {}, int groups = 1);
  bool ok() const { return full_.ok() && local_.ok(); }
  int size() const { return full_.size(); }
  /// Replace the rank-one terms: term k couples `upper[k]` and `lower[k]` (-1: none) with
  /// coefficient `coefficient[k]` (terms with coefficient 0 are skipped). Returns false if the
  /// updated matrix is singular. Allocates only when more terms than before need storage.
  bool set_updates(const std::vector<int>& upper, const std::vector<int>& lower,
                   const std::vector<double>& coefficient);
  /// Reserve storage for up to `terms` terms with `rows` rows of responses in all, so that
  /// set_updates() within those bounds does not allocate.
  void reserve(int terms, long rows);
  /// Rank-one terms in use.
  int updates() const { return static_cast<int>(term_upper_.size()); }
  /// x <- (A + updates)^{-1} x, x of length n. Does not allocate.
  void solve(double* x) const;
  /// x = (A + updates)^{-1} rhs in the partitioned factor's storage order
  /// (BandedPartitionedLdlt::solve_stored, with its `team` and `alongside`; the updates'
  /// correction follows, after `alongside`).
  void solve_stored(const double* rhs, double* x, TaskTeam* team = nullptr,
                    const Alongside* alongside = nullptr) const;
  int storage_size() const { return full_.storage_size(); }
  int storage_index(int i) const { return full_.storage_index(i); }
  /// As BandedLdlt::solve_local, for the updated matrix: writes x into `out` over the returned
  /// [first, last] (zero on entry outside it), `work` scratch of length n, zero on entry/exit.
  void solve_local(const int* rhs_index, const double* rhs_value, int count, double tol,
                   double* out, double* work, int& first, int& last) const;
  /// The base matrix's response to a unit load at `unknown`, A^{-1} e_unknown (no updates),
  /// truncated as BandedLdlt::solve_local: written into `out` over the returned [first, last]
  /// (zero on entry outside it), `work` as there.
  void base_response(int unknown, double tol, double* out, double* work, int& first,
                     int& last) const;
  /// out <- (A + updates)^{-1} A out for an `out` that is a combination of base responses
  /// (base_response()), nonzero only in [first, last], which is widened to what it writes: the
  /// updates' correction that solve_local() applies. With the base responses of a contact
  /// element's unknowns kept, a moving load needs one combination per step instead of one local
  /// solve.
  void correct_local(double* out, int& first, int& last) const;
  /// The partitioned factor (for benchmarks and diagnostics).
  const BandedPartitionedLdlt& full_factor() const { return full_; }

 private:
  // y <- y - Z H^{-1} G^T y over the rows where Z is stored; widens [first, last] if given.
  // `stored`: y in the partitioned factor's storage order.
  void correct(double* y, bool stored, int* first, int* last) const;

  BandedPartitionedLdlt full_;
  BandedLdlt local_;
  double tolerance_ = 1e-14;  ///< relative truncation of the columns of Z
  std::vector<int> term_upper_, term_lower_;
  std::vector<int> term_upper_stored_, term_lower_stored_;
  std::vector<double> term_coefficient_;
  // Z column k: z_values_[z_begin_[k] + i] is row z_first_[k] + i.
  std::vector<int> z_first_, z_begin_;
  std::vector<double> z_values_;
  std::vector<int> z_stored_;  ///< storage index of each entry of z_values_
  std::vector<double> h_;      ///< LU factor of H, row-major, with pivots h_pivot_
  std::vector<int> h_pivot_;
  std::vector<double> column_, scratch_;  ///< n, zero between uses
  mutable std::vector<double> w_;         ///< terms, solve scratch
};

}  // namespace pantosim
