// Body of the SIMD kernels (see kernels.hpp). Included by kernels_<isa>.cpp with
// PANTOSIM_SIMD_NAMESPACE, PANTOSIM_SIMD_NAME, PANTOSIM_SIMD_LANES and PANTOSIM_SIMD_HALF (the
// half-lane variant's Kernels address, or nullptr) defined, twice: the half variant first. The
// lane kernels are written with vector types, the rest left to the compiler's vectoriser, for
// the instruction set of that file. No header included.

namespace pantosim::simd::PANTOSIM_SIMD_NAMESPACE {
namespace {

constexpr int kLanes = PANTOSIM_SIMD_LANES;

// The lane kernels (solve, spikes, products) work on a lane row as kRowVectors vectors of
// kLaneWidth doubles, the widest this instruction set has up to kLanes (GCC/Clang vector
// extension): each `s - l x` and `s + l x` of vectors is then one fused multiply-add wherever
// the instruction set has them, whatever the lane count. Left to the loop vectoriser, GCC
// fused some terms in one lane width and not in another (the AVX-512 variant of four lanes at
// bandwidths 8 and above, the AVX2 one at bandwidth 2, seen on Zen 5), and the variants with
// half the lanes must agree bit for bit with the full ones (docs/fe-model.md, "Threads").
#if defined(__AVX512F__)
constexpr int kNativeWidth = 8;
#elif defined(__AVX__)
constexpr int kNativeWidth = 4;
#else
constexpr int kNativeWidth = 2;
#endif
constexpr int kLaneWidth = kLanes < kNativeWidth ? kLanes : kNativeWidth;
constexpr int kRowVectors = kLanes / kLaneWidth;
using LaneVec = double __attribute__((vector_size(kLaneWidth * sizeof(double))));

// Unaligned loads and stores of one LaneVec (by memcpy: defined for any address, one
// instruction).
inline LaneVec load_lanes(const double* p) {
  LaneVec v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void store_lanes(double* p, LaneVec v) { __builtin_memcpy(p, &v, sizeof v); }

// Forward substitution with a register window of the last B solved rows (in the row r
// recurrence the term in row r - 1 is subtracted last, alone, so the dependency chain from one
// row to the next is one multiply-add), scaling by 1/D, then backward substitution in
// dot-product form: x_r = z_r - sum_{t=1..B} L(r + t, r) x_{r+t}, with L(r + t, r) at entry
// B - t of row r + t. Right-hand side `rhs` and solution `x` (distinct) in the lane layout.
template <int B>
void solve_fixed(int rows, const double* __restrict lower, const double* __restrict inv_diag,
                 const double* __restrict rhs, double* __restrict x) {
  constexpr int P = kLanes;
  constexpr int V = kRowVectors;
  constexpr int W = kLaneWidth;
  LaneVec w[B][V];
  for (int t = 0; t < B; ++t) {
    for (int k = 0; k < V; ++k) w[t][k] = LaneVec{};
  }
  for (int r = 0; r < rows; ++r) {
    const double* l = lower + static_cast<long>(r) * B * P;
    double* xr = x + static_cast<long>(r) * P;
    const double* fr = rhs + static_cast<long>(r) * P;
    const double* dr = inv_diag + static_cast<long>(r) * P;
    LaneVec s[V];
    for (int k = 0; k < V; ++k) s[k] = load_lanes(fr + k * W);
    for (int t = 0; t < B - 1; ++t) {
      for (int k = 0; k < V; ++k) s[k] -= load_lanes(l + t * P + k * W) * w[t][k];
    }
    for (int k = 0; k < V; ++k) s[k] -= load_lanes(l + (B - 1) * P + k * W) * w[B - 1][k];
    for (int t = 0; t < B - 1; ++t) {
      for (int k = 0; k < V; ++k) w[t][k] = w[t + 1][k];
    }
    for (int k = 0; k < V; ++k) {
      w[B - 1][k] = s[k];
      store_lanes(xr + k * W, s[k] * load_lanes(dr + k * W));
    }
  }
  // Backward: w[t] = x_{r+1+t}; rows >= `rows` are zero (and so are their L entries).
  for (int t = 0; t < B; ++t) {
    for (int k = 0; k < V; ++k) w[t][k] = LaneVec{};
  }
  for (int r = rows - 1; r >= 0; --r) {
    double* xr = x + static_cast<long>(r) * P;
    LaneVec s[V];
    for (int k = 0; k < V; ++k) s[k] = load_lanes(xr + k * W);
    for (int t = B; t >= 2; --t) {
      const double* l = lower + (static_cast<long>(r + t) * B + (B - t)) * P;
      for (int k = 0; k < V; ++k) s[k] -= load_lanes(l + k * W) * w[t - 1][k];
    }
    const double* l1 = lower + (static_cast<long>(r + 1) * B + (B - 1)) * P;
    for (int k = 0; k < V; ++k) s[k] -= load_lanes(l1 + k * W) * w[0][k];
    for (int t = B - 1; t >= 1; --t) {
      for (int k = 0; k < V; ++k) w[t][k] = w[t - 1][k];
    }
    for (int k = 0; k < V; ++k) {
      w[0][k] = s[k];
      store_lanes(xr + k * W, s[k]);
    }
  }
}

// Any bandwidth (slower: the window is not in registers).
void solve_generic(int b, int rows, const double* __restrict lower,
                   const double* __restrict inv_diag, const double* __restrict rhs,
                   double* __restrict x) {
  constexpr int P = kLanes;
  constexpr int V = kRowVectors;
  constexpr int W = kLaneWidth;
  for (long i = 0; i < static_cast<long>(rows) * P; ++i) x[i] = rhs[i];
  for (int r = 0; r < rows; ++r) {
    const double* l = lower + static_cast<long>(r) * b * P;
    double* xr = x + static_cast<long>(r) * P;
    LaneVec s[V];
    for (int k = 0; k < V; ++k) s[k] = load_lanes(xr + k * W);
    for (int t = 0; t < b; ++t) {
      const int c = r - b + t;
      if (c < 0) continue;
      const double* xc = x + static_cast<long>(c) * P;
      for (int k = 0; k < V; ++k) s[k] -= load_lanes(l + t * P + k * W) * load_lanes(xc + k * W);
    }
    for (int k = 0; k < V; ++k) store_lanes(xr + k * W, s[k]);
  }
  for (int r = 0; r < rows; ++r) {
    double* xr = x + static_cast<long>(r) * P;
    const double* dr = inv_diag + static_cast<long>(r) * P;
    for (int k = 0; k < V; ++k)
      store_lanes(xr + k * W, load_lanes(xr + k * W) * load_lanes(dr + k * W));
  }
  for (int r = rows - 1; r >= 0; --r) {
    double* xr = x + static_cast<long>(r) * P;
    LaneVec s[V];
    for (int k = 0; k < V; ++k) s[k] = load_lanes(xr + k * W);
    for (int t = 1; t <= b && r + t < rows; ++t) {
      const double* l = lower + (static_cast<long>(r + t) * b + (b - t)) * P;
      const double* xc = x + static_cast<long>(r + t) * P;
      for (int k = 0; k < V; ++k) s[k] -= load_lanes(l + k * W) * load_lanes(xc + k * W);
    }
    for (int k = 0; k < V; ++k) store_lanes(xr + k * W, s[k]);
  }
}

// f(Constant<v>{}) for 1 <= v <= Max, else f(Constant<0>{}): a bandwidth or a count known only
// at run time, given to a kernel as a constant (its loops over it then unrolled).
template <int N>
struct Constant {
  static constexpr int value = N;
};
template <int Max, class F>
inline void with_constant(int v, const F& f) {
  if constexpr (Max == 0) {
    f(Constant<0>{});
  } else if (v == Max) {
    f(Constant<Max>{});
  } else {
    with_constant<Max - 1>(v, f);
  }
}

// The register window's kernel up to bandwidth 9, the generic one beyond.
void lane_solve(int b, int rows, const double* lower, const double* inv_diag, const double* rhs,
                double* x) {
  with_constant<9>(b, [&](auto c) {
    if constexpr (decltype(c)::value > 0) {
      solve_fixed<decltype(c)::value>(rows, lower, inv_diag, rhs, x);
    } else {
      solve_generic(b, rows, lower, inv_diag, rhs, x);
    }
  });
}

// B > 0: the bandwidth as a constant (the loop over q unrolled).
template <int B>
void spike_rows(int b, int rows, const double* __restrict g, const double* __restrict side,
                double* __restrict x) {
  constexpr int P = kLanes;
  constexpr int V = kRowVectors;
  constexpr int W = kLaneWidth;
  if constexpr (B > 0) b = B;
  for (int r = 0; r < rows; ++r) {
    double* xr = x + static_cast<long>(r) * P;
    const double* gr = g + static_cast<long>(r) * b * P;
    LaneVec s[V];
    for (int k = 0; k < V; ++k) s[k] = load_lanes(xr + k * W);
    for (int q = 0; q < b; ++q) {
      for (int k = 0; k < V; ++k)
        s[k] -= load_lanes(gr + q * P + k * W) * load_lanes(side + q * P + k * W);
    }
    for (int k = 0; k < V; ++k) store_lanes(xr + k * W, s[k]);
  }
}

void spike_correct(int b, int rows, const double* g, const double* side, double* x) {
  with_constant<9>(b, [&](auto c) { spike_rows<decltype(c)::value>(b, rows, g, side, x); });
}

// Row r of y = A x for `lanes` symmetric band matrices in the compact lane layout of
// Kernels::lane_product: the diagonal, the lower entries A(r, r - d_u), then the upper ones
// A(r, r + d_u) = A(r + d_u, r), which are entry u of row r + d_u. NU > 0: the number of
// distances as a constant; kChecked: r may be within d_u rows of either end.
template <int NU, bool kChecked>
inline void product_row(int nu, const int* __restrict dist, int rows, int r,
                        const double* __restrict lower, const double* __restrict diag,
                        const double* __restrict x, double* __restrict y) {
  constexpr int P = kLanes;
  constexpr int V = kRowVectors;
  constexpr int W = kLaneWidth;
  if constexpr (NU > 0) nu = NU;
  const long rp = static_cast<long>(r) * P;
  // The sum starts from 0, not from the diagonal's product, so that each term is one
  // multiply-add into it (the diagonal's too, as the versions before this one had it).
  LaneVec s[V];
  for (int k = 0; k < V; ++k)
    s[k] = LaneVec{} + load_lanes(diag + rp + k * W) * load_lanes(x + rp + k * W);
  for (int u = 0; u < nu; ++u) {
    const int c = r - dist[u];
    if (kChecked && c < 0) continue;
    const double* l = lower + (static_cast<long>(r) * nu + u) * P;
    const double* xc = x + static_cast<long>(c) * P;
    for (int k = 0; k < V; ++k) s[k] += load_lanes(l + k * W) * load_lanes(xc + k * W);
  }
  for (int u = 0; u < nu; ++u) {
    const int c = r + dist[u];
    if (kChecked && c >= rows) continue;
    const double* l = lower + (static_cast<long>(c) * nu + u) * P;
    const double* xc = x + static_cast<long>(c) * P;
    for (int k = 0; k < V; ++k) s[k] += load_lanes(l + k * W) * load_lanes(xc + k * W);
  }
  for (int k = 0; k < V; ++k) store_lanes(y + rp + k * W, s[k]);
}

template <int NU>
void product_rows(int nu, const int* dist, int reach, int rows, const double* lower,
                  const double* diag, const double* x, double* y) {
  const int edge = reach < rows ? reach : rows;
  for (int r = 0; r < edge; ++r) product_row<NU, true>(nu, dist, rows, r, lower, diag, x, y);
  for (int r = edge; r < rows - reach; ++r)
    product_row<NU, false>(nu, dist, rows, r, lower, diag, x, y);
  for (int r = edge > rows - reach ? edge : rows - reach; r < rows; ++r)
    product_row<NU, true>(nu, dist, rows, r, lower, diag, x, y);
}

void lane_product(int nu, const int* dist, int rows, const double* lower, const double* diag,
                  const double* x, double* y) {
  int reach = 0;
  for (int u = 0; u < nu; ++u) reach = dist[u] > reach ? dist[u] : reach;
  with_constant<6>(nu, [&](auto c) {
    product_rows<decltype(c)::value>(nu, dist, reach, rows, lower, diag, x, y);
  });
}

// The loops take every vector as a __restrict parameter, so that the compiler knows the
// stores alias neither each other nor the constants, and vectorises them. Both advance the
// linear internal force at the predictors, w = K0 (up + bR vp) + aR M vp, and K0 vp by the
// Newmark recursion: up1 - up0 = dt vp0 + c_up a1 and vp1 - vp0 = c_vp a1, so
// w1 = w0 + dt K0 vp0 + (c_up + bR c_vp) K0 a1 + aR c_vp M a1 and K0 vp1 = K0 vp0 + c_vp K0 a1,
// with K0 a1 = (S0 a1 - cm1 M a1) / ck from the solved equation: no product with K0 per step.

// 0 x is 0 for finite x and NaN for an infinite or NaN one: the returned sum of 0 u + 0 v is
// finite if and only if every u and v is (kLanes partial sums keep it a vector loop).
template <bool kLumped>
double correct_loop(int n, const StepPass& c, const double* __restrict a0,
                    const double* __restrict up, const double* __restrict vp,
                    const double* __restrict s0a, const double* __restrict ma, double* __restrict u,
                    double* __restrict v, double* __restrict w, double* __restrict kv) {
  constexpr int P = kLanes;
  double finite[P];
  for (int j = 0; j < P; ++j) finite[j] = 0.0;
  const auto at = [&](int k) {
    const double a1 = a0[k];
    const double ma1 = kLumped ? ma[k] * a1 : ma[k];
    const double ka = (s0a[k] - c.cm1 * ma1) * c.inv_ck;
    const double uk = up[k] + c.bu * a1;
    const double vk = vp[k] + c.gv * a1;
    u[k] = uk;
    v[k] = vk;
    w[k] += c.dt * kv[k] + c.cw * ka + c.cmw * ma1;
    kv[k] += c.c_vp * ka;
    return 0.0 * uk + 0.0 * vk;
  };
  int i = 0;
  for (; i + P <= n; i += P) {
    for (int j = 0; j < P; ++j) finite[j] += at(i + j);
  }
  for (; i < n; ++i) finite[0] += at(i);
  double sum = 0.0;
  for (int j = 0; j < P; ++j) sum += finite[j];
  return sum;
}

// correct_loop, then at once the next step's predictors on the new state (one pass over memory
// instead of two), and base = alpha r1 - (1+alpha) w1 with r1 the linear internal force at the
// end of the step: w1 less its change from u1, v1 to up1 = u1 + dt v1 + cu a1 and
// vp1 = v1 + cvel a1, i.e. r1 = w1 - dt K0 v1 - (cu + bR cvel) K0 a1 - aR cvel M a1 with
// K0 v1 = K0 vp0 + gv K0 a1 (no vector of internal forces to read and write). The caller adds
// alpha times the sparse internal forces. The new predictors come straight from the old ones,
// up1 = up0 + dt vp0 + c_up a1 and vp1 = vp0 + c_vp a1 (u1 = up0 + bu a1 and v1 = vp0 + gv a1
// in up1 = u1 + dt v1 + cu a1 and vp1 = v1 + cvel a1), with fewer operations than through u1
// and v1. The returned sum of the up1 is finite if and only if every u1 and v1 is: each is
// finite exactly when up0, vp0 and a1 are, and so is up1 (short of an overflow).
template <bool kLumped>
inline double correct_predict_at(int k, const StepPass& c, const double* __restrict a0,
                                 double* __restrict up, double* __restrict vp,
                                 double* __restrict base, const double* __restrict m,
                                 double* __restrict w, double* __restrict kv) {
  const double a1 = a0[k];
  const double ma1 = kLumped ? m[k] * a1 : m[k];
  const double ka = (base[k] - c.cm1 * ma1) * c.inv_ck;
  const double kvk = kv[k];
  const double wk = w[k] + c.dt * kvk + c.cw * ka + c.cmw * ma1;
  w[k] = wk;
  kv[k] = kvk + c.c_vp * ka;
  const double vp0 = vp[k];
  const double upk = up[k] + c.dt * vp0 + c.c_up * a1;
  up[k] = upk;
  vp[k] = vp0 + c.c_vp * a1;
  base[k] = -wk - c.al * (c.dt * kvk + c.cr * ka + c.cmr * ma1);
  return upk;
}

template <bool kLumped>
double correct_predict_loop(int n, const StepPass& constants, const double* __restrict a0,
                            double* __restrict up, double* __restrict vp, double* __restrict base,
                            const double* __restrict m, double* __restrict w,
                            double* __restrict kv) {
  constexpr int P = kLanes;
  const StepPass c = constants;  // a local copy, which no store of the loop can alias
  double finite[P];
  for (int j = 0; j < P; ++j) finite[j] = 0.0;
  // Blocks of P with the partial sums indexed by the inner loop, as in correct_loop, so that
  // the loop is vectorised; then the remainder.
  int i = 0;
  for (; i + P <= n; i += P) {
    for (int j = 0; j < P; ++j)
      finite[j] += correct_predict_at<kLumped>(i + j, c, a0, up, vp, base, m, w, kv);
  }
  for (; i < n; ++i) finite[0] += correct_predict_at<kLumped>(i, c, a0, up, vp, base, m, w, kv);
  double sum = 0.0;
  for (int j = 0; j < P; ++j) sum += finite[j];
  return sum;
}

double correct_predict(const StepPass& p) {
  return p.lumped ? correct_predict_loop<true>(p.n, p, p.a, p.up, p.vp, p.base, p.mass, p.w, p.kv)
                  : correct_predict_loop<false>(p.n, p, p.a, p.up, p.vp, p.base, p.mass, p.w, p.kv);
}

double correct(const StepPass& p) {
  return p.lumped
             ? correct_loop<true>(p.n, p, p.a, p.up, p.vp, p.base, p.mass, p.u, p.v, p.w, p.kv)
             : correct_loop<false>(p.n, p, p.a, p.up, p.vp, p.base, p.mass, p.u, p.v, p.w, p.kv);
}

// Rows [i0, i0 + V kWidth) of the mode shapes: each row's sum over the terms in order, kept in
// V vector registers (GCC/Clang vector extension; the loop vectoriser would vectorise the loop
// over the terms instead, with gathers). Two doubles wide with SSE2, four with AVX2/AVX-512.
constexpr int kWidth = kLanes >= 8 ? 4 : 2;
using Vec = double __attribute__((vector_size(kWidth * sizeof(double))));

// Unaligned vector load and store (by memcpy: defined for any address, one instruction).
inline Vec load_vec(const double* p) {
  Vec v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void store_vec(double* p, Vec v) { __builtin_memcpy(p, &v, sizeof v); }

// The odd and the even terms are summed apart (two dependency chains per register, half as
// long), then added.
template <int V>
void shape_rows(int rows, int terms, int i0, const double* __restrict a,
                const double* __restrict sines, double* __restrict out) {
  Vec odd[V];
  Vec even[V];
  for (int k = 0; k < V; ++k) odd[k] = even[k] = Vec{};
  const auto column = [&](int n) { return a + static_cast<long>(n) * rows + i0; };
  int n = 0;
  for (; n + 2 <= terms; n += 2) {
    const double* first = column(n);
    const double* second = column(n + 1);
    const double s1 = sines[n];
    const double s2 = sines[n + 1];
    for (int k = 0; k < V; ++k) {
      odd[k] += load_vec(first + k * kWidth) * s1;
      even[k] += load_vec(second + k * kWidth) * s2;
    }
  }
  if (n < terms) {
    const double* last = column(n);
    for (int k = 0; k < V; ++k) odd[k] += load_vec(last + k * kWidth) * sines[n];
  }
  for (int k = 0; k < V; ++k) store_vec(out + i0 + k * kWidth, odd[k] + even[k]);
}

// One row, for the last rows % kWidth.
void shape_row(int rows, int terms, int i, const double* __restrict a,
               const double* __restrict sines, double* __restrict out) {
  double c = 0.0;
  for (int n = 0; n < terms; ++n) c += a[static_cast<long>(n) * rows + i] * sines[n];
  out[i] = c;
}

void mode_shapes(int rows, int terms, const double* a, double s1, double c1, double* sines,
                 double* out) {
  if (terms <= 0) {
    for (int i = 0; i < rows; ++i) out[i] = 0.0;
    return;
  }
  // sin(t) .. sin(4t) by the one-step recurrence, then four chains four terms apart.
  const double s2 = 2.0 * c1 * s1;
  const double s3 = 2.0 * c1 * s2 - s1;
  const double s4 = 2.0 * c1 * s3 - s2;
  const double two_c4 = 2.0 * (1.0 - 2.0 * s2 * s2);  // 2 cos(4t) = 2 (1 - 2 sin^2(2t))
  double now[4] = {s1, s2, s3, s4};
  double before[4] = {-s3, -s2, -s1, 0.0};  // sin(-3t) .. sin(0)
  for (int n = 0; n < terms; n += 4) {
    for (int k = 0; k < 4; ++k) {
      sines[n + k] = now[k];
      const double next = two_c4 * now[k] - before[k];
      before[k] = now[k];
      now[k] = next;
    }
  }
  int i = 0;
  for (; i + 4 * kWidth <= rows; i += 4 * kWidth) shape_rows<4>(rows, terms, i, a, sines, out);
  for (; i + kWidth <= rows; i += kWidth) shape_rows<1>(rows, terms, i, a, sines, out);
  for (; i < rows; ++i) shape_row(rows, terms, i, a, sines, out);
}

// ---- the modal method's RK4 (src/simulation/simulation.cpp, modal_dynamics.cpp) ----------

double rk4_update(int n, double w, const double* __restrict k1, const double* __restrict k2,
                  const double* __restrict k3, const double* __restrict k4, double* __restrict y) {
  Vec check{};
  int i = 0;
  for (; i + kWidth <= n; i += kWidth) {
    const Vec sum =
        load_vec(k1 + i) + 2.0 * load_vec(k2 + i) + 2.0 * load_vec(k3 + i) + load_vec(k4 + i);
    const Vec next = load_vec(y + i) + w * sum;
    store_vec(y + i, next);
    check += next - next;  // 0 where finite, NaN where not
  }
  double tail = 0.0;
  for (; i < n; ++i) {
    y[i] = y[i] + w * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    tail += y[i] - y[i];
  }
  for (int j = 0; j < kWidth; ++j) tail += check[j];
  return tail;
}

// sum_i shapes[i] z[i] and sum_i shapes[i] zdot[i], i < n, into motion[0] and motion[1]:
// kWidth partial sums each, added in lane order, then the last n % kWidth terms.
inline void motion_at(int n, const double* __restrict shapes, const double* __restrict z,
                      const double* __restrict zdot, double* __restrict motion) {
  Vec h{};
  Vec v{};
  int i = 0;
  for (; i + kWidth <= n; i += kWidth) {
    const Vec phi = load_vec(shapes + i);
    h += phi * load_vec(z + i);
    v += phi * load_vec(zdot + i);
  }
  double height = 0.0;
  double velocity = 0.0;
  for (int j = 0; j < kWidth; ++j) {
    height += h[j];
    velocity += v[j];
  }
  for (; i < n; ++i) {
    height += shapes[i] * z[i];
    velocity += shapes[i] * zdot[i];
  }
  motion[0] = height;
  motion[1] = velocity;
}

void modal_motion(int n, const double* __restrict shapes, const double* __restrict z,
                  const double* __restrict zdot, double* __restrict motion) {
  motion_at(n, shapes, z, zdot, motion);
}

void rk4_stage_motion(int n, const double* __restrict y, double c, const double* __restrict k,
                      double* __restrict stage, int modes, int points,
                      const double* __restrict shapes, double* __restrict motion) {
  if (points == 0) {  // no shapes to read
    for (int r = 0; r < n; ++r) stage[r] = y[r] + c * k[r];
    return;
  }
  // The stage's modal entries and the first point's sums in one pass (the sums in motion_at's
  // order), then the other entries and points.
  Vec h{};
  Vec v{};
  int i = 0;
  for (; i + kWidth <= modes; i += kWidth) {
    const Vec z = load_vec(y + i) + c * load_vec(k + i);
    const Vec zdot = load_vec(y + modes + i) + c * load_vec(k + modes + i);
    store_vec(stage + i, z);
    store_vec(stage + modes + i, zdot);
    const Vec phi = load_vec(shapes + i);
    h += phi * z;
    v += phi * zdot;
  }
  double height = 0.0;
  double velocity = 0.0;
  for (int j = 0; j < kWidth; ++j) {
    height += h[j];
    velocity += v[j];
  }
  for (; i < modes; ++i) {
    stage[i] = y[i] + c * k[i];
    stage[modes + i] = y[modes + i] + c * k[modes + i];
    height += shapes[i] * stage[i];
    velocity += shapes[i] * stage[modes + i];
  }
  motion[0] = height;
  motion[1] = velocity;
  for (int r = 2 * modes; r < n; ++r) stage[r] = y[r] + c * k[r];
  for (int p = 1; p < points; ++p) {
    motion_at(modes, shapes + static_cast<long>(p) * modes, stage, stage + modes, motion + 2 * p);
  }
}

void modal_rate(int n, int points, const double* __restrict shapes, const double* __restrict forces,
                const double* __restrict z, const double* __restrict inverse_mass,
                const double* __restrict two_zeta_omega, const double* __restrict omega_squared,
                double* __restrict rate) {
  // Q_i into rate_zdot, then the rates in one pass (no loop that only copies or clears, which
  // the compiler makes a library call).
  const double* zdot = z + n;
  double* rate_zdot = rate + n;
  if (points == 0) {
    for (int i = 0; i < n; ++i) {
      rate[i] = zdot[i];
      rate_zdot[i] = -two_zeta_omega[i] * zdot[i] - omega_squared[i] * z[i];
    }
    return;
  }
  const double f0 = forces[0];
  for (int i = 0; i < n; ++i) rate_zdot[i] = shapes[i] * f0;
  for (int c = 1; c < points; ++c) {
    const double* column = shapes + static_cast<long>(c) * n;
    const double f = forces[c];
    for (int i = 0; i < n; ++i) rate_zdot[i] += column[i] * f;
  }
  for (int i = 0; i < n; ++i) {
    rate[i] = zdot[i];
    rate_zdot[i] =
        rate_zdot[i] * inverse_mass[i] - two_zeta_omega[i] * zdot[i] - omega_squared[i] * z[i];
  }
}

}  // namespace

const Kernels& kernels() {
  static const Kernels k{PANTOSIM_SIMD_NAME, kLanes,        &lane_solve,      &spike_correct,
                         &lane_product,      &correct,      &correct_predict, &mode_shapes,
                         &rk4_update,        &modal_motion, &modal_rate,      &rk4_stage_motion,
                         PANTOSIM_SIMD_HALF};
  return k;
}

}  // namespace pantosim::simd::PANTOSIM_SIMD_NAMESPACE
