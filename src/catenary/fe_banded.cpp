#include "pantosim/catenary/fe_banded.hpp"

#include "../simd/kernels.hpp"
#include "pantosim/task_team.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace pantosim {

BandedMatrix::BandedMatrix(int n, int bandwidth)
    : n_(n),
      b_(bandwidth),
      diag_(static_cast<size_t>(n), 0.0),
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

BandedMatrix BandedMatrix::block(int first, int count) const {
  BandedMatrix out(count, b_);
  const size_t b = static_cast<size_t>(b_);
  const size_t f = static_cast<size_t>(first);
  const size_t c = static_cast<size_t>(count);
  std::copy(diag_.begin() + static_cast<std::ptrdiff_t>(f),
            diag_.begin() + static_cast<std::ptrdiff_t>(f + c), out.diag_.begin());
  std::copy(lower_.begin() + static_cast<std::ptrdiff_t>(f * b),
            lower_.begin() + static_cast<std::ptrdiff_t>((f + c) * b), out.lower_.begin());
  // Row r of the block starts at column first + r - b: its entries left of `first` are outside.
  for (size_t r = 0; r < std::min(b, c); ++r) {
    for (size_t t = 0; t < b - r; ++t) out.lower_[r * b + t] = 0.0;
  }
  return out;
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
    : n_(a.size()),
      b_(a.bandwidth()),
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

StoredBandedProduct::StoredBandedProduct(const BandedMatrix& a, const BandedPartitionedLdlt& layout)
    : size_(layout.storage_size()) {
  if (a.size() != layout.size()) {
    throw std::invalid_argument("StoredBandedProduct: the matrix and the layout differ in size");
  }
  if (!layout.partitioned_) {
    whole_ = BandedRows(a);
    return;
  }
  rows_ = layout.rows_;
  lanes_ = layout.lanes_;
  groups_ = layout.groups_;
  group_kernels_ = layout.group_kernels_;
  const int n = a.size();
  const int b = a.bandwidth();
  // The interior block of natural row i, or -1 in a separator.
  const auto block_of = [&](int i) {
    const int j = i / (layout.rows_ + layout.b_);
    return i - layout.start_[static_cast<size_t>(j)] < layout.rows_ ? j : -1;
  };
  const auto inside = [&](int i, int c) { return block_of(i) >= 0 && block_of(i) == block_of(c); };
  // Distances with an entry in at least 1/8 of the rows go to the kernel (one vector
  // multiply-add per row each), the others to the list.
  std::vector<int> count(static_cast<size_t>(b) + 1, 0);
  for (int i = 0; i < n; ++i) {
    for (int c = std::max(0, i - b); c < i; ++c) {
      if (a(i, c) != 0.0 && inside(i, c)) ++count[static_cast<size_t>(i - c)];
    }
  }
  std::vector<int> slot(static_cast<size_t>(b) + 1, -1);
  for (int dist = 1; dist <= b; ++dist) {
    if (8L * count[static_cast<size_t>(dist)] >= n) {
      slot[static_cast<size_t>(dist)] = static_cast<int>(distance_.size());
      distance_.push_back(dist);
    }
  }
  const size_t uP = static_cast<size_t>(lanes_);
  const size_t nu = distance_.size();
  lower_.assign(static_cast<size_t>(rows_) * nu * uP, 0.0);
  diag_.assign(static_cast<size_t>(rows_) * uP, 0.0);
  for (int i = 0; i < n; ++i) {
    const int bi = block_of(i);
    for (int c = std::max(0, i - b); c <= std::min(n - 1, i + b); ++c) {
      const double v = a(i, c);
      if (v == 0.0) continue;
      const size_t r =
          bi >= 0 ? static_cast<size_t>(i - layout.start_[static_cast<size_t>(bi)]) : 0;
      if (c == i && bi >= 0) {
        diag_[layout.lane_at(r, bi, static_cast<size_t>(rows_))] = v;
        continue;
      }
      if (inside(i, c) && slot[static_cast<size_t>(std::abs(i - c))] >= 0) {
        // The kernel reads the upper entries from the lower ones.
        if (c < i) {
          const size_t u = static_cast<size_t>(slot[static_cast<size_t>(i - c)]);
          lower_[layout.lane_at(r * nu + u, bi, static_cast<size_t>(rows_) * nu)] = v;
        }
        continue;
      }
      rest_row_.push_back(layout.storage_index(i));
      rest_column_.push_back(layout.storage_index(c));
      rest_value_.push_back(v);
    }
  }
}

void StoredBandedProduct::multiply(const double* x, double* y, TaskTeam* team) const {
  if (rows_ == 0) {
    whole_.multiply(x, y);
    return;
  }
  // Each group of lanes by the kernels of its width (groups_ = 2: half the lanes each), on a
  // member of the team of its own when there is one; then the rest on the calling thread.
  const auto* kernels = static_cast<const simd::Kernels*>(group_kernels_);
  const int nu = static_cast<int>(distance_.size());
  const long width = lanes_ / groups_;
  const auto group = [&](int member) {
    if (member >= groups_) return;
    const long g = member;
    const long rows = static_cast<long>(rows_) * width;
    kernels->lane_product(nu, distance_.data(), rows_, lower_.data() + g * rows * nu,
                          diag_.data() + g * rows, x + g * rows, y + g * rows);
  };
  if (TaskTeam::shares(team, groups_)) {
    team->run(group);
  } else {
    for (int g = 0; g < groups_; ++g) group(g);
  }
  std::fill(y + static_cast<long>(rows_) * lanes_, y + size_, 0.0);
  for (size_t k = 0; k < rest_value_.size(); ++k) {
    y[rest_row_[k]] += rest_value_[k] * x[rest_column_[k]];
  }
}

bool BandedLdlt::factor(const BandedMatrix& a, bool definite) {
  n_ = a.size();
  b_ = a.bandwidth();
  const int n = n_;
  const int b = b_;
  ok_ = false;
  negative_ = 0;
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
      t[p] = s;                                        // L(i, j) d_j
      row[p] = s * inv_diag_[static_cast<size_t>(j)];  // L(i, j)
    }
    double di = a.diagonal(i);
    for (int p = t0; p < b; ++p) di -= t[p] * row[p];
    if (definite) {
      if (!(di > 0.0) || !std::isfinite(di)) return false;
    } else {
      // The row's size: its diagonal and lower entries in A (`row` holds the factor's now).
      double scale = std::abs(a.diagonal(i));
      const double* arow = a.lower_entries().data() + static_cast<size_t>(i) * b;
      for (int p = t0; p < b; ++p) scale += std::abs(arow[p]);
      if (!std::isfinite(di) || !(std::abs(di) > 1e-12 * scale)) return false;
      if (di < 0.0) ++negative_;
    }
    d[i] = di;
    inv_diag_[static_cast<size_t>(i)] = 1.0 / di;
  }
  ok_ = true;
  return true;
}

