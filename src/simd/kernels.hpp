#pragma once
// Hot loops of the FE time step and of the modal method's RK4 step, compiled once per
// instruction set (kernels_baseline.cpp, kernels_avx2.cpp, kernels_avx512.cpp include
// kernels.inc) and chosen at run time by simd_kernels() from what the processor supports
// (docs/fe-model.md, "Speed"; docs/model.md, section 3). Internal to
// the library; the kernel files include no other header, so that no inline function compiled
// for a newer instruction set can be picked by the linker for baseline code.

namespace pantosim::simd {

/// The vector pass of an FE time step, the corrector alone or fused with the next step's
/// predictor (HHT-alpha / Newmark with Rayleigh damping, src/simulation/fe_dynamics.cpp):
/// constants and the n-vectors it reads and writes.
struct StepPass {
  int n = 0;
  double dt, al, cu, cvel, bR, aR;  // step, alpha, predictor weights, Rayleigh b and a
  double bu, gv;                    // beta dt^2, gamma dt: corrector weights
  double cm1, inv_ck;  // 1 + (1+alpha) gamma dt aR; 1 / ((1+alpha)(gamma dt bR + beta dt^2))
  double c_up, c_vp;   // a1 weights advancing up and vp (K0 a1 weights advancing K0 up, K0 vp)
  double cw, cmw;      // K0 a1 and M a1 weights advancing w: c_up + bR c_vp, aR c_vp
  double cr, cmr;      // K0 a1 and M a1 weights of w1 - r1: dt gv + cu + bR cvel, aR cvel
  bool lumped;         // `mass` is the diagonal of M; else M a1 (correct, correct_predict)
  const double* mass;
  double* u;
  double* v;   // state at the start of the step, updated by correct
  double* a;   // the solved a1
  double* w;   // K0 (up + bR vp) + aR M vp: the linear internal force at the predictors
  double* kv;  // K0 vp; w and kv advanced by correct
  double* up;
  double* vp;    // predictors
  double* base;  // S0 a1 (correct), then the next right-hand side without the sparse loads
};

/// One instruction-set variant of the kernels.
struct Kernels {
  const char* name;  ///< "baseline", "avx2" or "avx512"
  int lanes;         ///< independent band systems solved together by lane_solve
  /// x = A^{-1} rhs for `lanes` independent unit-lower LDL^T factors of the same size and
  /// half-bandwidth b, in the lane layout of BandedPartitionedLdlt (fe_banded.hpp): row r of
  /// lane j at x[r lanes + j]; L(r, r - b + t) at lower[(r b + t) lanes + j], with `rows + b`
  /// rows of `lower` (the last b zero); 1/D at inv_diag[r lanes + j]. rhs and x distinct.
  void (*lane_solve)(int b, int rows, const double* lower, const double* inv_diag,
                     const double* rhs, double* x);
  /// x[r lanes + j] -= sum_q g[(r b + q) lanes + j] side[q lanes + j] for r < rows: the spike
  /// correction of BandedPartitionedLdlt (the separators' values `side` seen by each lane).
  void (*spike_correct)(int b, int rows, const double* g, const double* side, double* x);
  /// y = A x for `lanes` independent symmetric band matrices in a compact lane layout that
  /// keeps only `nu` distances from the diagonal, dist[0..nu): A(r, r - dist[u]) at
  /// lower[(r nu + u) lanes + j] (zero where it reaches outside the lane's rows), A(r, r) at
  /// diag[r lanes + j]; y[r lanes + j] for r < rows. x and y distinct.
  void (*lane_product)(int nu, const int* dist, int rows, const double* lower, const double* diag,
                       const double* x, double* y);
  /// Newmark corrector from a1 (in a): u, v; K0 a1 = (S0 a1 - cm1 M a1) / ck from S0 a1
  /// (in base) advances w and kv. Returns a sum that is finite if and only if every new u and
  /// v is.
  double (*correct)(const StepPass& p);
  /// correct, then at once the next step's predictors up, vp and
  /// base = alpha r1 - (1+alpha) w1 with r1 the linear internal force at the end of the step;
  /// the caller adds alpha times the sparse internal forces (dampers, slack droppers). u and v
  /// are not written (two streams fewer): they follow from the new predictors and a
  /// (FeDynamics::displacement()).
  double (*correct_predict)(const StepPass& p);
  /// The modal method's contact-point query: out[i] = sum_{n=1..terms} a[i + (n-1) rows]
  /// sin(n theta) for i < rows (`a` column-major, rows x terms), from s1 = sin(theta) and
  /// c1 = cos(theta). The sines go through `sines` (at least terms rounded up to 4 entries),
  /// made by four interleaved recurrences sin((n+4) t) = 2 cos(4t) sin(n t) - sin((n-4) t)
  /// (one vector chain instead of one scalar chain of `terms` dependent steps).
  void (*mode_shapes)(int rows, int terms, const double* a, double s1, double c1, double* sines,
                      double* out);
  /// The modal method's RK4 (thesis B.3) on its n-entry state: y += w (k1 + 2 k2 + 2 k3 + k4),
  /// entry by entry in that order. Returns 0 if every new y is finite, else NaN.
  double (*rk4_update)(int n, double w, const double* k1, const double* k2, const double* k3,
                       const double* k4, double* y);
  /// The contact wire's motion at one contact point: motion[0] = sum_i shapes[i] z[i],
  /// motion[1] = sum_i shapes[i] zdot[i] (i < n, the mode shapes there and the modal state).
  void (*modal_motion)(int n, const double* shapes, const double* z, const double* zdot,
                       double* motion);
  /// The modal rates d[z, dz/dt]/dt (2n entries, into rate) for the state z (2n entries) under
  /// `points` contact forces: rate[i] = z[n + i], rate[n + i] = Q_i / M_i - 2 zeta_i omega_i
  /// z[n + i] - omega_i^2 z[i], Q_i = sum_c shapes[c n + i] forces[c] (thesis A.8, B.6).
  void (*modal_rate)(int n, int points, const double* shapes, const double* forces, const double* z,
                     const double* inverse_mass, const double* two_zeta_omega,
                     const double* omega_squared, double* rate);
  /// RK4's stage = y + c k (distinct) on a run state whose first 2 `modes` <= n entries are the
  /// modal [z, dz/dt], and at once the wire's motion at `points` contact points for that
  /// stage: motion[2p], motion[2p + 1] = modal_motion(modes, shapes + p modes, stage,
  /// stage + modes) (the same sums in the same order).
  void (*rk4_stage_motion)(int n, const double* y, double c, const double* k, double* stage,
                           int modes, int points, const double* shapes, double* motion);
  /// The same instruction set with half the lanes (nullptr below 4 lanes): a partitioned solve
  /// split between threads gives each its own group of lanes (BandedPartitionedLdlt).
  const Kernels* half;
};

/// The variant for this processor: the widest one it supports, unless the environment
/// variable PANTOSIM_SIMD names a narrower one ("baseline", "avx2", "avx512").
const Kernels& simd_kernels();

/// Every variant compiled in that this processor can run (narrowest first), for tests.
int available_kernels(const Kernels** out, int capacity);

namespace baseline {
const Kernels& kernels();
}
namespace baseline_half {
const Kernels& kernels();
}
namespace avx2 {
const Kernels& kernels();
}
namespace avx2_half {
const Kernels& kernels();
}
namespace avx512 {
const Kernels& kernels();
}
namespace avx512_half {
const Kernels& kernels();
}

}  // namespace pantosim::simd
