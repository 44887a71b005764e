// BM_FeStepStream/<variant>: the memory traffic of the FE step's two vector loops alone, as a
// bound on the step (bench/README.md, "What one core can stream"). The 10-span 2015 benchmark's
// solver gives the sizes: the lane factor (rows x bandwidth x lanes entries and 1/D), the
// right-hand side and solution, and the seven vectors of the corrector-predictor pass. Each
// iteration moves exactly the bytes that one step's lane solve and pass move, in the same
// directions and order, with the arithmetic reduced to a sum per entry and no recurrence:
//   forward   read the factor rows and 1/D and the right-hand side, write the solution;
//   backward  read the factor rows again (last row first), read and write the solution;
//   pass      read seven vectors of the solver's storage size, write five of them.
// No step of that line can take less than this on the same core, short of moving fewer bytes.
// Variant k of available_simd_variants() (0 baseline, 1 avx2, 2 avx512) picks the vector width
// the compiler may use, as PANTOSIM_SIMD picks the library's kernels.
// Reproduce: build/release/bench/pantosim_bench --benchmark_filter='BM_FeStepStream|BM_FeCaseStep/0/1'

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "pantosim/case/case.hpp"
#include "pantosim/simulation/simulation.hpp"

namespace pantosim {
namespace {

// The arrays, in the sizes of one solver.
struct StreamArrays {
  long rows = 0;  // rows of the lane factor, over all lanes, in chunks of kChunk entries
  long n = 0;     // the pass's vector length (the solver's storage size)
  AlignedDoubles factor, inv_diag, rhs, x;  // cache-line aligned, as the solver's arrays
  AlignedDoubles up, vp, base, mass, w, kv;
};

constexpr long kChunk = 8;  // entries advanced together (one row of eight lanes)

// The three loops, each with its arrays as __restrict parameters (so that the compiler knows
// that the stores alias nothing else) and the row width kChunk fixed. Always inlined into the
// functions below, each compiled for one instruction set, where they are vectorised.
#define PANTOSIM_STREAM_INLINE inline __attribute__((always_inline))

// acc -= the B entries of factor row i (each kChunk wide): the read both passes make.
template <long B>
PANTOSIM_STREAM_INLINE void subtract_row(const double* __restrict f, long i, double* acc) {
  for (long t = 0; t < B; ++t) {
    for (long j = 0; j < kChunk; ++j) acc[j] -= f[(i * B + t) * kChunk + j];
  }
}

template <long B>
PANTOSIM_STREAM_INLINE void stream_forward(long rows, const double* __restrict f,
                                           const double* __restrict d, const double* __restrict r,
                                           double* __restrict x) {
  for (long i = 0; i < rows; ++i) {
    double acc[kChunk];
    for (long j = 0; j < kChunk; ++j) acc[j] = r[i * kChunk + j];
    subtract_row<B>(f, i, acc);
    for (long j = 0; j < kChunk; ++j) x[i * kChunk + j] = acc[j] * d[i * kChunk + j];
  }
}

template <long B>
PANTOSIM_STREAM_INLINE void stream_backward(long rows, const double* __restrict f,
                                            double* __restrict x) {
  for (long i = rows - 1; i >= 0; --i) {
    double acc[kChunk];
    for (long j = 0; j < kChunk; ++j) acc[j] = x[i * kChunk + j];
    subtract_row<B>(f, i, acc);
    for (long j = 0; j < kChunk; ++j) x[i * kChunk + j] = acc[j];
  }
}

PANTOSIM_STREAM_INLINE double stream_pass(long n, const double* __restrict a,
                                          const double* __restrict m, double* __restrict up,
                                          double* __restrict vp, double* __restrict base,
                                          double* __restrict w, double* __restrict kv) {
  double sums[kChunk] = {};
  for (long k = 0; k + kChunk <= n; k += kChunk) {
    for (long j = 0; j < kChunk; ++j) {
      const long i = k + j;
      const double ma = m[i] * a[i];
      const double wk = w[i] + kv[i] + ma;
      w[i] = wk;
      kv[i] += 1e-3 * ma;
      const double upk = up[i] + 1e-3 * vp[i];
      up[i] = upk;
      vp[i] += 1e-3 * a[i];
      base[i] = 1e-3 * base[i] - wk;
      sums[j] += upk;
    }
  }
  double sum = 0.0;
  for (long j = 0; j < kChunk; ++j) sum += sums[j];
  return sum;
}

// The FE step's bandwidth on these lines (the 2015 benchmark's: 5).
constexpr long kBand = 5;

PANTOSIM_STREAM_INLINE double stream_all(StreamArrays& s) {
  stream_forward<kBand>(s.rows, s.factor.data(), s.inv_diag.data(), s.rhs.data(), s.x.data());
  stream_backward<kBand>(s.rows, s.factor.data(), s.x.data());
  return stream_pass(s.n, s.x.data(), s.mass.data(), s.up.data(), s.vp.data(), s.base.data(),
                     s.w.data(), s.kv.data());
}

double stream_baseline(StreamArrays& s) { return stream_all(s); }

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PANTOSIM_STREAM_X86 1
__attribute__((target("avx2,fma"))) double stream_avx2(StreamArrays& s) { return stream_all(s); }
__attribute__((target("avx512f,avx512vl,avx2,fma"))) double stream_avx512(StreamArrays& s) {
  return stream_all(s);
}
#endif

void BM_FeStepStream(benchmark::State& state) {
  const std::vector<std::string> variants = available_simd_variants();
  const int which = static_cast<int>(state.range(0));
  if (which >= static_cast<int>(variants.size())) {
    state.SkipWithError("SIMD variant not supported by this processor");
    return;
  }
  const std::string& variant = variants[static_cast<size_t>(which)];
  double (*stream)(StreamArrays&) = stream_baseline;
#ifdef PANTOSIM_STREAM_X86
  if (variant == "avx2") stream = stream_avx2;
  if (variant == "avx512") stream = stream_avx512;
#endif
  const Case c = read_case(std::filesystem::path(PANTOSIM_SOURCE_DIR) / "cases" / "standards" /
                           "benchmark-2015-320.toml");
  const CatenaryLine line = build_line(c.catenary);
  const RunModel model = prepare_run(line, c.pantographs, c.run);
  const FeDynamics& fe = std::get<FeDynamics>(model.dynamics);
  const BandedPartitionedLdlt& layout = fe.solver.full_factor();
  const long lanes = layout.lanes();
  const long b = line.fe()->model.bandwidth;
  if (b != kBand) {
    state.SkipWithError("the line's bandwidth is not the one the loops are written for");
    return;
  }
  const long n = layout.storage_size();
  const long lane_rows = (n - (lanes - 1) * b) / lanes;  // rows per lane of the solver
  StreamArrays s;
  // The factor's entries (rows_ + b per lane, b each) and 1/D, counted in rows of kChunk.
  s.rows = lane_rows * lanes / kChunk;
  s.n = n;
  s.factor.assign(static_cast<size_t>((lane_rows + b) * b * lanes), 1e-3);
  s.inv_diag.assign(static_cast<size_t>(lane_rows * lanes), 1.0);
  s.rhs.assign(static_cast<size_t>(n), 1.0);
  s.x.assign(static_cast<size_t>(n), 0.0);
  for (AlignedDoubles* v : {&s.up, &s.vp, &s.base, &s.mass, &s.w, &s.kv})
    v->assign(static_cast<size_t>(n), 1e-3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(stream(s));
    benchmark::ClobberMemory();
  }
  // Bytes moved per iteration: the factor twice, 1/D, the right-hand side, the solution three
  // times (written, read and written), and twelve vector passes.
  const double moved = 8.0 * (2.0 * static_cast<double>(s.rows * kChunk * b) +
                              static_cast<double>(s.rows * kChunk) * 5.0 + 12.0 * n);
  state.counters["bytes_per_step"] = moved;
  state.counters["bandwidth"] =
      benchmark::Counter(moved, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["real_time_x_bound"] =
      benchmark::Counter(c.run.time_step, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(fmt::format("{}, {} lanes, {} unknowns", variant, lanes, n));
}
BENCHMARK(BM_FeStepStream)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pantosim