namespace {

// Forward (row dot products) and backward (row axpys) substitution with a compile-time band.
template <int B>
void solve_fixed(int n, const double* lower, const double* inv_diag, double* x) {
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
    case 1:
      solve_fixed<1>(n_, l, d, x);
      break;
    case 2:
      solve_fixed<2>(n_, l, d, x);
      break;
    case 3:
      solve_fixed<3>(n_, l, d, x);
      break;
    case 4:
      solve_fixed<4>(n_, l, d, x);
      break;
    case 5:
      solve_fixed<5>(n_, l, d, x);
      break;
    case 6:
      solve_fixed<6>(n_, l, d, x);
      break;
    case 7:
      solve_fixed<7>(n_, l, d, x);
      break;
    case 8:
      solve_fixed<8>(n_, l, d, x);
      break;
    case 9:
      solve_fixed<9>(n_, l, d, x);
      break;
    case 10:
      solve_fixed<10>(n_, l, d, x);
      break;
    case 11:
      solve_fixed<11>(n_, l, d, x);
      break;
    default:
      solve_generic(n_, b_, l, d, x);
      break;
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

// ---- Partitioned factorisation ------------------------------------------------------------
//
// Rows: interior 0 [start_0, start_0 + count_0), separator 0 (b rows), interior 1, ...,
// separator P-2, interior P-1. With the separators ordered last, A = [A_I E; E^T A_S] with A_I
// block diagonal (the interiors do not touch each other), and
//   y = A_I^{-1} f_I,  (A_S - E^T A_I^{-1} E) x_S = f_S - E^T y,  x_I = y - G x_S,
// G = A_I^{-1} E the spikes: nonzero only in the two interiors next to each separator, and
// (for the FE iteration matrices) decaying fast away from it.

namespace {

constexpr double kSpikeTolerance = 0x1p-60;  // relative to the spike's peak

const simd::Kernels& kernels_named(std::string_view name) {
  const simd::Kernels* all[3];
  const int count = simd::available_kernels(all, 3);
  for (int i = 0; i < count; ++i) {
    if (name == all[i]->name) return *all[i];
  }
  return simd::simd_kernels();
}

}  // namespace

std::string simd_variant() { return simd::simd_kernels().name; }

std::vector<std::string> available_simd_variants() {
  const simd::Kernels* all[3];
  const int count = simd::available_kernels(all, 3);
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) names.emplace_back(all[i]->name);
  return names;
}

bool BandedPartitionedLdlt::factor(const BandedMatrix& a, std::string_view variant, int groups) {
  const simd::Kernels& k = variant.empty() ? simd::simd_kernels() : kernels_named(variant);
  n_ = a.size();
  b_ = a.bandwidth();
  ok_ = false;
  const int n = n_;
  const int b = b_;
  const int P = k.lanes;
  lanes_ = P;
  // Interior blocks of m rows (the last one shorter, padded to m with identity rows).
  const int m = b >= 1 ? (n - (P - 1) * b + P - 1) / P : 0;
  partitioned_ = b >= 1 && P > 1 && m >= 4 * b + P;
  groups_ = partitioned_ && groups == 2 && k.half != nullptr ? 2 : 1;
  group_kernels_ = groups_ == 2 ? k.half : &k;
  if (!partitioned_) {
    ok_ = whole_.factor(a);
    return ok_;
  }
  rows_ = m;
  start_.assign(static_cast<size_t>(P), 0);
  count_.assign(static_cast<size_t>(P), 0);
  separator_.assign(static_cast<size_t>(P - 1), 0);
  for (int j = 0; j < P; ++j) {
    start_[static_cast<size_t>(j)] = j * (m + b);
    count_[static_cast<size_t>(j)] = std::min(m, n - j * (m + b));
    if (j < P - 1) separator_[static_cast<size_t>(j)] = j * (m + b) + m;
  }
  const int ns = (P - 1) * b;  // separator unknowns, s = block * b + q
  const auto sep_row = [&](int s) { return separator_[static_cast<size_t>(s / b)] + s % b; };
  const size_t uP = static_cast<size_t>(P);
  const size_t ub = static_cast<size_t>(b);
  lane_lower_.assign(static_cast<size_t>(m + b) * ub * uP, 0.0);
  lane_inv_diag_.assign(static_cast<size_t>(m) * uP, 0.0);
  stored_x_.assign(static_cast<size_t>(m) * uP + static_cast<size_t>((P - 1) * b), 0.0);
  stored_rhs_.assign(stored_x_.size(), 0.0);
  separator_x_.assign(static_cast<size_t>(ns), 0.0);
  schur_.assign(static_cast<size_t>(ns) * static_cast<size_t>(ns), 0.0);
  // The spikes, kept where they exceed kSpikeTolerance of their peak, then stored as blocks.
  struct Spike {
    int lane, unknown, first;
    bool top;
    std::vector<double> values;
  };
  std::vector<Spike> spikes;
  std::vector<double> spike_work(static_cast<size_t>(m), 0.0);
  std::vector<double> local_work(static_cast<size_t>(m), 0.0);  // zero between local solves
  std::vector<int> spike_index;
  std::vector<double> spike_value;
  int written_first = 0;
  int written_last = -1;  // the range of spike_work the last local solve wrote
  for (int s = 0; s < ns; ++s) {
    for (int r = 0; r < ns; ++r) {
      if (s / b == r / b) schur_[static_cast<size_t>(s) * ns + r] = a(sep_row(s), sep_row(r));
    }
  }
  for (int j = 0; j < P; ++j) {
    const int start = start_[static_cast<size_t>(j)];
    const int count = count_[static_cast<size_t>(j)];
    // The interior's block of A, padded to m rows with the identity.
    block_matrix_ = count == m ? a.block(start, m) : BandedMatrix(m, b);
    if (count < m) {
      const BandedMatrix part = a.block(start, count);
      for (int r = 0; r < m; ++r) {
        if (r >= count) {
          block_matrix_.add(r, r, 1.0);
          continue;
        }
        block_matrix_.add(r, r, part.diagonal(r));
        for (int c = std::max(0, r - b); c < r; ++c) block_matrix_.add(r, c, part(r, c));
      }
    }
    if (!block_factor_.factor(block_matrix_)) return false;
    const size_t lower_units = static_cast<size_t>(m + b) * ub;
    for (int r = 0; r < m; ++r) {
      for (int t = 0; t < b; ++t) {
        lane_lower_[lane_at(static_cast<size_t>(r) * ub + static_cast<size_t>(t), j, lower_units)] =
            block_factor_.lower_[static_cast<size_t>(r) * ub + static_cast<size_t>(t)];
      }
      lane_inv_diag_[lane_at(static_cast<size_t>(r), j, static_cast<size_t>(m))] =
          block_factor_.inv_diag_[static_cast<size_t>(r)];
    }
    // Spikes of the separator unknowns next to this interior: G_s = A_j^{-1} A(I_j, g_s).
    const int s_lo = j > 0 ? (j - 1) * b : 0;
    const int s_hi = j < P - 1 ? (j + 1) * b : ns;  // exclusive
    const auto coupling = [&](int r, int s) {
      const int i = start + r;
      const int g = sep_row(s);
      return std::abs(i - g) <= b ? a(i, g) : 0.0;
    };
    for (int s = s_lo; s < s_hi; ++s) {
      const int g = sep_row(s);
      // The spike decays fast away from its separator: a local solve, truncated at a
      // fraction of kSpikeTolerance of its peak, leaves out only what the cut below drops.
      for (int r = written_first; r <= written_last; ++r) spike_work[static_cast<size_t>(r)] = 0.0;
      spike_index.clear();
      spike_value.clear();
      for (int r = std::max(0, g - b - start); r < std::min(count, g + b + 1 - start); ++r) {
        const double v = coupling(r, s);
        if (v == 0.0) continue;
        spike_index.push_back(r);
        spike_value.push_back(v);
      }
      block_factor_.solve_local(spike_index.data(), spike_value.data(),
                                static_cast<int>(spike_index.size()), kSpikeTolerance / 64.0,
                                spike_work.data(), local_work.data(), written_first, written_last);
      // Schur complement: S(t, s) -= A(I_j, g_t)^T G_s, over the rows where A(I_j, g_t) != 0.
      for (int t = s_lo; t < s_hi; ++t) {
        const int gt = sep_row(t);
        double v = 0.0;
        for (int r = std::max(0, gt - b - start); r < std::min(count, gt + b + 1 - start); ++r) {
          v += coupling(r, t) * spike_work[static_cast<size_t>(r)];
        }
        schur_[static_cast<size_t>(t) * ns + s] -= v;
      }
      double peak = 0.0;
      for (int r = 0; r < count; ++r)
        peak = std::max(peak, std::abs(spike_work[static_cast<size_t>(r)]));
      int first = count;
      int last = -1;
      for (int r = 0; r < count; ++r) {
        if (std::abs(spike_work[static_cast<size_t>(r)]) > kSpikeTolerance * peak) {
          first = std::min(first, r);
          last = r;
        }
      }
      if (last < first) continue;
      // A separator above block j (unknowns of block j - 1) reaches its top rows.
      const bool top = s < j * b;
      Spike spike{j, s, top ? 0 : first, top, {}};
      spike.values.assign(spike_work.begin() + spike.first, spike_work.begin() + last + 1);
      spikes.push_back(std::move(spike));
    }
  }
  top_rows_ = 0;
  bottom_rows_ = 0;
  for (const Spike& k : spikes) {
    const int len = static_cast<int>(k.values.size());
    if (k.top) {
      top_rows_ = std::max(top_rows_, len);
    } else {
      bottom_rows_ = std::max(bottom_rows_, m - k.first);
    }
  }
  top_spikes_.assign(static_cast<size_t>(top_rows_) * ub * uP, 0.0);
  bottom_spikes_.assign(static_cast<size_t>(bottom_rows_) * ub * uP, 0.0);
  side_x_.assign(2 * ub * uP, 0.0);
  for (const Spike& k : spikes) {
    const int q = k.unknown % b;
    for (size_t i = 0; i < k.values.size(); ++i) {
      const int r = k.first + static_cast<int>(i);
      if (k.top) {
        top_spikes_[lane_at(static_cast<size_t>(r) * ub + static_cast<size_t>(q), k.lane,
                            static_cast<size_t>(top_rows_) * ub)] = k.values[i];
      } else {
        const int rr = r - (m - bottom_rows_);
        bottom_spikes_[lane_at(static_cast<size_t>(rr) * ub + static_cast<size_t>(q), k.lane,
                               static_cast<size_t>(bottom_rows_) * ub)] = k.values[i];
      }
    }
  }
  // Cholesky of the Schur complement (lower triangle, row-major; block tridiagonal, so the
  // factor is block bidiagonal and each row starts at the block before its own).
  for (int s = 0; s < ns; ++s) {
    for (int r = std::max(0, (s / b - 1) * b); r <= s; ++r) {
      double v = schur_[static_cast<size_t>(s) * ns + r];
      for (int t = std::max(0, (s / b - 1) * b); t < r; ++t)
        v -= schur_[static_cast<size_t>(s) * ns + t] * schur_[static_cast<size_t>(r) * ns + t];
      if (r == s) {
        if (!(v > 0.0) || !std::isfinite(v)) return false;
        schur_[static_cast<size_t>(s) * ns + s] = std::sqrt(v);
      } else {
        schur_[static_cast<size_t>(s) * ns + r] = v / schur_[static_cast<size_t>(r) * ns + r];
      }
    }
  }
  // The inverse of the Schur complement, by columns: (L L^T)^{-1} e_c. The solve multiplies
  // by it (independent multiply-adds) instead of two triangular solves (each row waits for the
  // one before it).
  schur_inverse_.assign(static_cast<size_t>(ns) * static_cast<size_t>(ns), 0.0);
  std::vector<double> column(static_cast<size_t>(ns), 0.0);
  for (int c = 0; c < ns; ++c) {
    std::fill(column.begin(), column.end(), 0.0);
    column[static_cast<size_t>(c)] = 1.0;
    const double* l = schur_.data();
    for (int s = 0; s < ns; ++s) {
      double v = column[static_cast<size_t>(s)];
      for (int t = std::max(0, (s / b - 1) * b); t < s; ++t)
        v -= l[static_cast<size_t>(s) * ns + t] * column[static_cast<size_t>(t)];
      column[static_cast<size_t>(s)] = v / l[static_cast<size_t>(s) * ns + s];
    }
    for (int s = ns - 1; s >= 0; --s) {
      double v = column[static_cast<size_t>(s)];
      const int end = std::min(ns, (s / b + 2) * b);
      for (int t = s + 1; t < end; ++t)
        v -= l[static_cast<size_t>(t) * ns + s] * column[static_cast<size_t>(t)];
      column[static_cast<size_t>(s)] = v / l[static_cast<size_t>(s) * ns + s];
    }
    std::copy(column.begin(), column.end(),
              schur_inverse_.begin() + static_cast<std::ptrdiff_t>(c) * ns);
  }
  // Couplings of each separator row to the interior rows within the band.
  storage_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) storage_[static_cast<size_t>(i)] = storage_index(i);
  coupling_begin_.assign(1, 0);
  coupling_row_.clear();
  coupling_value_.clear();
  for (int s = 0; s < ns; ++s) {
    const int g = sep_row(s);
    const int block = s / b;
    for (int i = std::max(0, g - b); i <= std::min(n - 1, g + b); ++i) {
      const bool in_separator = i >= separator_[static_cast<size_t>(block)] &&
                                i < separator_[static_cast<size_t>(block)] + b;
      const double v = a(i, g);
      if (in_separator || v == 0.0) continue;
      coupling_row_.push_back(storage_index(i));
      coupling_value_.push_back(v);
    }
    coupling_begin_.push_back(static_cast<int>(coupling_row_.size()));
  }
  ok_ = true;
  return true;
}

