// Finite-element catenary benchmarks (bench/README.md, "Finite-element catenary"): the 2015
// benchmark catenary (cases/standards/benchmark-2015-320.toml) with 5, 10, 20 and 40 spans,
// element length 0.25 m, dt 0.5 ms, one pantograph at 320 km/h.
//   BM_FeStep/<spans>: cost of one step() of the run over a whole passage (dropper state changes and
//     low-rank solver updates included), with the real-time factor dt / (time per step).
//   BM_FeBenchmark2015Run: the whole 10-span case, build + statics + run.
//   BM_FeBandSolveSize/<unknowns>: one partitioned solve on a leading block of the iteration
//     matrix, for the time per unknown against the size.
// Reproduce: build/<dir>/bench/pantosim_bench --benchmark_filter=Fe

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "pantosim/case/case.hpp"
#include "pantosim/simulation/simulation.hpp"

namespace pantosim {
namespace {

// The case of BM_FeStep, BM_FeBandSolve and BM_FeBenchmark2015Run: the standards case, or the
// file the environment variable PANTOSIM_BENCH_FE_CASE names (bench/README.md, "Before and
// after": the physics an older version's benchmarks ran).
std::filesystem::path fe_case_file() {
  const char* chosen = std::getenv("PANTOSIM_BENCH_FE_CASE");
  if (chosen != nullptr && *chosen != '\0') return chosen;
  return std::filesystem::path(PANTOSIM_SOURCE_DIR) / "cases" / "standards" /
         "benchmark-2015-320.toml";
}

Case benchmark_case(int spans) {
  const std::filesystem::path file = fe_case_file();
  const double length = 55.0 * spans;
  return read_case(file, {{"catenary.spans.count", std::to_string(spans)},
                          {"run.end_m", fmt::format("{}", length)},
                          {"run.window", fmt::format("{{ x_min_m = 0, x_max_m = {} }}", length)}});
}

void BM_FeStep(benchmark::State& state) {
  const int spans = static_cast<int>(state.range(0));
  const Case c = benchmark_case(spans);
  const CatenaryLine line = build_line(c.catenary);
  const RunModel model = prepare_run(line, c.pantographs, c.run);
  RunData data = make_run_data(model);
  long steps = 0;
  long updates = 0;
  for (auto _ : state) {
    if (run_done(model, data)) {
      state.PauseTiming();
      updates += data.statistics.solver_updates;
      data = make_run_data(model);
      state.ResumeTiming();
    }
    step(model, data);
    ++steps;
  }
  updates += data.statistics.solver_updates;
  state.counters["dofs"] = line.fe()->model.num_dofs;
  // Simulated seconds per wall second.
  state.counters["real_time_x"] =
      benchmark::Counter(static_cast<double>(steps) * c.run.time_step, benchmark::Counter::kIsRate);
  state.counters["updates_per_1000_steps"] =
      1000.0 * static_cast<double>(updates) / static_cast<double>(steps);
  state.SetLabel(simd_variant());
}
BENCHMARK(BM_FeStep)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(3.0);

// step() over whole passages of a case file as written (optionally with overrides), for the
// targets of bench/README.md: Arg 0 the 10-span 2015 benchmark at 320 km/h (lumped mass),
// Arg 1 the same with catenary.fe.mass_matrix = "consistent", Arg 2 the 2 km line
// (cases/examples/long-line-2km.toml: 36 spans, two pantographs 200 m apart, a moving window),
// Arg 3 the same line integrated whole (no moving window). The second argument is run.threads
// (2: the step's full solve and vector pass shared by two threads; run the benchmark on two
// cores, `taskset -c 0,1`).
void BM_FeCaseStep(benchmark::State& state) {
  const std::filesystem::path root(PANTOSIM_SOURCE_DIR);
  const int which = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const std::filesystem::path standards = root / "cases/standards/benchmark-2015-320.toml";
  const std::filesystem::path long_line = root / "cases/examples/long-line-2km.toml";
  std::vector<Override> set;
  if (which == 1) set.push_back({"catenary.fe.mass_matrix", "\"consistent\""});
  if (which == 3) {
    set.push_back({"catenary.fe.moving_window_ahead_m", "0.0"});
    set.push_back({"catenary.fe.moving_window_behind_m", "0.0"});
  }
  set.push_back({"run.threads", std::to_string(threads)});
  const Case c = read_case(which < 2 ? standards : long_line, set);
  const CatenaryLine line = build_line(c.catenary);
  const RunModel model = prepare_run(line, c.pantographs, c.run);
  RunData data = make_run_data(model);
  long steps = 0;
  long team_steps = 0;  // of the runs done
  for (auto _ : state) {
    if (run_done(model, data)) {
      state.PauseTiming();
      team_steps += data.statistics.team_steps;
      data = make_run_data(model);
      state.ResumeTiming();
    }
    step(model, data);
    ++steps;
  }
  team_steps += data.statistics.team_steps;
  state.counters["dofs"] = line.fe()->model.num_dofs;
  // With two threads: the share of the steps the run chose to make with both (TeamChoice).
  if (threads > 1) {
    state.counters["team_share"] = static_cast<double>(team_steps) / static_cast<double>(steps);
  }
  state.counters["real_time_x"] =
      benchmark::Counter(static_cast<double>(steps) * c.run.time_step, benchmark::Counter::kIsRate);
  state.SetLabel(fmt::format("{}, {}, {} thread{}",
                             which == 0   ? "benchmark-2015-320"
                             : which == 1 ? "benchmark-2015-320 consistent"
                             : which == 2 ? "long-line-2km, moving window"
                                          : "long-line-2km, whole line",
                             simd_variant(), threads, threads > 1 ? "s" : ""));
}
BENCHMARK(BM_FeCaseStep)
    ->ArgsProduct({{0, 1, 2, 3}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(3.0);

// One move of the 2 km example's moving window, as the run makes it: the next window's line
// (fe_window()), its constants (make_fe_dynamics(): the iteration matrix factorised) and its
// data with the state carried over (FeDynamics::carry_over()). The window of the run's middle.
void BM_FeWindowMove(benchmark::State& state) {
  const std::filesystem::path root(PANTOSIM_SOURCE_DIR);
  const Case c = read_case(root / "cases/examples/long-line-2km.toml");
  const CatenaryLine line = build_line(c.catenary);
  const RunModel model = prepare_run(line, c.pantographs, c.run);
  const FeDynamics& first = std::get<FeDynamics>(model.dynamics);
  FeData from = first.make_data(model.contacts.num_points(), model.contacts.slot);
  const FeWindow& w = model.fe_windows[model.fe_windows.size() / 2];
  const double layer = c.catenary.fe.moving_window_absorbing;
  long dofs = 0;
  for (auto _ : state) {
    const FeLine next = fe_window(*line.fe(), w.start, w.end, layer);
    const FeDynamics dynamics = make_fe_dynamics(next, model.integrator, model.schedule.time_step,
                                                 model.snapshot_positions, model.support_positions);
    FeData carried = dynamics.carry_over(first, from);
    benchmark::DoNotOptimize(carried.u.data());
    dofs = next.model.num_dofs;
  }
  state.counters["dofs"] = static_cast<double>(dofs);
  state.counters["moves"] = static_cast<double>(model.fe_windows.size() - 1);
  state.counters["steps"] = static_cast<double>(model.schedule.num_steps);
}
BENCHMARK(BM_FeWindowMove)->Unit(benchmark::kMillisecond);

// Times solve_stored() of a factorised `partitioned` on a vector of ones in its storage order,
// as the FE step calls it; labels the benchmark with the variant and the lanes.
void time_stored_solve(benchmark::State& state, const BandedPartitionedLdlt& partitioned,
                       int unknowns, const std::string& variant) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(partitioned.storage_size());
  for (int i = 0; i < unknowns; ++i) x(partitioned.storage_index(i)) = 1.0;
  const Eigen::VectorXd rhs = x;
  for (auto _ : state) {
    partitioned.solve_stored(rhs.data(), x.data());
    benchmark::DoNotOptimize(x.data());
  }
  state.SetLabel(fmt::format("partitioned, {}, {} lanes", variant, partitioned.lanes()));
}

// One full solve with the step's iteration matrix (10 spans): Arg -1 the one-sided BandedLdlt,
// Arg k the partitioned BandedPartitionedLdlt with SIMD variant k of available_simd_variants()
// (0 baseline, 1 avx2, 2 avx512; skipped where the processor lacks it), on a vector in its
// storage order, as the FE step calls it (solve_stored).
void BM_FeBandSolve(benchmark::State& state) {
  const Case c = benchmark_case(10);
  const CatenaryLine line = build_line(c.catenary);
  const RunModel run = prepare_run(line, c.pantographs, c.run);
  const FeDynamics& data = std::get<FeDynamics>(run.dynamics);
  const FeModel& model = line.fe()->model;
  const std::vector<std::string> variants = available_simd_variants();
  const int which = static_cast<int>(state.range(0));
  if (which >= static_cast<int>(variants.size())) {
    state.SkipWithError("SIMD variant not supported by this processor");
    return;
  }
  state.counters["dofs"] = model.num_dofs;
  state.counters["bandwidth"] = model.bandwidth;
  if (which >= 0) {
    const std::string& variant = variants[static_cast<size_t>(which)];
    BandedPartitionedLdlt partitioned;
    partitioned.factor(data.iteration_base, variant);
    state.counters["spike_rows"] = static_cast<double>(partitioned.spike_rows());
    time_stored_solve(state, partitioned, model.num_dofs, variant);
    return;
  }
  BandedLdlt one_sided;
  one_sided.factor(data.iteration_base);
  state.SetLabel("one-sided");
  Eigen::VectorXd x = Eigen::VectorXd::Ones(model.num_dofs);
  for (auto _ : state) {
    one_sided.solve(x.data());
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_FeBandSolve)->Arg(-1)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The same partitioned solve (the default SIMD variant) on the leading block of Arg unknowns of
// the step's iteration matrix (the 10-span line's, the 40-span one's beyond 8,800 unknowns),
// from a few hundred unknowns (its data in L1) to more than L2 holds: the time per unknown
// against the size (bench/README.md).
void BM_FeBandSolveSize(benchmark::State& state) {
  const int unknowns = static_cast<int>(state.range(0));
  const Case c = benchmark_case(unknowns <= 8800 ? 10 : 40);
  const CatenaryLine line = build_line(c.catenary);
  const RunModel run = prepare_run(line, c.pantographs, c.run);
  const FeDynamics& data = std::get<FeDynamics>(run.dynamics);
  if (unknowns > data.iteration_base.size()) {
    state.SkipWithError("more unknowns than the line has");
    return;
  }
  BandedPartitionedLdlt partitioned;
  if (!partitioned.factor(data.iteration_base.block(0, unknowns))) {
    state.SkipWithError("the block is not positive definite");
    return;
  }
  time_stored_solve(state, partitioned, unknowns, simd_variant());
  state.counters["unknowns"] = unknowns;
  state.counters["rows_per_lane"] = unknowns / partitioned.lanes();
  // Seconds per unknown (printed with an SI prefix, e.g. 1.5n).
  state.counters["time_per_unknown"] = benchmark::Counter(
      unknowns, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FeBandSolveSize)
    ->Arg(400)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(8800)
    ->Arg(35200)
    ->Unit(benchmark::kMicrosecond);

// One product with the consistent mass matrix of the 10-span 2015 benchmark in the solver's
// storage order, as each consistent-mass step makes it (StoredBandedProduct), alone with its
// data in cache.
void BM_FeMassProduct(benchmark::State& state) {
  const std::filesystem::path root(PANTOSIM_SOURCE_DIR);
  const Case c = read_case(root / "cases/standards/benchmark-2015-320.toml",
                           {{"catenary.fe.mass_matrix", "\"consistent\""}});
  const CatenaryLine line = build_line(c.catenary);
  const RunModel run = prepare_run(line, c.pantographs, c.run);
  const FeDynamics& fe = std::get<FeDynamics>(run.dynamics);
  const int n = fe.solver.storage_size();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < fe.line->model.num_dofs; ++i) x(fe.stored(i)) = 1.0 + 1e-3 * i;
  for (auto _ : state) {
    fe.mass_product.multiply(x.data(), y.data());
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["dofs"] = fe.line->model.num_dofs;
  state.SetLabel(simd_variant());
}
BENCHMARK(BM_FeMassProduct)->Unit(benchmark::kMicrosecond);

void BM_FeBenchmark2015Run(benchmark::State& state) {
  const Case c = benchmark_case(10);
  double simulated = 0.0;
  for (auto _ : state) {
    const SimulationResult r = simulate(build_line(c.catenary), c.pantographs, c.run);
    simulated += r.duration;
    benchmark::DoNotOptimize(r.pantographs.front().contact_force.back());
  }
  state.counters["real_time_x"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FeBenchmark2015Run)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace pantosim
