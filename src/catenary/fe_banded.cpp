#include "pantosim/catenary/fe_banded.hpp"

#include <algorithm>
#include <cmath>

namespace pantosim {

BandedMatrix::BandedMatrix(int n, int bandwidth)
    : n_(n), b_(bandwidth), diag_(static_cast<size_t>(n), 0.0),
      lower_(static_cast<size_t>(n) * static_cast<size_t>(bandwidth), 0.0) {}

double BandedMatrix::operator()(int i, int j) const {
  if (i < j) std::swap(i, j);
  if (i == j) return diag_[static_cast<size_t>(i)];
  if (i - j > b_) return 0.0;
  return lower_[static_cast<size_t>(i) * b_ + static_cast<size_t>(j - i + b_)];
}

void BandedMatrix::add(int i, int j, double value) {
  if (i < j) std::swap(i, j);
  if (i == j) {
    diag_[static_cast<size_t>(i)] += value;
  } else {
    lower_[static_cast<size_t>(i) * b_ + static_cast<size_t>(j - i + b_)] += value;
  }
}

void BandedMatrix::add_scaled(const BandedMatrix& other, double s) {
  for (size_t i = 0; i < diag_.size(); ++i) diag_[i] += s * other.diag_[i];
  for (size_t i = 0; i < lower_.size(); ++i) lower_[i] += s * other.lower_[i];
}

void BandedMatrix::multiply(const double* x, double* y) const {
  const int b = b_;
  for (int i = 0; i < n_; ++i) y[i] = diag_[static_cast<size_t>(i)] * x[i];
  for (int i = 0; i < n_; ++i) {
    const double* row = lower_.data() + static_cast<size_t>(i) * b;
    const int t0 = std::max(0, b - i);
    const int base = i - b;
    double sum = 0.0;
    const double xi = x[i];
    for (int t = t0; t < b; ++t) {
      sum += row[t] * x[base + t];
      y[base + t] += row[t] * xi;
    }
    y[i] += sum;
  }
}

BandedRows::BandedRows(const BandedMatrix& a)
    : n_(a.size()), b_(a.bandwidth()),
      rows_(static_cast<size_t>(a.size()) * static_cast<size_t>(2 * a.bandwidth() + 1), 0.0) {
  const int w = 2 * b_ + 1;
  for (int i = 0; i < n_; ++i) {
    for (int j = std::max(0, i - b_); j <= std::min(n_ - 1, i + b_); ++j) {
      rows_[static_cast<size_t>(i) * w + static_cast<size_t>(j - i + b_)] = a(i, j);
    }
  }
}

void BandedRows::multiply(const double* x, double* y) const {
  const int b = b_;
  const int w = 2 * b + 1;
  const int n = n_;
  // Edges with bounds checks, the interior without.
  const auto edge = [&](int i) {
    const double* row = rows_.data() + static_cast<size_t>(i) * w;
    double s = 0.0;
    for (int j = std::max(0, i - b); j <= std::min(n - 1, i + b); ++j) s += row[j - i + b] * x[j];
    y[i] = s;
  };
  for (int i = 0; i < std::min(b, n); ++i) edge(i);
  for (int i = b; i < n - b; ++i) {
    const double* row = rows_.data() + static_cast<size_t>(i) * w;
    const double* xb = x + (i - b);
    double s = 0.0;
    for (int t = 0; t < w; ++t) s += row[t] * xb[t];
    y[i] = s;
  }
  for (int i = std::max(b, n - b); i < n; ++i) edge(i);
}

bool BandedLdlt::factor(const BandedMatrix& a) {
  n_ = a.size();
  b_ = a.bandwidth();
  const int n = n_;
  const int b = b_;
  ok_ = false;
  inv_diag_.assign(static_cast<size_t>(n), 0.0);
  lower_ = a.lower_entries();
  pivot_.assign(static_cast<size_t>(n), 0.0);
  row_work_.assign(static_cast<size_t>(b) + 1, 0.0);
  double* d = pivot_.data();
  double* t = row_work_.data();  // L(i, k) d_k for the current row
  for (int i = 0; i < n; ++i) {
    double* row = lower_.data() + static_cast<size_t>(i) * b;
    const int base = i - b;  // column of row[0]
    const int t0 = std::max(0, b - i);
    for (int p = t0; p < b; ++p) {
      const int j = base + p;
      // s = A(i, j) - sum_{k < j} L(i, k) d_k L(j, k), over k within both rows' bands.
      double s = row[p];
      const double* rowj = lower_.data() + static_cast<size_t>(j) * b;
      const int basej = j - b;
      const int k0 = std::max(base + t0, basej);
      for (int k = k0; k < j; ++k) s -= t[k - base] * rowj[k - basej];
      t[p] = s;          // L(i, j) d_j
      row[p] = s / d[j];  // L(i, j)
    }
    double di = a.diagonal(i);
    for (int p = t0; p < b; ++p) di -= t[p] * row[p];
    if (!(di > 0.0) || !std::isfinite(di)) return false;
    d[i] = di;
    inv_diag_[static_cast<size_t>(i)] = 1.0 / di;
  }
  ok_ = true;
  return true;
}

namespace {

// Forward (row dot products) and backward (row axpys) substitution with a compile-time band.
template <int B> void solve_fixed(int n, const double* lower, const double* inv_diag, double* x) {
  for (int i = 1; i < std::min(n, B); ++i) {
    const double* row = lower + static_cast<size_t>(i) * B;
    double s = 0.0;
    for (int t = B - i; t < B; ++t) s += row[t] * x[i - B + t];
    x[i] -= s;
  }
  for (int i = B; i < n; ++i) {
    const double* row = lower + static_cast<size_t>(i) * B;
    const double* xb = x + (i - B);
    double s = 0.0;
    for (int t = 0; t < B; ++t) s += row[t] * xb[t];
    x[i] -= s;
  }
  for (int i = 0; i < n; ++i) x[i] *= inv_diag[i];
  for (int i = n - 1; i >= B; --i) {
    const double* row = lower + static_cast<size_t>(i) * B;
    double* xb = x + (i - B);
    const double xi = x[i];
    for (int t = 0; t < B; ++t) xb[t] -= row[t] * xi;
  }
  for (int i = std::min(n, B) - 1; i >= 1; --i) {
    const double* row = lower + static_cast<size_t>(i) * B;
    const double xi = x[i];
    for (int t = B - i; t < B; ++t) x[i - B + t] -= row[t] * xi;
  }
}

void solve_generic(int n, int b, const double* lower, const double* inv_diag, double* x) {
  for (int i = 0; i < n; ++i) {
    const double* row = lower + static_cast<size_t>(i) * b;
    double s = 0.0;
    for (int t = std::max(0, b - i); t < b; ++t) s += row[t] * x[i - b + t];
    x[i] -= s;
  }
  for (int i = 0; i < n; ++i) x[i] *= inv_diag[i];
  for (int i = n - 1; i >= 0; --i) {
    const double* row = lower + static_cast<size_t>(i) * b;
    const double xi = x[i];
    for (int t = std::max(0, b - i); t < b; ++t) x[i - b + t] -= row[t] * xi;
  }
}

}  // namespace

void BandedLdlt::solve(double* x) const {
  const double* l = lower_.data();
  const double* d = inv_diag_.data();
  switch (b_) {
    case 1: solve_fixed<1>(n_, l, d, x); break;
    case 2: solve_fixed<2>(n_, l, d, x); break;
    case 3: solve_fixed<3>(n_, l, d, x); break;
    case 4: solve_fixed<4>(n_, l, d, x); break;
    case 5: solve_fixed<5>(n_, l, d, x); break;
    case 6: solve_fixed<6>(n_, l, d, x); break;
    case 7: solve_fixed<7>(n_, l, d, x); break;
    case 8: solve_fixed<8>(n_, l, d, x); break;
    case 9: solve_fixed<9>(n_, l, d, x); break;
    case 10: solve_fixed<10>(n_, l, d, x); break;
    case 11: solve_fixed<11>(n_, l, d, x); break;
    default: solve_generic(n_, b_, l, d, x); break;
  }
}

void BandedLdlt::solve_local(const int* rhs_index, const double* rhs_value, int count, double tol,
                             double* out, double* work, int& first, int& last) const {
  const int n = n_;
  const int b = b_;
  int lo = n;
  int hi = -1;
  for (int k = 0; k < count; ++k) {
    work[rhs_index[k]] += rhs_value[k];
    lo = std::min(lo, rhs_index[k]);
    hi = std::max(hi, rhs_index[k]);
  }
  if (hi < 0) {
    first = 0;
    last = -1;
    return;
  }
  // Forward: y = L^{-1} r, zero before `lo`; stop once a whole band of y is negligible.
  double peak = 0.0;
  int quiet = 0;
  int end = hi;
  for (int i = lo; i < n; ++i) {
    const double* row = lower_.data() + static_cast<size_t>(i) * b;
    double s = work[i];
    for (int t = std::max({0, b - i, lo - (i - b)}); t < b; ++t) s -= row[t] * work[i - b + t];
    work[i] = s;
    const double mag = std::abs(s);
    peak = std::max(peak, mag);
    end = i;
    if (i > hi) {
      quiet = mag <= tol * peak ? quiet + 1 : 0;
      if (quiet >= b) break;
    }
  }
  for (int i = lo; i <= end; ++i) work[i] *= inv_diag_[static_cast<size_t>(i)];
  // Backward: x = L^{-T} z, axpy form; below `lo` z is zero, stop once a band is negligible.
  peak = 0.0;
  quiet = 0;
  int begin = lo;
  for (int i = end; i >= 0; --i) {
    const double xi = work[i];
    out[i] = xi;
    work[i] = 0.0;
    const double mag = std::abs(xi);
    peak = std::max(peak, mag);
    begin = i;
    if (i < lo) {
      quiet = mag <= tol * peak ? quiet + 1 : 0;
      if (quiet >= b) break;
    }
    const double* row = lower_.data() + static_cast<size_t>(i) * b;
    for (int t = std::max(0, b - i); t < b; ++t) work[i - b + t] -= row[t] * xi;
  }
  // Clear what the truncated backward pass left in `work` below `begin`.
  for (int i = std::max(0, begin - b); i < begin; ++i) work[i] = 0.0;
  first = begin;
  last = end;
}

// ---- Two-sided factorisation --------------------------------------------------------------

namespace {

constexpr int kMaxTwoSidedBand = 16;

// x <- A^{-1} x with the two-sided factor: `lt`, `dt` rows [0, k + b) of the top factor,
// `lb`, `db` rows [0, n - k) of the bottom factor (local row l is global row n - 1 - l),
// `mid` the b x b lower Cholesky factor of the middle Schur complement. B > 0 fixes b at
// compile time. Forward (dot products) and backward (axpys) recurrences of both halves run
// interleaved; in the forward rows the term in x_{i-1} is added last and alone, so the chain
// from one row to the next is one multiply and one subtraction.
template <int B>
void two_sided_solve(int n, int b_runtime, int k, const double* lt, const double* dt, const double* lb,
                     const double* db, const double* mid, double* x) {
  const int b = B > 0 ? B : b_runtime;
  const int m = n - k - b;  // rows of the bottom half
  double* xr = x + (n - 1);  // bottom local row l is xr[-l]
  // Forward, first rows (partial bands).
  for (int i = 1; i < b; ++i) {
    const double* rt = lt + static_cast<size_t>(i) * b;
    const double* rb = lb + static_cast<size_t>(i) * b;
    double st = 0.0;
    double sb = 0.0;
    for (int t = b - i; t < b; ++t) {
      st += rt[t] * x[i - b + t];
      sb += rb[t] * xr[-(i - b + t)];
    }
    x[i] -= st;
    xr[-i] -= sb;
  }
  const int common = std::min(k, m);
  for (int i = b; i < common; ++i) {
    const double* rt = lt + static_cast<size_t>(i) * b;
    const double* rb = lb + static_cast<size_t>(i) * b;
    const double* xt = x + (i - b);
    const double* xb = xr - (i - b);
    double st = 0.0;
    double sb = 0.0;
    for (int t = 0; t < b - 1; ++t) {
      st += rt[t] * xt[t];
      sb += rb[t] * xb[-t];
    }
    x[i] = (x[i] - st) - rt[b - 1] * x[i - 1];
    xr[-i] = (xr[-i] - sb) - rb[b - 1] * xr[-(i - 1)];
  }
  for (int i = std::max(b, common); i < k; ++i) {
    const double* rt = lt + static_cast<size_t>(i) * b;
    double st = 0.0;
    for (int t = 0; t < b - 1; ++t) st += rt[t] * x[i - b + t];
    x[i] = (x[i] - st) - rt[b - 1] * x[i - 1];
  }
  for (int i = std::max(b, common); i < m; ++i) {
    const double* rb = lb + static_cast<size_t>(i) * b;
    double sb = 0.0;
    for (int t = 0; t < b - 1; ++t) sb += rb[t] * xr[-(i - b + t)];
    xr[-i] = (xr[-i] - sb) - rb[b - 1] * xr[-(i - 1)];
  }
  // Middle: y_s = r_s - sum_top L x - sum_bottom L x, then the dense Cholesky solve.
  double y[kMaxTwoSidedBand];
  const int nb = n - k;  // rows of the bottom factor
  for (int s = 0; s < b; ++s) {
    const int i = k + s;
    const double* rt = lt + static_cast<size_t>(i) * b;
    double v = x[i];
    for (int j = i - b; j < k; ++j) v -= rt[j - i + b] * x[j];
    const int l = nb - 1 - s;
    const double* rb = lb + static_cast<size_t>(l) * b;
    for (int j = l - b; j < m; ++j) v -= rb[j - l + b] * xr[-j];
    y[s] = v;
  }
  for (int s = 0; s < b; ++s) {
    double v = y[s];
    for (int t = 0; t < s; ++t) v -= mid[s * b + t] * y[t];
    y[s] = v / mid[s * b + s];
  }
  for (int s = b - 1; s >= 0; --s) {
    double v = y[s];
    for (int t = s + 1; t < b; ++t) v -= mid[t * b + s] * y[t];
    y[s] = v / mid[s * b + s];
    x[k + s] = y[s];
  }
  // Backward: scale by D^{-1}, remove the middle's coupling, then the two axpy recurrences.
  for (int i = 0; i < k; ++i) x[i] *= dt[i];
  for (int l = 0; l < m; ++l) xr[-l] *= db[l];
  for (int s = 0; s < b; ++s) {
    const int i = k + s;
    const double* rt = lt + static_cast<size_t>(i) * b;
    const double xs = y[s];
    for (int j = i - b; j < k; ++j) x[j] -= rt[j - i + b] * xs;
    const int l = nb - 1 - s;
    const double* rb = lb + static_cast<size_t>(l) * b;
    for (int j = l - b; j < m; ++j) xr[-j] -= rb[j - l + b] * xs;
  }
  const auto top_row = [&](int i) {
    const double* rt = lt + static_cast<size_t>(i) * b;
    double* xt = x + (i - b);
    const double xi = x[i];
    for (int t = std::max(0, b - i); t < b; ++t) xt[t] -= rt[t] * xi;
  };
  const auto bottom_row = [&](int l) {
    const double* rb = lb + static_cast<size_t>(l) * b;
    double* xb = xr - (l - b);
    const double xl = xr[-l];
    for (int t = std::max(0, b - l); t < b; ++t) xb[-t] -= rb[t] * xl;
  };
  int i = k - 1;
  int l = m - 1;
  for (; i > l; --i) top_row(i);
  for (; l > i; --l) bottom_row(l);
  for (; i >= b; --i, --l) {
    const double* rt = lt + static_cast<size_t>(i) * b;
    const double* rb = lb + static_cast<size_t>(i) * b;
    double* xt = x + (i - b);
    double* xb = xr - (i - b);
    const double xi = x[i];
    const double xl = xr[-i];
    for (int t = 0; t < b; ++t) {
      xt[t] -= rt[t] * xi;
      xb[-t] -= rb[t] * xl;
    }
  }
  for (; i >= 1; --i) {
    top_row(i);
    bottom_row(i);
  }
}

}  // namespace

bool BandedTwoSidedLdlt::factor(const BandedMatrix& a) {
  n_ = a.size();
  b_ = a.bandwidth();
  const int n = n_;
  const int b = b_;
  ok_ = false;
  two_sided_ = b >= 1 && b <= kMaxTwoSidedBand && n >= 8 * b + 8;
  if (!two_sided_) {
    ok_ = top_.factor(a);
    return ok_;
  }
  const int k = (n - b) / 2;
  split_ = k;
  const int nt = k + b;
  const int nb = n - k;
  const int m = nb - b;
  const size_t ub = static_cast<size_t>(b);
  // The top rows as they are; the bottom rows reversed (A_rev(l, l - b + p) = A(g, g + b - p)
  // with g = n - 1 - l, stored in row g + b - p at position p).
  if (top_matrix_.size() != nt || top_matrix_.bandwidth() != b) top_matrix_ = BandedMatrix(nt, b);
  if (bottom_matrix_.size() != nb || bottom_matrix_.bandwidth() != b) bottom_matrix_ = BandedMatrix(nb, b);
  std::copy(a.diag_.begin(), a.diag_.begin() + nt, top_matrix_.diag_.begin());
  std::copy(a.lower_.begin(), a.lower_.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(nt) * ub),
            top_matrix_.lower_.begin());
  for (int l = 0; l < nb; ++l) {
    const int g = n - 1 - l;
    bottom_matrix_.diag_[static_cast<size_t>(l)] = a.diag_[static_cast<size_t>(g)];
    double* row = bottom_matrix_.lower_.data() + static_cast<size_t>(l) * ub;
    for (int p = 0; p < b; ++p) {
      row[p] = p >= b - l ? a.lower_[static_cast<size_t>(g + b - p) * ub + static_cast<size_t>(p)] : 0.0;
    }
  }
  if (!top_.factor(top_matrix_) || !bottom_.factor(bottom_matrix_)) return false;
  // Middle Schur complement A_SS - L_ST D_T L_ST^T - L_SB D_B L_SB^T, then its Cholesky.
  middle_.assign(ub * ub, 0.0);
  for (int s = 0; s < b; ++s) {
    for (int r = 0; r <= s; ++r) {
      double v = a(k + s, k + r);
      const int is = k + s;
      const int ir = k + r;
      for (int j = is - b; j < k; ++j) {
        if (j < ir - b) continue;
        v -= top_.lower_[static_cast<size_t>(is) * ub + static_cast<size_t>(j - is + b)] * top_.pivot_[static_cast<size_t>(j)] *
             top_.lower_[static_cast<size_t>(ir) * ub + static_cast<size_t>(j - ir + b)];
      }
      const int ls = nb - 1 - s;
      const int lr = nb - 1 - r;
      for (int j = std::max(ls, lr) - b; j < m; ++j) {
        v -= bottom_.lower_[static_cast<size_t>(ls) * ub + static_cast<size_t>(j - ls + b)] *
             bottom_.pivot_[static_cast<size_t>(j)] *
             bottom_.lower_[static_cast<size_t>(lr) * ub + static_cast<size_t>(j - lr + b)];
      }
      middle_[static_cast<size_t>(s) * ub + static_cast<size_t>(r)] = v;
    }
  }
  for (int s = 0; s < b; ++s) {
    for (int r = 0; r <= s; ++r) {
      double v = middle_[static_cast<size_t>(s) * ub + static_cast<size_t>(r)];
      for (int t = 0; t < r; ++t) v -= middle_[static_cast<size_t>(s) * ub + static_cast<size_t>(t)] * middle_[static_cast<size_t>(r) * ub + static_cast<size_t>(t)];
      if (r == s) {
        if (!(v > 0.0) || !std::isfinite(v)) return false;
        middle_[static_cast<size_t>(s) * ub + static_cast<size_t>(s)] = std::sqrt(v);
      } else {
        middle_[static_cast<size_t>(s) * ub + static_cast<size_t>(r)] = v / middle_[static_cast<size_t>(r) * ub + static_cast<size_t>(r)];
      }
    }
  }
  ok_ = true;
  return true;
}

void BandedTwoSidedLdlt::solve(double* x) const {
  if (!two_sided_) {
    top_.solve(x);
    return;
  }
  const double* lt = top_.lower_.data();
  const double* dt = top_.inv_diag_.data();
  const double* lb = bottom_.lower_.data();
  const double* db = bottom_.inv_diag_.data();
  const double* mid = middle_.data();
  const int k = split_;
  switch (b_) {
    case 4: two_sided_solve<4>(n_, b_, k, lt, dt, lb, db, mid, x); break;
    case 5: two_sided_solve<5>(n_, b_, k, lt, dt, lb, db, mid, x); break;
    case 6: two_sided_solve<6>(n_, b_, k, lt, dt, lb, db, mid, x); break;
    case 7: two_sided_solve<7>(n_, b_, k, lt, dt, lb, db, mid, x); break;
    case 9: two_sided_solve<9>(n_, b_, k, lt, dt, lb, db, mid, x); break;
    case 11: two_sided_solve<11>(n_, b_, k, lt, dt, lb, db, mid, x); break;
    default: two_sided_solve<0>(n_, b_, k, lt, dt, lb, db, mid, x); break;
  }
}

}  // namespace pantosim
