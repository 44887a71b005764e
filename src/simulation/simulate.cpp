#include "pantosim/simulation/simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pantosim/error.hpp"
#include "pantosim/simulation/run_plan.hpp"

namespace pantosim {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& valid) {
  throw InputError(key, value, valid);
}

// Largest value over the contact wire of sum_i phi_i(x)^2 / M_i: the inverse of the smallest
// effective point mass the kept modes give the wire (for the coupled step bound).
double max_point_flexibility(const ModalBasis& modes) {
  const int M = modes.sine_terms;
  const int num_points = 16 * M + 1;
  std::vector<double> s(static_cast<size_t>(M));
  const auto block = modes.wire_coefficients(modes.contact_wire);
  double best = 0.0;
  for (int k = 1; k + 1 < num_points; ++k) {
    sine_terms_at(modes.length * k / (num_points - 1), modes.length, M, s.data());
    const Eigen::Map<const Eigen::VectorXd> sv(s.data(), M);
    const Eigen::VectorXd phi = block.transpose() * sv;
    best = std::max(best, (phi.array().square() / modes.modal_mass.array()).sum());
  }
  return best;
}

// Modal and pantograph state derivative at time t (thesis A.8 with B.5/B.6 forcing).
void evaluate(const std::vector<MovingPantograph>& pantographs, SimulationData& d, double t,
              const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
  const int N = d.num_modes;
  const auto z = y.head(N);
  const auto zdot = y.segment(N, N);
  const double leading = d.leading_position(t);
  for (size_t p = 0; p < pantographs.size(); ++p) {
    const double x = leading - d.offsets(static_cast<Eigen::Index>(p));
    auto load = d.load.col(static_cast<Eigen::Index>(p));
    double height = 0.0;
    double velocity = 0.0;
    if (x >= 0.0 && x <= d.length) {
      // Mode shapes at the contact point: phi_i(x) = sum_m B_im sin(m pi x / L) (B.5).
      sine_terms_at(x, d.length, d.sine_terms, d.sines.data());
      load.noalias() = d.contact_coefficients * d.sines;
      height = load.dot(z);
      velocity = load.dot(zdot);
    } else {
      load.setZero();  // off the modelled line: the pinned ends hold the wire at zero
    }
    const Pantograph& panto = *pantographs[p].dynamics;
    const int offset = d.state_offset[p];
    const int n = panto.num_states();
    const std::span<const double> state(y.data() + offset, static_cast<size_t>(n));
    const double force = panto.contact_force(state, height, velocity);
    d.contact_force(static_cast<Eigen::Index>(p)) = force;
    d.wire_height(static_cast<Eigen::Index>(p)) = height;
    panto.derivative(state, force, std::span<double>(dy.data() + offset, static_cast<size_t>(n)));
  }
  // M_i z'' + 2 zeta_i omega_i M_i z' + omega_i^2 M_i z = Q_i, Q_i = sum_p F_p phi_i(x_p)  (A.8, B.6)
  dy.head(N) = zdot;
  dy.segment(N, N).noalias() = d.load * d.contact_force;
  dy.segment(N, N).array() = dy.segment(N, N).array() * d.inverse_modal_mass.array() -
                             d.two_zeta_omega.array() * zdot.array() - d.omega_squared.array() * z.array();
}

// Evaluate f(t, y) into k1 (so that the next step can reuse it) and record what falls on this
// step: a history sample every output_stride steps, and any snapshot due now.
void observe(const std::vector<MovingPantograph>& pantographs, SimulationData& d) {
  const double t = d.time();
  evaluate(pantographs, d, t, d.state, d.k1);
  SimulationResult& r = d.result;
  const double leading = d.leading_position(t);
  if (d.step_index % d.output_stride == 0) {
    for (size_t p = 0; p < pantographs.size(); ++p) {
      PantographHistory& h = r.pantographs[p];
      const Pantograph& panto = *pantographs[p].dynamics;
      const std::span<const double> state(d.state.data() + d.state_offset[p],
                                          static_cast<size_t>(panto.num_states()));
      record_sample(h, panto, state, t, leading - d.offsets(static_cast<Eigen::Index>(p)),
                    d.contact_force(static_cast<Eigen::Index>(p)),
                    d.wire_height(static_cast<Eigen::Index>(p)));
    }
    for (Eigen::Index j = 0; j < d.support_shapes.rows(); ++j) {
      r.support_uplift[static_cast<size_t>(j)].push_back(d.support_shapes.row(j).dot(d.state.head(d.num_modes)));
    }
  }
  while (d.next_snapshot < static_cast<long>(d.snapshot_steps.size()) &&
         d.snapshot_steps[static_cast<size_t>(d.next_snapshot)] == d.step_index) {
    WireSnapshot& s = r.snapshots[static_cast<size_t>(d.next_snapshot)];
    s.time = t;
    for (size_t p = 0; p < pantographs.size(); ++p) {
      s.pantograph_positions[p] = leading - d.offsets(static_cast<Eigen::Index>(p));
    }
    const int N = d.num_modes;
    const int M = d.sine_terms;
    for (size_t w = 0; w < s.wire_displacement.size(); ++w) {
      // Sine amplitudes of wire w now: sum_i z_i A_im, then sampled along the line.
      d.snapshot_work.noalias() = d.wire_coefficients.block(static_cast<Eigen::Index>(w) * M, 0, M, N) * d.state.head(N);
      Eigen::Map<Eigen::VectorXd> out(s.wire_displacement[w].data(), d.snapshot_sines.rows());
      out.noalias() = d.snapshot_sines * d.snapshot_work;
    }
    ++d.next_snapshot;
  }
}

