// Benchmarks 2 and 4: one thesis run (Prototype #1 at 200 km/h over the whole 228.6 m line,
// dt = 1 ms, 20 modes) and the memory a run holds as a function of the output it is asked for.
// The modes are computed once, outside the timed loop; the loop times simulate() alone, the
// run's preparation (pantographs from their specs, run checks, buffer sizing, the t = 0 sample)
// included.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "pantosim/case/case.hpp"
#include "pantosim/catenary/line.hpp"
#include "pantosim/simulation/simulation.hpp"

namespace {

/// The thesis run: baseline copper catenary, Prototype #1, 200 km/h, snapshots every 0.1 s.
const char* const kThesisCase = PANTOSIM_SOURCE_DIR "/cases/thesis/proto1-200.toml";

/// Everything a run needs that is not timed: the case and its line (model and modes).
struct Prepared {
  pantosim::Case c;
  pantosim::CatenaryLine line;
};

Prepared prepare_thesis_run() {
  Prepared p;
  p.c = pantosim::read_case(kThesisCase);
  p.line = pantosim::build_line(p.c.catenary);
  return p;
}

/// s, time the train takes over the run: (end - start) / speed; 228.6 m / (200 km/h) = 4.1148 s.
double travel_time(const Prepared& p) {
  const double length = p.line.catenary().length;
  const double end = std::isnan(p.c.run.end_position) ? length : p.c.run.end_position;
  return (end - p.c.run.start_position) / p.c.run.speed;
}

template <class T>
double vector_bytes(const std::vector<T>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

/// Bytes of sample data the histories hold (capacities, so a reserve that over-asks shows).
double history_bytes(const pantosim::SimulationResult& r) {
  double bytes = 0.0;
  for (const pantosim::PantographHistory& h : r.pantographs) {
    bytes += vector_bytes(h.time) + vector_bytes(h.position) + vector_bytes(h.contact_force) +
             vector_bytes(h.wire_height) + vector_bytes(h.in_contact) +
             vector_bytes(h.body_displacement);
    for (const std::vector<double>& b : h.body_displacement) bytes += vector_bytes(b);
  }
  return bytes;
}

/// Bytes of the wire-shape snapshots and their sample positions.
double snapshot_bytes(const pantosim::SimulationResult& r) {
  double bytes = vector_bytes(r.snapshot_positions) + vector_bytes(r.snapshots);
  for (const pantosim::WireSnapshot& s : r.snapshots) {
    bytes += vector_bytes(s.pantograph_positions) + vector_bytes(s.wire_displacement);
    for (const std::vector<double>& w : s.wire_displacement) bytes += vector_bytes(w);
  }
  return bytes;
}

// 2. One thesis run, as the case file gives it (history every step, snapshots every 0.1 s).
void BM_ThesisRun(benchmark::State& state) {
  const Prepared p = prepare_thesis_run();
  long num_steps = 0;
  double simulated = 0.0;
  for (auto _ : state) {
    pantosim::SimulationResult r = pantosim::simulate(p.line, p.c.pantographs, p.c.run);
    benchmark::DoNotOptimize(r.pantographs.data());
    num_steps = r.num_steps;
    simulated = r.duration;
  }
  const double travel = travel_time(p);
  state.counters["travel_s"] = travel;         // 4.1148 s of train travel
  state.counters["integrated_s"] = simulated;  // num_steps x dt = 4.115 s
  state.counters["steps"] = static_cast<double>(num_steps);
  state.counters["modes"] = p.line.modal()->modes.num_modes();
  // Travel seconds per wall second (UseRealTime makes rate counters divide by wall time).
  state.counters["realtime_factor"] =
      benchmark::Counter(travel, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(num_steps),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ThesisRun)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same run with the modal discretisation at the library's defaults instead of the thesis's
// 20 terms and 20 modes: M chosen from the line until the kept frequencies converge, every
// physical mode below 20 Hz (catenary.modal.sine_terms = 0, num_modes = 0). The modes are made
// once, untimed (BM_ThesisDefaultModes times them).
pantosim::Case with_default_modes(pantosim::Case c) {
  const pantosim::ModalSpec defaults;
  c.catenary.modal.sine_terms = defaults.sine_terms;
  c.catenary.modal.num_modes = defaults.num_modes;
  c.catenary.modal.cutoff_frequency = defaults.cutoff_frequency;
  c.catenary.modal.unconverged_on_purpose = false;
  return c;
}

void BM_ThesisRunDefaultModes(benchmark::State& state) {
  Prepared p;
  p.c = with_default_modes(pantosim::read_case(kThesisCase));
  p.line = pantosim::build_line(p.c.catenary);
  long num_steps = 0;
  for (auto _ : state) {
    pantosim::SimulationResult r = pantosim::simulate(p.line, p.c.pantographs, p.c.run);
    benchmark::DoNotOptimize(r.pantographs.data());
    num_steps = r.num_steps;
  }
  const pantosim::ModalBasis& modes = p.line.modal()->modes;
  state.counters["sine_terms"] = modes.sine_terms;
  state.counters["modes"] = modes.num_modes();
  state.counters["estimated_error_pct"] = 100.0 * modes.estimated_error;
  state.counters["steps"] = static_cast<double>(num_steps);
  state.counters["realtime_factor"] =
      benchmark::Counter(travel_time(p), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ThesisRunDefaultModes)->Unit(benchmark::kMillisecond)->UseRealTime();

// The line of that run: catenary model and converged modes (the doubling and its estimate).
void BM_ThesisDefaultModes(benchmark::State& state) {
  const pantosim::Case c = with_default_modes(pantosim::read_case(kThesisCase));
  int sine_terms = 0;
  for (auto _ : state) {
    const pantosim::CatenaryLine line = pantosim::build_line(c.catenary);
    sine_terms = line.modal()->modes.sine_terms;
    benchmark::DoNotOptimize(sine_terms);
  }
  state.counters["sine_terms"] = sine_terms;
}
BENCHMARK(BM_ThesisDefaultModes)->Unit(benchmark::kMillisecond)->UseRealTime();

// 4. Memory against output: the thesis run with its time step and history interval set by the
// arguments (dt_us, out_us, in microseconds). Snapshots stay as the case asks (every 0.1 s).
// History bytes should follow (travel / out) and not (travel / dt).
void BM_RunMemory(benchmark::State& state) {
  Prepared p = prepare_thesis_run();
  p.c.run.time_step = static_cast<double>(state.range(0)) * 1e-6;
  p.c.run.output_interval = static_cast<double>(state.range(1)) * 1e-6;
  long num_steps = 0;
  double samples = 0.0, history = 0.0, snapshots = 0.0;
  for (auto _ : state) {
    pantosim::SimulationResult r = pantosim::simulate(p.line, p.c.pantographs, p.c.run);
    benchmark::DoNotOptimize(r.pantographs.data());
    num_steps = r.num_steps;
    samples = r.pantographs.front().num_samples();
    history = history_bytes(r);
    snapshots = snapshot_bytes(r);
  }
  state.counters["steps"] = static_cast<double>(num_steps);
  state.counters["samples"] = samples;  // history samples per pantograph
  state.counters["history_B"] = history;
  state.counters["snapshot_B"] = snapshots;
  state.counters["B_per_step"] = history / static_cast<double>(num_steps);
}
BENCHMARK(BM_RunMemory)
    ->ArgNames({"dt_us", "out_us"})
    // Same steps (dt = 1 ms), output every 1, 10 and 100 ms.
    ->Args({1000, 1000})
    ->Args({1000, 10000})
    ->Args({1000, 100000})
    // Same output (every 10 ms), 2x and 10x the steps.
    ->Args({500, 10000})
    ->Args({100, 10000})
    // 10x the steps, output every step: what a finer step costs when all of it is kept.
    ->Args({100, 100})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
