#include "pantosim/simulation/simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pantosim/error.hpp"

namespace pantosim {
namespace {

constexpr double kKmh = 3.6;  // (km/h) per (m/s), for messages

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
  const double leading = d.start_position + d.speed * t;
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
  const double leading = d.start_position + d.speed * t;
  if (d.step_index % d.output_stride == 0) {
    for (size_t p = 0; p < pantographs.size(); ++p) {
      PantographHistory& h = r.pantographs[p];
      const Pantograph& panto = *pantographs[p].dynamics;
      const std::span<const double> state(d.state.data() + d.state_offset[p],
                                          static_cast<size_t>(panto.num_states()));
      const double force = d.contact_force(static_cast<Eigen::Index>(p));
      h.time.push_back(t);
      h.position.push_back(leading - d.offsets(static_cast<Eigen::Index>(p)));
      h.contact_force.push_back(force);
      h.wire_height.push_back(d.wire_height(static_cast<Eigen::Index>(p)));
      h.in_contact.push_back(force > 0.0 ? 1 : 0);
      for (int b = 0; b < panto.num_bodies(); ++b) {
        h.body_displacement[static_cast<size_t>(b)].push_back(panto.body_displacement(state, b));
      }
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
  if (pantographs.empty()) fail("pantographs", "[]", "give at least one pantograph ([[pantographs]])");
  const double L = model.length;
  if (!(std::isfinite(run.speed) && run.speed > 0.0)) {
    fail("run.speed_kmh", format_value(run.speed * kKmh), "must be a finite speed > 0 km/h");
  }
  if (!(run.start_position >= 0.0 && run.start_position < L)) {
    fail("run.start_m", format_value(run.start_position),
         fmt::format("must lie on the line, 0 <= start_m < {} m", format_value(L)));
  }
  const double end = std::isnan(run.end_position) ? L : run.end_position;
  if (!(end > run.start_position && end <= L)) {
    fail("run.end_m", format_value(end),
         fmt::format("must lie after start_m ({} m) and on the line (<= {} m)",
                     format_value(run.start_position), format_value(L)));
  }
  const double duration = (end - run.start_position) / run.speed;
  if (!(std::isfinite(run.time_step) && run.time_step > 0.0 && run.time_step <= duration)) {
    fail("run.time_step_s", format_value(run.time_step),
         fmt::format("must be > 0 and no longer than the run ({} s)", format_value(duration)));
  }
  const StepCheck check = check_step(modes, pantographs);
  if (run.time_step > check.max_stable_step) {
    // Suggest a round step below the limit.
    const double suggestion = std::pow(10.0, std::floor(std::log10(check.max_stable_step)));
    const double nice = check.max_stable_step >= 5 * suggestion   ? 5 * suggestion
                        : check.max_stable_step >= 2 * suggestion ? 2 * suggestion
                                                                  : suggestion;
    fail("run.time_step_s", format_value(run.time_step),
         fmt::format("too large for RK4: the fastest rate of the coupled system is {:.4g} 1/s, "
                     "stable steps are <= {:.4g} s; use for example time_step_s = {}",
                     check.max_rate, check.max_stable_step, format_value(nice)));
  }
  if (!(run.output_interval >= 0.0 && std::isfinite(run.output_interval))) {
    fail("run.output_interval_s", format_value(run.output_interval), "must be >= 0 (0 = every step)");
  }

  SimulationData d;
  d.length = L;
  d.speed = run.speed;
  d.start_position = run.start_position;
  d.time_step = run.time_step;
  d.num_steps = static_cast<long>(std::ceil(duration / run.time_step - 1e-9));
  if (d.num_steps > 500'000'000L) {
    fail("run.time_step_s", format_value(run.time_step),
         fmt::format("gives {} steps; at most 5e8 steps per run", d.num_steps));
  }
  if (run.output_interval > 0.0) {
    const double ratio = run.output_interval / run.time_step;
    d.output_stride = std::max(1L, std::lround(ratio));
    if (std::abs(ratio - static_cast<double>(d.output_stride)) > 1e-6 * ratio) {
      fail("run.output_interval_s", format_value(run.output_interval),
           fmt::format("must be a whole multiple of time_step_s ({} s)", format_value(run.time_step)));
    }
  }
  const double t_end = static_cast<double>(d.num_steps) * run.time_step;

  // Snapshots: explicit times plus every snapshot_interval from t = 0.
  std::vector<double> snapshot_times = run.snapshot_times;
  for (size_t i = 0; i < snapshot_times.size(); ++i) {
    const double t = snapshot_times[i];
    if (!(t >= 0.0 && t <= t_end)) {
      fail(fmt::format("run.snapshot_times_s[{}]", i), format_value(t),
           fmt::format("must lie within the run, 0..{} s", format_value(t_end)));
    }
  }
  if (!(run.snapshot_interval >= 0.0 && std::isfinite(run.snapshot_interval))) {
    fail("run.snapshot_interval_s", format_value(run.snapshot_interval), "must be >= 0 (0 = none)");
  }
  if (run.snapshot_interval > 0.0) {
    const long count = static_cast<long>(std::floor(t_end / run.snapshot_interval + 1e-9));
    if (count > 100000) {
      fail("run.snapshot_interval_s", format_value(run.snapshot_interval), "gives more than 100000 snapshots");
    }
    for (long k = 0; k <= count; ++k) snapshot_times.push_back(static_cast<double>(k) * run.snapshot_interval);
  }
  for (double t : snapshot_times) d.snapshot_steps.push_back(std::lround(t / run.time_step));
  std::sort(d.snapshot_steps.begin(), d.snapshot_steps.end());
  d.snapshot_steps.erase(std::unique(d.snapshot_steps.begin(), d.snapshot_steps.end()), d.snapshot_steps.end());
  if (run.snapshot_points < 0 || run.snapshot_points > 1000000) {
    fail("run.snapshot_points", std::to_string(run.snapshot_points), "must be in 0..1000000 (0 = one per metre)");
  }
  const int num_points = run.snapshot_points > 0 ? run.snapshot_points
                                                 : static_cast<int>(std::floor(L)) + 1;

  // Statistics window: by position or by time, inside the run.
  const StatisticsWindow& w = run.window;
  const bool by_x = !std::isnan(w.x_min) || !std::isnan(w.x_max);
  const bool by_t = !std::isnan(w.t_min) || !std::isnan(w.t_max);
  if (by_x && by_t) fail("run.window", "", "give the window by position (x_min_m, x_max_m) or by time (t_min_s, t_max_s), not both");
  if (by_x) {
    const double lo = std::isnan(w.x_min) ? run.start_position : w.x_min;
    const double hi = std::isnan(w.x_max) ? end : w.x_max;
    if (!(lo >= 0.0 && lo < end)) fail("run.window.x_min_m", format_value(lo), fmt::format("must lie within the run, 0..{} m", format_value(end)));
    if (!(hi > lo && hi <= L)) fail("run.window.x_max_m", format_value(hi), fmt::format("must lie after x_min_m ({} m) and on the line (<= {} m)", format_value(lo), format_value(L)));
  }
  if (by_t) {
    const double lo = std::isnan(w.t_min) ? 0.0 : w.t_min;
    const double hi = std::isnan(w.t_max) ? t_end : w.t_max;
    if (!(lo >= 0.0 && lo < t_end)) fail("run.window.t_min_s", format_value(lo), fmt::format("must lie within the run, 0..{} s", format_value(t_end)));
    if (!(hi > lo && hi <= t_end + 1e-12)) fail("run.window.t_max_s", format_value(hi), fmt::format("must lie after t_min_s and within the run (<= {} s)", format_value(t_end)));
  }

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
      const double x = num_points > 1 ? L * k / (num_points - 1) : 0.0;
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
    const MovingPantograph& mp = pantographs[static_cast<size_t>(p)];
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
    r.pantographs.push_back(std::move(h));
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