int BandedPartitionedLdlt::storage_index(int i) const {
  if (!partitioned_) return i;
  const int block = i / (rows_ + b_);
  const int r = i % (rows_ + b_);
  return r < rows_
             ? static_cast<int>(lane_at(static_cast<size_t>(r), block, static_cast<size_t>(rows_)))
             : rows_ * lanes_ + block * b_ + (r - rows_);
}

void BandedPartitionedLdlt::solve(double* x) const {
  if (!partitioned_) {
    whole_.solve(x);
    return;
  }
  double* f = stored_rhs_.data();
  double* y = stored_x_.data();
  const int* at = storage_.data();
  for (int i = 0; i < n_; ++i) f[at[i]] = x[i];
  solve_stored(f, y);
  for (int i = 0; i < n_; ++i) x[i] = y[at[i]];
}

void BandedPartitionedLdlt::solve_stored(const double* rhs, double* x, TaskTeam* team,
                                         const Alongside* alongside) const {
  const auto call_alongside = [alongside] {
    if (alongside != nullptr && alongside->call != nullptr) alongside->call(alongside->context);
  };
  if (!partitioned_) {
    std::copy(rhs, rhs + n_, x);
    whole_.solve(x);
    call_alongside();
    return;
  }
  const int P = lanes_;
  const int m = rows_;
  const int b = b_;
  const int ns = (P - 1) * b;
  double* sx = separator_x_.data();
  double* xs = x + static_cast<size_t>(m) * P;  // the separators, after the interleaved blocks
  const double* fs = rhs + static_cast<size_t>(m) * P;
  for (int s = 0; s < ns; ++s) sx[s] = fs[s];
  // Three phases: the interiors, each group of lanes by the kernels of its width; the
  // separators from them; each group's spikes. With two groups and a team, each member takes
  // one group's interiors and spikes, so that the spike rows stay in the cache of the thread
  // that solved and will next pass over them, and the calling thread the separators in
  // between (no two write the same cache line: a group's rows fill whole lines when m is even,
  // and otherwise share one line at the boundary).
  const auto* kernels = static_cast<const simd::Kernels*>(group_kernels_);
  const size_t width = static_cast<size_t>(P / groups_);
  const size_t ub = static_cast<size_t>(b);
  const auto interiors = [&](int g) {
    const size_t rows = static_cast<size_t>(group_begin(g));
    kernels->lane_solve(b, m, lane_lower_.data() + (rows + static_cast<size_t>(g * b) * width) * ub,
                        lane_inv_diag_.data() + rows, rhs + rows, x + rows);
  };
  double* above = side_x_.data();
  double* below = above + ub * static_cast<size_t>(P);
  const auto separators = [&] {
    // (A_S - E^T G) x_S = f_S - E^T y, then x_I = y - G x_S.
    for (int s = 0; s < ns; ++s) {
      double v = sx[s];
      for (int c = coupling_begin_[static_cast<size_t>(s)];
           c < coupling_begin_[static_cast<size_t>(s) + 1]; ++c) {
        v -= coupling_value_[static_cast<size_t>(c)] * x[coupling_row_[static_cast<size_t>(c)]];
      }
      sx[s] = v;
    }
    // x_S = S^{-1} r_S, column by column of the inverse (a loop over s that is vectorised).
    for (int s = 0; s < ns; ++s) xs[s] = 0.0;
    const double* inverse = schur_inverse_.data();
    for (int c = 0; c < ns; ++c) {
      const double r = sx[c];
      const double* column = inverse + static_cast<size_t>(c) * ns;
      for (int s = 0; s < ns; ++s) xs[s] += column[s] * r;
    }
    // Block j sees the separator above it (unknowns of block j - 1) at its top and the one
    // below (block j) at its bottom.
    for (int q = 0; q < b; ++q) {
      for (int j = 0; j < P; ++j) {
        above[lane_at(static_cast<size_t>(q), j, ub)] = j > 0 ? xs[(j - 1) * b + q] : 0.0;
        below[lane_at(static_cast<size_t>(q), j, ub)] = j < P - 1 ? xs[j * b + q] : 0.0;
      }
    }
  };
  // x_I -= G x_S, row by row over the lanes of group g.
  const auto spikes = [&](int group) {
    const size_t g = static_cast<size_t>(group);
    const size_t rows = static_cast<size_t>(group_begin(group));
    kernels->spike_correct(b, top_rows_, top_spikes_.data() + g * top_rows_ * ub * width,
                           above + g * ub * width, x + rows);
    kernels->spike_correct(b, bottom_rows_, bottom_spikes_.data() + g * bottom_rows_ * ub * width,
                           below + g * ub * width,
                           x + rows + static_cast<size_t>(m - bottom_rows_) * width);
  };
  if (TaskTeam::shares(team, groups_)) {
    std::atomic<int> solved{0};      // the other members' interiors done
    std::atomic<bool> ready{false};  // the separators known
    const auto task = [&](int member) {
      if (member >= groups_) return;
      interiors(member);
      if (member == 0) {
        call_alongside();
        while (solved.load(std::memory_order_acquire) < groups_ - 1) TaskTeam::relax();
        separators();
        ready.store(true, std::memory_order_release);
      } else {
        solved.fetch_add(1, std::memory_order_release);
        while (!ready.load(std::memory_order_acquire)) TaskTeam::relax();
      }
      spikes(member);
    };
    team->run(task);
  } else {
    for (int g = 0; g < groups_; ++g) interiors(g);
    call_alongside();
    separators();
    for (int g = 0; g < groups_; ++g) spikes(g);
  }
}