bool all_finite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) return false;
  }
  return true;
}

}  // namespace

PantographHistory make_history(const MovingPantograph& mp, size_t num_samples) {
  PantographHistory h;
  h.name = mp.name;
  h.static_uplift = mp.dynamics->static_uplift();
  for (int b = 0; b < mp.dynamics->num_bodies(); ++b) h.body_names.push_back(mp.dynamics->body_name(b));
  h.time.reserve(num_samples);
  h.position.reserve(num_samples);
  h.contact_force.reserve(num_samples);
  h.wire_height.reserve(num_samples);
  h.in_contact.reserve(num_samples);
  h.body_displacement.assign(static_cast<size_t>(mp.dynamics->num_bodies()), {});
  for (auto& b : h.body_displacement) b.reserve(num_samples);
  return h;
}

void record_sample(PantographHistory& h, const Pantograph& panto, std::span<const double> state,
                   double t, double x, double force, double wire_height) {
  h.time.push_back(t);
  h.position.push_back(x);
  h.contact_force.push_back(force);
  h.wire_height.push_back(wire_height);
  h.in_contact.push_back(force > 0.0 ? 1 : 0);
  for (int b = 0; b < panto.num_bodies(); ++b) {
    h.body_displacement[static_cast<size_t>(b)].push_back(panto.body_displacement(state, b));
  }
}

StepCheck check_step(const ModalBasis& modes, const std::vector<MovingPantograph>& pantographs) {
  StepCheck check;
  check.max_rate = modes.omega.size() > 0 ? modes.omega.maxCoeff() : 0.0;
  const double flexibility = max_point_flexibility(modes);
  for (const MovingPantograph& p : pantographs) {
    // Rigid-wire rates of the pantograph, raised by the wire's own flexibility under the strip.
    const double rigid = p.dynamics->max_rate();
    const double coupled = std::sqrt(rigid * rigid + p.dynamics->contact_stiffness() * flexibility);
    check.max_rate = std::max(check.max_rate, coupled);
  }
  check.max_stable_step = check.max_rate > 0.0 ? kRk4StabilityLimit / check.max_rate : 1.0;
  return check;
}

std::vector<MovingPantograph> make_pantographs(const std::vector<PantographSpec>& specs) {
  if (specs.empty()) fail("pantographs", "[]", "give at least one pantograph ([[pantographs]])");
  std::vector<MovingPantograph> out;
  for (size_t i = 0; i < specs.size(); ++i) {
    const std::string key = fmt::format("pantographs[{}]", i);
    out.push_back({make_pantograph(specs[i], key),
                   specs[i].name.empty() ? fmt::format("pantograph {}", i + 1) : specs[i].name,
                   specs[i].offset});
  }
  return out;
}

