// Benchmarks 2 and 4: one thesis run (Prototype #1 at 200 km/h over the whole 228.6 m line,
// dt = 1 ms, 20 modes), the same run as one loop written for it (2b, a floor for this machine)
// and the memory a run holds as a function of the output it is asked for.
// The modes are computed once, outside the timed loop; the loop times simulate() alone, the
// run's preparation (pantographs from their specs, run checks, buffer sizing, the t = 0 sample)
// included.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "pantosim/case/case.hpp"
#include "pantosim/catenary/line.hpp"
#include "pantosim/simulation/modal_dynamics.hpp"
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

// 2b. A floor for benchmark 2 on the machine at hand: the same run written as one loop for this
// one configuration (one contact point, a two-stage pantograph of springs and dampers, no
// actuator or irregularity), with the library's mode shapes at the contact point, its support
// uplifts and its snapshots, the history samples every step. Not the product: it shows what
// the general run loop costs over a loop that knows the case (bench/README.md), and it checks
// its contact forces against simulate()'s (counter max_force_difference_n).
void BM_ThesisRunTightLoop(benchmark::State& state) {
  const Prepared p = prepare_thesis_run();
  const pantosim::RunModel model = pantosim::prepare_run(p.line, p.c.pantographs, p.c.run);
  const auto& modal = std::get<pantosim::ModalDynamics>(model.dynamics);
  const pantosim::PantographSpec& spec = p.c.pantographs.at(0);
  if (spec.stages.size() != 2 || model.contacts.num_points() != 1) {
    state.SkipWithError("the loop is written for one two-stage pantograph with one strip");
    return;
  }
  const pantosim::PantographStageSpec& frame = spec.stages[0];
  const pantosim::PantographStageSpec& head = spec.stages[1];
  const double uplift = model.pantographs[0].dynamics->static_uplift();
  const double ks = spec.contact_stiffness;
  const int N = modal.num_modes;
  const pantosim::RunSchedule& schedule = model.schedule;
  const double h = schedule.time_step;
  const double offset = model.contacts.offset[0];
  const size_t samples = static_cast<size_t>(schedule.num_steps + 1);
  const size_t supports = model.support_positions.size();
  std::vector<double> force_history;

  for (auto _ : state) {
    // State [z, dz/dt] and the pantograph's [y_frame, y_head, v_frame, v_head], four stages.
    Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * N), stage(2 * N), k[4];
    for (Eigen::VectorXd& ki : k) ki = Eigen::VectorXd::Zero(2 * N);
    double py[4] = {0.0, 0.0, 0.0, 0.0}, ps[4], pk[4][4];
    pantosim::ModalScratch at_step = modal.make_scratch(1), at_mid = modal.make_scratch(1);
    std::vector<double> time, force, height;
    time.reserve(samples);
    force.reserve(samples);
    height.reserve(samples);
    std::vector<std::vector<double>> uplifts(supports);
    for (std::vector<double>& u : uplifts) u.reserve(samples);
    std::vector<pantosim::WireSnapshot> snapshots(schedule.snapshot_steps.size());
    for (pantosim::WireSnapshot& w : snapshots)
      w.wire_displacement.assign(static_cast<size_t>(modal.num_wires),
                                 std::vector<double>(model.snapshot_positions.size()));
    size_t next_snapshot = 0;
    // f(t, [zs, ps]) into [kz, kp] at the points located in `at`; the force and height out.
    const auto rates = [&](const Eigen::VectorXd& zs, const double* pz,
                           const pantosim::ModalScratch& at, Eigen::VectorXd& kz, double* kp,
                           double& f, double& wire) {
      const double* phi = at.load.data();
      wire = 0.0;
      for (int i = 0; i < N; ++i) wire += phi[i] * zs(i);
      f = std::max(ks * (pz[1] - wire) + uplift, 0.0);
      const double f0 = frame.stiffness * pz[0] + frame.damping * pz[2] +
                        frame.one_way_damping * std::min(pz[2], 0.0);
      const double rate = pz[3] - pz[2];
      const double f1 = head.stiffness * (pz[1] - pz[0]) + head.damping * rate +
                        head.one_way_damping * std::min(rate, 0.0);
      kp[0] = pz[2];
      kp[1] = pz[3];
      kp[2] = (f1 - f0) / frame.mass;
      kp[3] = (-f1 - (f - uplift)) / head.mass;
      for (int i = 0; i < N; ++i) {
        kz(i) = zs(N + i);
        kz(N + i) = phi[i] * f * modal.inverse_modal_mass(i) - modal.two_zeta_omega(i) * zs(N + i) -
                    modal.omega_squared(i) * zs(i);
      }
    };
    const auto sample = [&](long step, double f, double wire) {
      time.push_back(schedule.time(step));
      force.push_back(f);
      height.push_back(wire);
      for (size_t j = 0; j < supports; ++j)
        uplifts[j].push_back(modal.support_uplift(y, static_cast<int>(j)));
      while (next_snapshot < snapshots.size() && schedule.snapshot_steps[next_snapshot] == step) {
        for (int w = 0; w < modal.num_wires; ++w)
          modal.wire_shape(y, w, at_step, snapshots[next_snapshot].wire_displacement[w]);
        ++next_snapshot;
      }
    };
    const auto locate = [&](double t, pantosim::ModalScratch& at) {
      modal.locate(schedule.leading_position(t) - offset, 0, at);
    };
    double f = 0.0, wire = 0.0;
    locate(0.0, at_step);
    rates(y, py, at_step, k[0], pk[0], f, wire);
    sample(0, f, wire);
    for (long step = 0; step < schedule.num_steps; ++step) {
      const double t = schedule.time(step);
      const double t_next = schedule.time(step + 1);
      const double weights[3] = {0.5 * h, 0.5 * h, h};
      locate(t + 0.5 * h, at_mid);
      for (int j = 0; j < 3; ++j) {
        stage = y + weights[j] * k[j];
        for (int q = 0; q < 4; ++q) ps[q] = py[q] + weights[j] * pk[j][q];
        if (j == 2) locate(t_next, at_step);
        rates(stage, ps, j == 2 ? at_step : at_mid, k[j + 1], pk[j + 1], f, wire);
      }
      y += h / 6.0 * (k[0] + 2.0 * k[1] + 2.0 * k[2] + k[3]);
      for (int q = 0; q < 4; ++q)
        py[q] += h / 6.0 * (pk[0][q] + 2.0 * pk[1][q] + 2.0 * pk[2][q] + pk[3][q]);
      rates(y, py, at_step, k[0], pk[0], f, wire);
      sample(step + 1, f, wire);
    }
    benchmark::DoNotOptimize(force.data());
    benchmark::DoNotOptimize(snapshots.data());
    force_history = std::move(force);
  }
  // The same physics as the library's run: its contact forces, sample by sample.
  const pantosim::SimulationResult r = pantosim::simulate(p.line, p.c.pantographs, p.c.run);
  const std::vector<double>& library = r.pantographs.at(0).contact_force;
  double difference = library.size() == force_history.size() ? 0.0 : INFINITY;
  for (size_t i = 0; i < library.size() && i < force_history.size(); ++i)
    difference = std::max(difference, std::abs(library[i] - force_history[i]));
  state.counters["max_force_difference_n"] = difference;
  if (!(difference < 1e-6))
    state.SkipWithError("the loop's contact forces differ from simulate()'s");
  state.counters["steps"] = static_cast<double>(schedule.num_steps);
}
BENCHMARK(BM_ThesisRunTightLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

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