// ---- Low-rank updates ------------------------------------------------------------------------

bool BandedUpdatedSolver::factor(const BandedMatrix& a, std::string_view variant, int groups) {
  term_upper_.clear();
  term_lower_.clear();
  term_coefficient_.clear();
  z_first_.clear();
  z_begin_.assign(1, 0);
  z_values_.clear();
  column_.assign(static_cast<size_t>(a.size()), 0.0);
  scratch_.assign(static_cast<size_t>(a.size()), 0.0);
  return full_.factor(a, variant, groups) && local_.factor(a);
}

void BandedUpdatedSolver::reserve(int terms, long rows) {
  const size_t t = static_cast<size_t>(std::max(terms, 0));
  term_upper_.reserve(t);
  term_lower_.reserve(t);
  term_coefficient_.reserve(t);
  z_first_.reserve(t);
  z_begin_.reserve(t + 1);
  z_values_.reserve(static_cast<size_t>(std::max(rows, 0L)));
  z_stored_.reserve(static_cast<size_t>(std::max(rows, 0L)));
  term_upper_stored_.reserve(t);
  term_lower_stored_.reserve(t);
  h_.reserve(t * t);
  h_pivot_.reserve(t);
  w_.reserve(t);
}

bool BandedUpdatedSolver::set_updates(const std::vector<int>& upper, const std::vector<int>& lower,
                                      const std::vector<double>& coefficient) {
  term_upper_.clear();
  term_lower_.clear();
  term_coefficient_.clear();
  for (size_t k = 0; k < coefficient.size(); ++k) {
    if (coefficient[k] == 0.0 || (upper[k] < 0 && lower[k] < 0)) continue;
    term_upper_.push_back(upper[k]);
    term_lower_.push_back(lower[k]);
    term_coefficient_.push_back(coefficient[k]);
  }
  const int r = updates();
  term_upper_stored_.clear();
  term_lower_stored_.clear();
  for (int k = 0; k < r; ++k) {
    const int iu = term_upper_[static_cast<size_t>(k)];
    const int il = term_lower_[static_cast<size_t>(k)];
    term_upper_stored_.push_back(iu >= 0 ? full_.storage_index(iu) : -1);
    term_lower_stored_.push_back(il >= 0 ? full_.storage_index(il) : -1);
  }
  z_first_.clear();
  z_begin_.assign(1, 0);
  z_values_.clear();
  z_stored_.clear();
  for (int k = 0; k < r; ++k) {
    int idx[2];
    double val[2];
    int count = 0;
    if (term_upper_[static_cast<size_t>(k)] >= 0) {
      idx[count] = term_upper_[static_cast<size_t>(k)];
      val[count++] = 1.0;
    }
    if (term_lower_[static_cast<size_t>(k)] >= 0) {
      idx[count] = term_lower_[static_cast<size_t>(k)];
      val[count++] = -1.0;
    }
    int first = 0;
    int last = -1;
    local_.solve_local(idx, val, count, tolerance_, column_.data(), scratch_.data(), first, last);
    z_first_.push_back(first);
    z_values_.insert(z_values_.end(), column_.begin() + first, column_.begin() + last + 1);
    for (int i = first; i <= last; ++i) z_stored_.push_back(full_.storage_index(i));
    z_begin_.push_back(static_cast<int>(z_values_.size()));
    std::fill(column_.begin() + first, column_.begin() + last + 1, 0.0);
  }
  // H = diag(1 / c) + G^T Z, then its LU factorisation with partial pivoting.
  const size_t ur = static_cast<size_t>(r);
  h_.assign(ur * ur, 0.0);
  h_pivot_.assign(ur, 0);
  w_.assign(ur, 0.0);
  const auto z_at = [&](int k, int row) {
    if (row < 0) return 0.0;
    const int i = row - z_first_[static_cast<size_t>(k)];
    const int len = z_begin_[static_cast<size_t>(k) + 1] - z_begin_[static_cast<size_t>(k)];
    return i >= 0 && i < len ? z_values_[static_cast<size_t>(z_begin_[static_cast<size_t>(k)] + i)]
                             : 0.0;
  };
  for (int i = 0; i < r; ++i) {
    for (int k = 0; k < r; ++k) {
      h_[static_cast<size_t>(i) * ur + static_cast<size_t>(k)] =
          z_at(k, term_upper_[static_cast<size_t>(i)]) -
          z_at(k, term_lower_[static_cast<size_t>(i)]);
    }
    h_[static_cast<size_t>(i) * ur + static_cast<size_t>(i)] +=
        1.0 / term_coefficient_[static_cast<size_t>(i)];
  }
  for (int c = 0; c < r; ++c) {
    int piv = c;
    for (int i = c + 1; i < r; ++i) {
      if (std::abs(h_[static_cast<size_t>(i) * ur + c]) >
          std::abs(h_[static_cast<size_t>(piv) * ur + c]))
        piv = i;
    }
    h_pivot_[static_cast<size_t>(c)] = piv;
    if (piv != c) {
      for (int k = 0; k < r; ++k)
        std::swap(h_[static_cast<size_t>(c) * ur + k], h_[static_cast<size_t>(piv) * ur + k]);
    }
    const double p = h_[static_cast<size_t>(c) * ur + c];
    if (!(std::abs(p) > 0.0) || !std::isfinite(p)) return false;
    for (int i = c + 1; i < r; ++i) {
      const double f = h_[static_cast<size_t>(i) * ur + c] / p;
      h_[static_cast<size_t>(i) * ur + c] = f;
      for (int k = c + 1; k < r; ++k)
        h_[static_cast<size_t>(i) * ur + k] -= f * h_[static_cast<size_t>(c) * ur + k];
    }
  }
  return true;
}