SimulationData prepare_simulation(const CatenaryModel& model, const ModalBasis& modes,
                                  const std::vector<MovingPantograph>& pantographs,
                                  const RunConfig& run) {
  // The shared run checks, with the RK4 step limit at the step check.
  const RunPlan plan = validate_run(model, run, pantographs.size(), [&](double time_step) {
    const StepCheck check = check_step(modes, pantographs);
    if (time_step > check.max_stable_step) {
      // Suggest a round step below the limit.
      const double suggestion = std::pow(10.0, std::floor(std::log10(check.max_stable_step)));
      const double nice = check.max_stable_step >= 5 * suggestion   ? 5 * suggestion
                          : check.max_stable_step >= 2 * suggestion ? 2 * suggestion
                                                                    : suggestion;
      fail("run.time_step_s", format_value(time_step),
           fmt::format("too large for RK4: the fastest rate of the coupled system is {:.4g} 1/s, "
                       "stable steps are <= {:.4g} s; use for example time_step_s = {}",
                       check.max_rate, check.max_stable_step, format_value(nice)));
    }
  });
  const double L = model.length;
  SimulationData d;
  static_cast<RunClock&>(d) = make_run_clock(run, plan);
  const double t_end = plan.end_time;
  const int num_points = static_cast<int>(plan.snapshot_positions.size());

  // Sizes and buffers.
  const int N = modes.num_modes();
  const int M = modes.sine_terms;
  const int P = static_cast<int>(pantographs.size());
  d.num_modes = N;
  d.sine_terms = M;
  d.contact_coefficients = modes.wire_coefficients(modes.contact_wire).transpose();
  d.wire_coefficients = modes.coefficients;
  d.inverse_modal_mass = modes.modal_mass.cwiseInverse();
  d.omega_squared = modes.omega.cwiseProduct(modes.omega);
  d.two_zeta_omega = 2.0 * modes.damping_ratio.cwiseProduct(modes.omega);
  d.offsets.resize(P);
  int size = 2 * N;
  for (int p = 0; p < P; ++p) {
    d.offsets(p) = pantographs[static_cast<size_t>(p)].offset;
    d.state_offset.push_back(size);
    size += pantographs[static_cast<size_t>(p)].dynamics->num_states();
  }
  d.state = Eigen::VectorXd::Zero(size);
  for (int p = 0; p < P; ++p) {
    const Pantograph& panto = *pantographs[static_cast<size_t>(p)].dynamics;
    panto.initial_state(std::span<double>(d.state.data() + d.state_offset[static_cast<size_t>(p)],
                                          static_cast<size_t>(panto.num_states())));
  }
  d.k1 = d.k2 = d.k3 = d.k4 = d.stage = Eigen::VectorXd::Zero(size);
  d.sines = Eigen::VectorXd::Zero(M);
  d.load = Eigen::MatrixXd::Zero(N, P);
  d.contact_force = Eigen::VectorXd::Zero(P);
  d.wire_height = Eigen::VectorXd::Zero(P);
  d.snapshot_work = Eigen::VectorXd::Zero(M);
  d.snapshot_sines.resize(num_points, M);
  {
    std::vector<double> s(static_cast<size_t>(M));
    for (int k = 0; k < num_points; ++k) {
      const double x = plan.snapshot_positions[static_cast<size_t>(k)];
      sine_terms_at(x, L, M, s.data());
      for (int m = 0; m < M; ++m) d.snapshot_sines(k, m) = s[static_cast<size_t>(m)];
      d.result.snapshot_positions.push_back(x);
    }
  }

  // Result storage, sized now so that stepping never allocates.
  SimulationResult& r = d.result;
  r.time_step = run.time_step;
  r.num_steps = d.num_steps;
  r.duration = t_end;
  for (const WireSpec& wire : model.wires) r.wire_names.push_back(wire.name);
  const size_t num_samples = static_cast<size_t>(d.num_steps / d.output_stride + 1);
  for (int p = 0; p < P; ++p) {
    r.pantographs.push_back(make_history(pantographs[static_cast<size_t>(p)], num_samples));
  }
  // Contact-wire displacement at the interior span boundaries, sampled with the histories.
  const int num_supports = std::max(0, model.num_spans() - 1);
  d.support_shapes.resize(num_supports, N);
  for (int j = 0; j < num_supports; ++j) {
    const double x = model.span_boundaries[static_cast<size_t>(j + 1)];
    r.support_positions.push_back(x);
    for (int i = 0; i < N; ++i) d.support_shapes(j, i) = modes.shape(i, modes.contact_wire, x);
    r.support_uplift.emplace_back().reserve(num_samples);
  }
  r.snapshots.resize(d.snapshot_steps.size());
  for (WireSnapshot& s : r.snapshots) {
    s.pantograph_positions.resize(static_cast<size_t>(P));
    s.wire_displacement.assign(model.wires.size(), std::vector<double>(static_cast<size_t>(num_points)));
  }
  observe(pantographs, d);  // the state at t = 0
  return d;
}

void step(const ModalBasis& /*modes*/, const std::vector<MovingPantograph>& pantographs,
          SimulationData& d) {
  // Classical fourth-order Runge-Kutta (thesis B.3); k1 = f(t, y) was left by observe().
  const double t = d.time();
  const double h = d.time_step;
  d.stage = d.state + (0.5 * h) * d.k1;
  evaluate(pantographs, d, t + 0.5 * h, d.stage, d.k2);
  d.stage = d.state + (0.5 * h) * d.k2;
  evaluate(pantographs, d, t + 0.5 * h, d.stage, d.k3);
  d.stage = d.state + h * d.k3;
  evaluate(pantographs, d, t + h, d.stage, d.k4);
  d.state += (h / 6.0) * (d.k1 + 2.0 * d.k2 + 2.0 * d.k3 + d.k4);
  ++d.step_index;
  if (!all_finite(d.state)) {
    throw SimulationError(fmt::format(
        "the state became non-finite at t = {:.6g} s (step {}): the step is too large for the "
        "model or an input is unphysical (check stiffnesses, masses and run.time_step_s)",
        d.time(), d.step_index));
  }
  observe(pantographs, d);
}

SimulationResult simulate(const CatenaryModel& model, const ModalBasis& modes,
                          const std::vector<MovingPantograph>& pantographs, const RunConfig& run,
                          const ProgressCallback& progress) {
  SimulationData d = prepare_simulation(model, modes, pantographs, run);
  const long report_every = std::max(1L, d.num_steps / 100);
  while (!d.done()) {
    step(modes, pantographs, d);
    if (progress && d.step_index % report_every == 0) {
      progress(static_cast<double>(d.step_index) / static_cast<double>(d.num_steps));
    }
  }
  return std::move(d.result);
}

}  // namespace pantosim
