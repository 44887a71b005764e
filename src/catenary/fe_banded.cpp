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
  std::vector<double> d(static_cast<size_t>(n), 0.0);
  std::vector<double> t(static_cast<size_t>(b) + 1, 0.0);  // L(i, k) d_k for the current row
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
      for (int k = k0; k < j; ++k) s -= t[static_cast<size_t>(k - base)] * rowj[k - basej];
      t[static_cast<size_t>(p)] = s;          // L(i, j) d_j
      row[p] = s / d[static_cast<size_t>(j)];  // L(i, j)
    }
    double di = a.diagonal(i);
    for (int p = t0; p < b; ++p) di -= t[static_cast<size_t>(p)] * row[p];
    if (!(di > 0.0) || !std::isfinite(di)) return false;
    d[static_cast<size_t>(i)] = di;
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

}  // namespace pantosim