void BandedUpdatedSolver::correct(double* y, bool stored, int* first, int* last) const {
  const int r = updates();
  if (r == 0) return;
  const size_t ur = static_cast<size_t>(r);
  double* w = w_.data();
  for (int k = 0; k < r; ++k) {
    const int iu = (stored ? term_upper_stored_ : term_upper_)[static_cast<size_t>(k)];
    const int il = (stored ? term_lower_stored_ : term_lower_)[static_cast<size_t>(k)];
    w[k] = (iu >= 0 ? y[iu] : 0.0) - (il >= 0 ? y[il] : 0.0);
  }
  // w <- H^{-1} w: row swaps in the factorisation's order, then the two triangles.
  for (int c = 0; c < r; ++c) std::swap(w[c], w[h_pivot_[static_cast<size_t>(c)]]);
  for (int i = 0; i < r; ++i) {
    double v = w[i];
    for (int k = 0; k < i; ++k) v -= h_[static_cast<size_t>(i) * ur + k] * w[k];
    w[i] = v;
  }
  for (int i = r - 1; i >= 0; --i) {
    double v = w[i];
    for (int k = i + 1; k < r; ++k) v -= h_[static_cast<size_t>(i) * ur + k] * w[k];
    w[i] = v / h_[static_cast<size_t>(i) * ur + i];
  }
  for (int k = 0; k < r; ++k) {
    const double wk = w[k];
    if (wk == 0.0) continue;
    const int f = z_first_[static_cast<size_t>(k)];
    const double* z = z_values_.data() + z_begin_[static_cast<size_t>(k)];
    const int len = z_begin_[static_cast<size_t>(k) + 1] - z_begin_[static_cast<size_t>(k)];
    if (stored) {
      const int* at = z_stored_.data() + z_begin_[static_cast<size_t>(k)];
      for (int i = 0; i < len; ++i) y[at[i]] -= z[i] * wk;
    } else {
      for (int i = 0; i < len; ++i) y[f + i] -= z[i] * wk;
    }
    if (first != nullptr && len > 0) {
      *first = std::min(*first, f);
      *last = std::max(*last, f + len - 1);
    }
  }
}

void BandedUpdatedSolver::solve(double* x) const {
  full_.solve(x);
  correct(x, false, nullptr, nullptr);
}

void BandedUpdatedSolver::solve_stored(const double* rhs, double* x, TaskTeam* team,
                                       const Alongside* alongside) const {
  full_.solve_stored(rhs, x, team, alongside);
  correct(x, true, nullptr, nullptr);
}

void BandedUpdatedSolver::base_response(int unknown, double tol, double* out, double* work,
                                        int& first, int& last) const {
  const double one = 1.0;
  local_.solve_local(&unknown, &one, 1, tol, out, work, first, last);
}

void BandedUpdatedSolver::correct_local(double* out, int& first, int& last) const {
  if (last < first) return;
  correct(out, false, &first, &last);
}

void BandedUpdatedSolver::solve_local(const int* rhs_index, const double* rhs_value, int count,
                                      double tol, double* out, double* work, int& first,
                                      int& last) const {
  local_.solve_local(rhs_index, rhs_value, count, tol, out, work, first, last);
  correct_local(out, first, last);
}

}  // namespace pantosim
