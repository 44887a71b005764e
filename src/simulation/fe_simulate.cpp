// Time integration of the pantograph - FE catenary system (docs/fe-model.md, "Dynamics").
//
// Wire (HHT-alpha, Hilber-Hughes-Taylor 1977; alpha = 0 is Newmark average acceleration):
//   M a1 + (1+alpha) r(u1, v1) - alpha r(u0, v0) = (1+alpha) f1 - alpha f0,
//   u1 = u0 + dt v0 + dt^2 ((1/2 - beta) a0 + beta a1),  v1 = v0 + dt ((1 - gamma) a0 + gamma a1),
//   r(u, v) = C v + K0 u + sum_d c_d(u) g_d (K0: every dropper taut; c_d: the slack correction),
// so that with the predictors up, vp the step solves S a1 = rhs with
//   S = M + (1+alpha) (gamma dt C + beta dt^2 (K0 + sum_slack (kc - k) g g^T)).
// Pantographs: trapezoidal rule on their first-order state; the contact forces f1 = sum_p F_p n_p
// enter through the local responses s_p = S^{-1} n_p, so the coupled unknowns are only the
// pantograph states and forces (Newton, finite-difference Jacobian).

#include "pantosim/simulation/fe_simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pantosim/error.hpp"
#include "pantosim/simulation/run_plan.hpp"
#include "../simd/kernels.hpp"

namespace pantosim {
namespace {

constexpr double kLocalTolerance = 1e-14;  // relative truncation of the local responses
constexpr long kStiffnessResync = 256;      // steps between exact products K0 up, K0 vp


double at(const Eigen::VectorXd& x, int dof) { return dof < 0 ? 0.0 : x(dof); }

// y = M x for the mass matrix (diagonal when lumped).
void mass_times(const FeSimulationData& d, const double* x, double* y) {
  if (d.lumped) {
    const double* m = d.mass.diagonal_entries().data();
    for (int i = 0; i < d.mass.size(); ++i) y[i] = m[i] * x[i];
  } else {
    d.mass.multiply(x, y);
  }
}

// The contact point of pantograph p at position x: the contact wire under it (the lowest one
// where several overlap, by the predicted displacement `u`, stored), its element and shape
// functions.
void locate_contact(const FeModel& model, const FeSimulationData& d, const Eigen::VectorXd& u, double x,
                    double reference, FeContactPoint& c) {
  const Eigen::VectorXd& static_displacement = d.static_displacement;
  c.wire = -1;
  double lowest = std::numeric_limits<double>::infinity();
  for (int w : model.contact_wires) {
    const FeWireMesh& mesh = model.wires[static_cast<size_t>(w)];
    if (x < mesh.start || x > mesh.end) continue;
    const int k = model.element_at(w, x);
    const FeElement& e = model.elements[static_cast<size_t>(k)];
    const double xi = std::clamp((x - e.x0) / e.length, 0.0, 1.0);
    const std::array<double, 4> n = hermite_shape(xi, e.length);
    double y = 0.0;
    double ys = model.catenary.wires[static_cast<size_t>(w)].height;
    for (int j = 0; j < 4; ++j) {
      y += n[static_cast<size_t>(j)] * at(u, d.stored(e.dofs[static_cast<size_t>(j)]));
      ys += n[static_cast<size_t>(j)] * at(static_displacement, e.dofs[static_cast<size_t>(j)]);
    }
    if (ys + y < lowest) {
      lowest = ys + y;
      c.wire = w;
      c.element = k;
      c.dofs = e.dofs;
      for (int j = 0; j < 4; ++j) c.stored[static_cast<size_t>(j)] = d.stored(e.dofs[static_cast<size_t>(j)]);
      c.shape = n;
      c.static_offset = ys - reference;
    }
  }
  if (c.wire < 0) {
    // Off every contact wire: the pantograph runs against a rigid line at the height of the
    // anchored ends (as the modal method holds the wire at zero off the line).
    const int w = model.contact_wires.front();
    c.static_offset = model.catenary.wires[static_cast<size_t>(w)].height - reference;
    c.element = -1;
    c.dofs = {-1, -1, -1, -1};
    c.stored = {-1, -1, -1, -1};
    c.shape = {0.0, 0.0, 0.0, 0.0};
  }
}

// A stored vector at the contact point.
double contact_value(const FeContactPoint& c, const Eigen::VectorXd& x) {
  double s = 0.0;
  for (int j = 0; j < 4; ++j) s += c.shape[static_cast<size_t>(j)] * at(x, c.stored[static_cast<size_t>(j)]);
  return s;
}

// A vector in model DOF order (a local response) at the contact point.
double contact_response(const FeContactPoint& c, const Eigen::VectorXd& x) {
  double s = 0.0;
  for (int j = 0; j < 4; ++j) s += c.shape[static_cast<size_t>(j)] * at(x, c.dofs[static_cast<size_t>(j)]);
  return s;
}

// y = A x for stored x and y, through the model-order product of `matrix` (K0 by rows, or a
// consistent M).
template <class Matrix>
void stored_product(FeSimulationData& d, const Matrix& matrix, const double* x, double* y) {
  const int n = static_cast<int>(d.storage.size());
  for (int i = 0; i < n; ++i) d.natural_in(i) = x[d.storage[static_cast<size_t>(i)]];
  matrix.multiply(d.natural_in.data(), d.natural_out.data());
  for (int i = 0; i < n; ++i) y[d.storage[static_cast<size_t>(i)]] = d.natural_out(i);
}

// Dropper correction c_d(u) = f(e) - f(e0) - k (e - e0), e = e0 + u_upper - u_lower, for the
// state `slack` (f = kc e while slack, k e while taut).
double dropper_correction(const FeSimulationData& d, size_t i, const Eigen::VectorXd& u, bool slack) {
  const double delta = at(u, d.dropper_upper_stored[i]) - at(u, d.dropper_lower_stored[i]);
  const double e = d.dropper_e0[i] + delta;
  const double f = (slack ? d.dropper_kc[i] : d.dropper_k[i]) * e;
  return f - d.dropper_f0[i] - d.dropper_k[i] * delta;
}

// Update the solver of S for the droppers marked in trial_slack: each slack dropper adds
// (1+alpha) beta dt^2 (kc - k) g g^T to S0.
void update_solver(FeSimulationData& d) {
  const double c = (1.0 + d.alpha) * d.beta * d.time_step * d.time_step;
  for (size_t i = 0; i < d.slack.size(); ++i) {
    d.update_coefficient[i] = d.trial_slack[i] ? c * (d.dropper_kc[i] - d.dropper_k[i]) : 0.0;
  }
  if (!d.solver.set_updates(d.dropper_upper, d.dropper_lower, d.update_coefficient)) {
    throw SimulationError("the FE iteration matrix became singular with the slack droppers (check "
                          "the dropper and support stiffnesses)");
  }
  d.factored_slack = d.trial_slack;
  ++d.statistics.solver_updates;
}

// Record a history sample and any snapshot due at the current step.
void observe(const FeModel& model, const std::vector<MovingPantograph>& pantographs, FeSimulationData& d) {
  SimulationResult& r = d.result;
  const double t = d.time();
  const double leading = d.leading_position(t);
  if (d.step_index % d.output_stride == 0) {
    for (size_t p = 0; p < pantographs.size(); ++p) {
      PantographHistory& h = r.pantographs[p];
      const Pantograph& panto = *pantographs[p].dynamics;
      const std::span<const double> state(d.panto_state.data() + d.state_offset[p],
                                          static_cast<size_t>(panto.num_states()));
      record_sample(h, panto, state, t, leading - d.offsets(static_cast<Eigen::Index>(p)),
                    d.contact_force(static_cast<Eigen::Index>(p)),
                    d.wire_height(static_cast<Eigen::Index>(p)));
    }
    for (size_t j = 0; j < d.support_dof.size(); ++j) r.support_uplift[j].push_back(at(d.u, d.support_dof[j]));
  }
  while (d.next_snapshot < static_cast<long>(d.snapshot_steps.size()) &&
         d.snapshot_steps[static_cast<size_t>(d.next_snapshot)] == d.step_index) {
    WireSnapshot& s = r.snapshots[static_cast<size_t>(d.next_snapshot)];
    s.time = t;
    for (size_t p = 0; p < pantographs.size(); ++p) {
      s.pantograph_positions[p] = leading - d.offsets(static_cast<Eigen::Index>(p));
    }
    for (size_t w = 0; w < s.wire_displacement.size(); ++w) {
      for (size_t k = 0; k < s.wire_displacement[w].size(); ++k) {
        const int e = d.snapshot_element[w][k];
        double y = 0.0;
        if (e >= 0) {
          const FeElement& el = model.elements[static_cast<size_t>(e)];
          for (int j = 0; j < 4; ++j) y += d.snapshot_shape[w][k][static_cast<size_t>(j)] * at(d.u, d.stored(el.dofs[static_cast<size_t>(j)]));
        }
        s.wire_displacement[w][k] = y;
      }
    }
    ++d.next_snapshot;
  }
}

// Residual of the coupled contact equations at z = [states of every pantograph, then forces]:
//   R_x = x - x0 - dt/2 (rate0 + f(x, F)),  R_F = F - contact_force(x, height(F), velocity(F)),
// with the wire at the contact points affine in the forces through the compliance.
void contact_residual(const std::vector<MovingPantograph>& pantographs, const FeSimulationData& d,
                      const Eigen::VectorXd& z, Eigen::VectorXd& out, Eigen::VectorXd& rate_scratch) {
  const int P = static_cast<int>(pantographs.size());
  const int num_states = static_cast<int>(d.panto_state.size());
  const double dt = d.time_step;
  const double ch = (1.0 + d.alpha) * d.beta * dt * dt;
  const double cv = (1.0 + d.alpha) * d.gamma * dt;
  for (int p = 0; p < P; ++p) {
    const Pantograph& panto = *pantographs[static_cast<size_t>(p)].dynamics;
    const int off = d.state_offset[static_cast<size_t>(p)];
    const int ns = panto.num_states();
    const FeContactPoint& c = d.next_contact[static_cast<size_t>(p)];
    double coupling = 0.0;
    for (int q = 0; q < P; ++q) coupling += d.compliance(p, q) * z(num_states + q);
    const double height = c.static_offset + d.height0(p) + ch * coupling;
    const double velocity = d.velocity0(p) + cv * coupling;
    const std::span<const double> state(z.data() + off, static_cast<size_t>(ns));
    const double force = panto.contact_force(state, height, velocity);
    out(num_states + p) = z(num_states + p) - force;
    panto.derivative(state, z(num_states + p), std::span<double>(rate_scratch.data() + off, static_cast<size_t>(ns)));
    for (int k = 0; k < ns; ++k) {
      out(off + k) = z(off + k) - d.panto_state(off + k) -
                     0.5 * dt * (d.panto_rate(off + k) + rate_scratch(off + k));
    }
  }
}

// Dense solve J x = b in place (partial pivoting); J is overwritten. No allocation.
void gauss_solve(Eigen::MatrixXd& j, Eigen::VectorXd& b) {
  const Eigen::Index m = b.size();
  for (Eigen::Index k = 0; k < m; ++k) {
    Eigen::Index piv = k;
    for (Eigen::Index i = k + 1; i < m; ++i) {
      if (std::abs(j(i, k)) > std::abs(j(piv, k))) piv = i;
    }
    if (piv != k) {
      j.row(k).swap(j.row(piv));
      std::swap(b(k), b(piv));
    }
    const double pivot = j(k, k);
    if (pivot == 0.0) continue;
    for (Eigen::Index i = k + 1; i < m; ++i) {
      const double f = j(i, k) / pivot;
      if (f == 0.0) continue;
      for (Eigen::Index c = k; c < m; ++c) j(i, c) -= f * j(k, c);
      b(i) -= f * b(k);
    }
  }
  for (Eigen::Index k = m - 1; k >= 0; --k) {
    double s = b(k);
    for (Eigen::Index c = k + 1; c < m; ++c) s -= j(k, c) * b(c);
    b(k) = j(k, k) != 0.0 ? s / j(k, k) : 0.0;
  }
}

// Newton iterations on the contact unknowns; returns the iterations used (max + 1 if not
// converged). On exit d.z holds the solution.
int solve_contact(const std::vector<MovingPantograph>& pantographs, FeSimulationData& d) {
  const Eigen::Index m = d.z.size();
  Eigen::VectorXd& rates = d.scratch;  // only the first num_states entries are used
  for (int it = 1; it <= d.max_iterations; ++it) {
    contact_residual(pantographs, d, d.z, d.residual, rates);
    for (Eigen::Index k = 0; k < m; ++k) {
      const double h = 1e-7 * (1.0 + std::abs(d.z(k)));
      d.z_trial = d.z;
      d.z_trial(k) += h;
      contact_residual(pantographs, d, d.z_trial, d.residual_trial, rates);
      d.jacobian.col(k) = (d.residual_trial - d.residual) / h;
    }
    d.dz = -d.residual;
    gauss_solve(d.jacobian, d.dz);
    d.z += d.dz;
    bool converged = true;
    for (Eigen::Index k = 0; k < m; ++k) {
      if (std::abs(d.dz(k)) > 1e-11 * (1.0 + std::abs(d.z(k)))) converged = false;
    }
    if (converged) return it;
  }
  return d.max_iterations + 1;
}

}  // namespace

FeSimulationData prepare_fe_simulation(const FeModel& model, const FeStatics& statics,
                                       const std::vector<MovingPantograph>& pantographs,
                                       const RunConfig& run) {
  // The run checks of the modal method (validate_run), without its RK4 step limit (the FE
  // scheme is implicit).
  const CatenaryModel& cat = model.catenary;
  const RunPlan plan = validate_run(cat, run, pantographs.size());
  FeSimulationData d;
  static_cast<RunClock&>(d) = make_run_clock(run, plan);
  const double t_end = plan.end_time;
  const int num_points = static_cast<int>(plan.snapshot_positions.size());

  // Integrator constants.
  const FeSpec& fe = model.fe;
  d.alpha = fe.integrator == "hht" ? fe.alpha : 0.0;
  d.beta = (1.0 - d.alpha) * (1.0 - d.alpha) / 4.0;
  d.gamma = 0.5 - d.alpha;
  d.rayleigh_mass = fe.rayleigh_mass;
  d.rayleigh_stiffness = fe.rayleigh_stiffness;
  d.max_iterations = fe.max_iterations;
  d.lumped = fe.mass_matrix == "lumped";
  const double dt = run.time_step;
  d.static_displacement = statics.displacement;
  d.stiffness = fe_stiffness_with_droppers(model, statics);
  d.stiffness_rows = BandedRows(d.stiffness);
  d.mass = fe_mass_with_droppers(model, statics);
  // S0 = M + (1+alpha) gamma dt (aR M + bR K0) + (1+alpha) beta dt^2 K0.
  {
    const double cm = (1.0 + d.alpha) * d.gamma * dt * d.rayleigh_mass;
    const double ck = (1.0 + d.alpha) * (d.gamma * dt * d.rayleigh_stiffness + d.beta * dt * dt);
    d.iteration_base = BandedMatrix(d.mass.size(), d.mass.bandwidth());
    d.iteration_base.add_scaled(d.mass, 1.0 + cm);
    d.iteration_base.add_scaled(d.stiffness, ck);
  }

  const size_t D = model.droppers.size();
  for (size_t i = 0; i < D; ++i) {
    const FeDropper& fd = model.droppers[i];
    const FeDropperStatics& s = statics.droppers[i];
    d.dropper_upper.push_back(fd.upper_dof);
    d.dropper_lower.push_back(fd.lower_dof);
    d.dropper_k.push_back(s.stiffness);
    d.dropper_kc.push_back(fd.slack ? fd.compression_stiffness : s.stiffness);
    d.dropper_e0.push_back(s.elongation);
    d.dropper_f0.push_back(s.force);
    d.dropper_can_slack.push_back(fd.slack ? 1 : 0);
    d.slack.push_back(s.taut ? 0 : 1);
  }
  d.trial_slack = d.slack;
  if (!d.solver.factor(d.iteration_base)) {
    throw SimulationError("the FE iteration matrix is not positive definite (check the dropper "
                          "and support stiffnesses)");
  }
  ++d.statistics.factorizations;
  // The stored order of the state vectors: the solver's.
  const int n = model.num_dofs;
  const int stored_size = d.solver.storage_size();
  d.storage.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) d.storage[static_cast<size_t>(i)] = d.solver.storage_index(i);
  d.mass_diagonal = Eigen::VectorXd::Zero(stored_size);
  for (int i = 0; i < n; ++i) d.mass_diagonal(d.stored(i)) = d.mass.diagonal(i);
  d.natural_in = d.natural_out = Eigen::VectorXd::Zero(n);
  for (size_t i = 0; i < D; ++i) {
    d.dropper_upper_stored.push_back(d.stored(d.dropper_upper[i]));
    d.dropper_lower_stored.push_back(d.stored(d.dropper_lower[i]));
  }
  // Room for every dropper slack at once with long responses, so that fe_step() does not allocate.
  d.solver.reserve(static_cast<int>(D), 512L * static_cast<long>(D));
  d.update_coefficient.assign(D, 0.0);
  d.dropper_applied.assign(D, 0.0);
  update_solver(d);

  // Pantographs.
  const int P = static_cast<int>(pantographs.size());
  d.offsets.resize(P);
  int num_states = 0;
  for (int p = 0; p < P; ++p) {
    d.offsets(p) = pantographs[static_cast<size_t>(p)].offset;
    d.state_offset.push_back(num_states);
    num_states += pantographs[static_cast<size_t>(p)].dynamics->num_states();
  }
  d.panto_state = Eigen::VectorXd::Zero(num_states);
  d.panto_rate = Eigen::VectorXd::Zero(num_states);
  d.u = d.v = d.a = d.internal = d.stiffness_up = d.stiffness_vp = Eigen::VectorXd::Zero(stored_size);
  d.up = d.vp = d.rhs_base = d.rhs = Eigen::VectorXd::Zero(stored_size);
  d.work = Eigen::VectorXd::Zero(n);
  d.scratch = Eigen::VectorXd::Zero(std::max(n, num_states));
  d.response.assign(static_cast<size_t>(P), Eigen::VectorXd::Zero(n));
  d.response_first.assign(static_cast<size_t>(P), 0);
  d.response_last.assign(static_cast<size_t>(P), -1);
  d.contact.resize(static_cast<size_t>(P));
  d.next_contact.resize(static_cast<size_t>(P));
  d.contact_force = Eigen::VectorXd::Zero(P);
  d.wire_height = Eigen::VectorXd::Zero(P);
  d.z = d.z_trial = d.residual = d.residual_trial = d.dz = Eigen::VectorXd::Zero(num_states + P);
  d.jacobian = Eigen::MatrixXd::Zero(num_states + P, num_states + P);
  d.compliance = Eigen::MatrixXd::Zero(P, P);
  d.height0 = d.velocity0 = Eigen::VectorXd::Zero(P);
  for (int p = 0; p < P; ++p) {
    // Reference: the static contact-wire height where the pantograph starts (or the nearest end).
    const double x0 = run.start_position - d.offsets(p);
    int wire = model.contact_wires.front();
    for (int w : model.contact_wires) {
      const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
      if (x0 >= m.start && x0 <= m.end) {
        wire = w;
        break;
      }
    }
    const FeWireMesh& m = model.wires[static_cast<size_t>(wire)];
    d.reference_height.push_back(statics.height(model, wire, std::clamp(x0, m.start, m.end)));
    locate_contact(model, d, d.u, x0, d.reference_height.back(), d.contact[static_cast<size_t>(p)]);
    const Pantograph& panto = *pantographs[static_cast<size_t>(p)].dynamics;
    const int off = d.state_offset[static_cast<size_t>(p)];
    const std::span<double> state(d.panto_state.data() + off, static_cast<size_t>(panto.num_states()));
    panto.initial_state(state);
    const double force = panto.contact_force(state, d.contact[static_cast<size_t>(p)].static_offset, 0.0);
    d.contact_force(p) = force;
    panto.derivative(state, force, std::span<double>(d.panto_rate.data() + off, static_cast<size_t>(panto.num_states())));
  }
  // Consistent initial acceleration: M a = sum_p F_p n_p (the wire is at rest in statics).
  {
    bool loaded = false;
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);  // model order
    for (int p = 0; p < P; ++p) {
      const FeContactPoint& c = d.contact[static_cast<size_t>(p)];
      for (int j = 0; j < 4; ++j) {
        if (c.dofs[static_cast<size_t>(j)] >= 0) {
          a(c.dofs[static_cast<size_t>(j)]) += d.contact_force(p) * c.shape[static_cast<size_t>(j)];
          loaded = true;
        }
      }
    }
    if (loaded) {
      BandedLdlt mass_factor;
      if (!mass_factor.factor(d.mass)) throw SimulationError("the FE mass matrix is not positive definite");
      Eigen::VectorXd internal = a;  // f0, for r = f0 - M a0 below
      mass_factor.solve(a.data());
      Eigen::VectorXd ma(n);
      mass_times(d, a.data(), ma.data());
      internal -= ma;  // zero up to round-off: r(0) = 0 at statics
      d.set_natural(d.a, a);
      d.set_natural(d.internal, internal);
    }
  }

  // Output sampling.
  SimulationResult& r = d.result;
  r.time_step = dt;
  r.num_steps = d.num_steps;
  r.duration = t_end;
  for (const WireSpec& w : cat.wires) r.wire_names.push_back(w.name);
  r.snapshot_positions = plan.snapshot_positions;
  d.snapshot_element.assign(cat.wires.size(), std::vector<int>(static_cast<size_t>(num_points), -1));
  d.snapshot_shape.assign(cat.wires.size(), std::vector<std::array<double, 4>>(static_cast<size_t>(num_points)));
  for (int w = 0; w < cat.num_wires(); ++w) {
    const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    for (int k = 0; k < num_points; ++k) {
      const double x = r.snapshot_positions[static_cast<size_t>(k)];
      if (x < m.start || x > m.end) continue;
      const int e = model.element_at(w, x);
      const FeElement& el = model.elements[static_cast<size_t>(e)];
      d.snapshot_element[static_cast<size_t>(w)][static_cast<size_t>(k)] = e;
      d.snapshot_shape[static_cast<size_t>(w)][static_cast<size_t>(k)] =
          hermite_shape(std::clamp((x - el.x0) / el.length, 0.0, 1.0), el.length);
    }
  }
  const size_t num_samples = static_cast<size_t>(d.num_steps / d.output_stride + 1);
  for (int p = 0; p < P; ++p) {
    r.pantographs.push_back(make_history(pantographs[static_cast<size_t>(p)], num_samples));
  }
  for (int j = 1; j < cat.num_spans(); ++j) {
    const double x = cat.span_boundaries[static_cast<size_t>(j)];
    r.support_positions.push_back(x);
    int dof = -1;
    for (int w : model.contact_wires) {
      const int node = model.node_at(w, x);
      if (node >= 0) {
        dof = model.wires[static_cast<size_t>(w)].w_dof[static_cast<size_t>(node)];
        break;
      }
    }
    d.support_dof.push_back(d.stored(dof));
    r.support_uplift.emplace_back().reserve(num_samples);
  }
  r.snapshots.resize(d.snapshot_steps.size());
  for (WireSnapshot& s : r.snapshots) {
    s.pantograph_positions.resize(static_cast<size_t>(P));
    s.wire_displacement.assign(cat.wires.size(), std::vector<double>(static_cast<size_t>(num_points)));
  }
  observe(model, pantographs, d);
  return d;
}


Eigen::VectorXd FeSimulationData::natural(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(storage.size()));
  for (size_t i = 0; i < storage.size(); ++i) out(static_cast<Eigen::Index>(i)) = x(storage[i]);
  return out;
}

void FeSimulationData::set_natural(Eigen::VectorXd& x, const Eigen::VectorXd& values) const {
  for (size_t i = 0; i < storage.size(); ++i) x(storage[i]) = values(static_cast<Eigen::Index>(i));
}

void fe_step(const FeModel& model, const std::vector<MovingPantograph>& pantographs, FeSimulationData& d) {
  const int n = static_cast<int>(d.u.size());  // stored size
  const int P = static_cast<int>(pantographs.size());
  const int num_states = static_cast<int>(d.panto_state.size());
  const double dt = d.time_step;
  const double al = d.alpha;
  const double be = d.beta;
  const double ga = d.gamma;
  const double t1 = static_cast<double>(d.step_index + 1) * dt;
  double* u = d.u.data();
  double* v = d.v.data();
  double* a = d.a.data();
  double* up = d.up.data();
  double* vp = d.vp.data();
  double* rhs = d.rhs.data();
  double* base = d.rhs_base.data();

  // Predictors, and rhs_base = alpha r0 - (1+alpha) r(up, vp) - alpha f0 (+ (1+alpha) f1
  // through the responses), r(up, vp) = K0 (up + bR vp) + aR M vp, with K0 up and K0 vp from
  // the recursion (exact products at step 0 and every kStiffnessResync steps). The solve then
  // writes a1 into a (the acceleration at the start of the step is only needed by the predictor).
  const simd::Kernels& kernels = simd::simd_kernels();
  simd::StepPass sc{};
  sc.n = n;
  sc.dt = dt;
  sc.al = al;
  sc.cu = (0.5 - be) * dt * dt;
  sc.cvel = (1.0 - ga) * dt;
  sc.bR = d.rayleigh_stiffness;
  sc.aR = d.rayleigh_mass;
  sc.bu = be * dt * dt;
  sc.gv = ga * dt;
  sc.cm1 = 1.0 + (1.0 + al) * ga * dt * sc.aR;
  sc.inv_ck = 1.0 / ((1.0 + al) * (ga * dt * sc.bR + be * dt * dt));
  sc.c_up = sc.bu + dt * sc.gv + sc.cu;
  sc.c_vp = sc.gv + sc.cvel;
  sc.inv_1pal = 1.0 / (1.0 + al);
  sc.lumped = d.lumped;
  sc.u = u;
  sc.v = v;
  sc.a = a;
  sc.ku = d.stiffness_up.data();
  sc.kv = d.stiffness_vp.data();
  sc.r = d.internal.data();
  sc.up = up;
  sc.vp = vp;
  sc.base = base;
  double* a1 = a;  // where the solve writes a1
  if (d.lumped) sc.mass = d.mass_diagonal.data();
  if (!d.predicted) {
    if (d.step_index % kStiffnessResync == 0) {
      for (int i = 0; i < n; ++i) {
        up[i] = u[i] + dt * v[i] + sc.cu * a[i];
        vp[i] = v[i] + sc.cvel * a[i];
      }
      stored_product(d, d.stiffness_rows, up, sc.ku);
      stored_product(d, d.stiffness_rows, vp, sc.kv);
    }
    if (!d.lumped) {
      for (int i = 0; i < n; ++i) vp[i] = v[i] + sc.cvel * a[i];
      stored_product(d, d.mass, vp, rhs);
      sc.mass = rhs;
    }
    kernels.predict(sc);
  }
  d.predicted = false;
  if (al != 0.0) {
    for (int p = 0; p < P; ++p) {
      const FeContactPoint& c = d.contact[static_cast<size_t>(p)];
      for (int j = 0; j < 4; ++j) {
        const int dof = c.stored[static_cast<size_t>(j)];
        if (dof < 0) continue;
        base[dof] -= al * d.contact_force(p) * c.shape[static_cast<size_t>(j)];
      }
    }
  }
  // Contact points at the end of the step.
  const double leading = d.leading_position(t1);
  for (int p = 0; p < P; ++p) {
    locate_contact(model, d, d.up, leading - d.offsets(p),
                   d.reference_height[static_cast<size_t>(p)], d.next_contact[static_cast<size_t>(p)]);
  }

  const size_t D = d.slack.size();
  d.trial_slack = d.slack;
  if (d.trial_slack != d.factored_slack) update_solver(d);
  bool settled = false;
  // The slack corrections at the predictor go into rhs_base itself (the solve reads it); a
  // pass with other dropper states first takes the previous pass's back out.
  const auto apply_corrections = [&](double sign) {
    for (size_t k = 0; k < D; ++k) {
      const double c = d.dropper_applied[k];
      if (c == 0.0) continue;
      if (d.dropper_upper_stored[k] >= 0) base[d.dropper_upper_stored[k]] -= sign * c;
      if (d.dropper_lower_stored[k] >= 0) base[d.dropper_lower_stored[k]] += sign * c;
    }
  };
  for (int pass = 1; pass <= d.max_iterations; ++pass) {
    // Right-hand side with the slack corrections at the predictor, and the free solve.
    if (pass > 1) apply_corrections(-1.0);
    for (size_t k = 0; k < D; ++k) {
      d.dropper_applied[k] = (1.0 + al) * dropper_correction(d, k, d.up, d.trial_slack[k] != 0);
    }
    apply_corrections(1.0);
    d.solver.solve_stored(base, a1);
    ++d.statistics.solves;
    // Local responses to unit contact loads and the compliance between contact points.
    for (int p = 0; p < P; ++p) {
      const FeContactPoint& c = d.next_contact[static_cast<size_t>(p)];
      Eigen::VectorXd& s = d.response[static_cast<size_t>(p)];
      for (int i = d.response_first[static_cast<size_t>(p)]; i <= d.response_last[static_cast<size_t>(p)]; ++i) s(i) = 0.0;
      int idx[4];
      double val[4];
      int count = 0;
      for (int j = 0; j < 4; ++j) {
        if (c.dofs[static_cast<size_t>(j)] < 0) continue;
        idx[count] = c.dofs[static_cast<size_t>(j)];
        val[count] = c.shape[static_cast<size_t>(j)];
        ++count;
      }
      d.solver.solve_local(idx, val, count, kLocalTolerance, s.data(), d.work.data(),
                           d.response_first[static_cast<size_t>(p)], d.response_last[static_cast<size_t>(p)]);
      d.height0(p) = contact_value(c, d.up) + be * dt * dt * contact_value(c, d.a);
      d.velocity0(p) = contact_value(c, d.vp) + ga * dt * contact_value(c, d.a);
    }
    for (int p = 0; p < P; ++p) {
      for (int q = 0; q < P; ++q) {
        d.compliance(p, q) = contact_response(d.next_contact[static_cast<size_t>(p)], d.response[static_cast<size_t>(q)]);
      }
    }
    // Contact unknowns, from an explicit predictor.
    for (int k = 0; k < num_states; ++k) d.z(k) = d.panto_state(k) + dt * d.panto_rate(k);
    for (int p = 0; p < P; ++p) d.z(num_states + p) = d.contact_force(p);
    const int iterations = solve_contact(pantographs, d);
    d.statistics.newton_iterations += std::min(iterations, d.max_iterations);
    if (iterations > d.max_iterations) ++d.statistics.unconverged_steps;
    // Dropper states at the end of the step.
    bool changed = false;
    for (size_t k = 0; k < D; ++k) {
      if (!d.dropper_can_slack[k]) continue;
      double delta = 0.0;
      for (int side = 0; side < 2; ++side) {
        const int dof = side == 0 ? d.dropper_upper[k] : d.dropper_lower[k];
        if (dof < 0) continue;
        const int at_dof = side == 0 ? d.dropper_upper_stored[k] : d.dropper_lower_stored[k];
        double acc = a1[at_dof];
        for (int p = 0; p < P; ++p) acc += (1.0 + al) * d.z(num_states + p) * d.response[static_cast<size_t>(p)](dof);
        const double disp = up[at_dof] + be * dt * dt * acc;
        delta += side == 0 ? disp : -disp;
      }
      const unsigned char s = d.dropper_e0[k] + delta < 0.0 ? 1 : 0;
      if (s != d.trial_slack[k]) {
        d.trial_slack[k] = s;
        changed = true;
      }
    }
    if (!changed) {
      settled = true;
      break;
    }
    ++d.statistics.dropper_iterations;
    if (pass < d.max_iterations) update_solver(d);
  }
  if (!settled) {
    ++d.statistics.unconverged_steps;
    d.trial_slack = d.factored_slack;  // the last solve was made with the solver's states
  }

  // Accept: a1 = the free solution + (1+alpha) sum_p F_p s_p (in place), then the Newmark updates.
  for (int p = 0; p < P; ++p) {
    const double f = (1.0 + al) * d.z(num_states + p);
    const double* s = d.response[static_cast<size_t>(p)].data();
    for (int i = d.response_first[static_cast<size_t>(p)]; i <= d.response_last[static_cast<size_t>(p)]; ++i) {
      a1[d.storage[static_cast<size_t>(i)]] += f * s[i];
    }
  }
  // S0 a1 = rhs - (S - S0) a1: rhs_base (which holds the slack corrections of the last solve,
  // made with the solver's states) plus the contact loads, minus the slack droppers' change of
  // S. Then K0 a1 = (S0 a1 - (1 + cm) M a1) / ck advances K0 up and K0 vp to the next
  // predictors.
  const double slack_scale = (1.0 + al) * be * dt * dt;
  for (size_t k = 0; k < D; ++k) {
    if (!d.factored_slack[k]) continue;
    const int iu = d.dropper_upper_stored[k];
    const int il = d.dropper_lower_stored[k];
    const double change = slack_scale * (d.dropper_kc[k] - d.dropper_k[k]) *
                          ((iu >= 0 ? a1[iu] : 0.0) - (il >= 0 ? a1[il] : 0.0));
    if (iu >= 0) base[iu] -= change;
    if (il >= 0) base[il] += change;
  }
  for (int p = 0; p < P; ++p) {
    const FeContactPoint& c = d.next_contact[static_cast<size_t>(p)];
    for (int j = 0; j < 4; ++j) {
      const int dof = c.stored[static_cast<size_t>(j)];
      if (dof >= 0) base[dof] += (1.0 + al) * d.z(num_states + p) * c.shape[static_cast<size_t>(j)];
    }
  }
  if (!d.lumped) {
    stored_product(d, d.mass, a1, rhs);
    sc.mass = rhs;
  }
  // With a lumped mass the next step's predictors come out of the same pass, except before a
  // step that makes the K0 products exact again (it needs u, v, a first).
  const bool fuse = d.lumped && (d.step_index + 1) % kStiffnessResync != 0;
  const double finite = fuse ? kernels.correct_predict(sc) : kernels.correct(sc);
  d.predicted = fuse;
  double* r = d.internal.data();
  // HHT: the contact loads in r; a fused predictor saw r without them, so base gets alpha
  // times the change.
  const auto add_to_r = [&](int dof, double value) {
    r[dof] += value;
    if (fuse) base[dof] += al * value;
  };
  if (al != 0.0) {
    for (int p = 0; p < P; ++p) {
      const FeContactPoint& c0 = d.contact[static_cast<size_t>(p)];
      const FeContactPoint& c1 = d.next_contact[static_cast<size_t>(p)];
      for (int j = 0; j < 4; ++j) {
        if (c1.stored[static_cast<size_t>(j)] >= 0) add_to_r(c1.stored[static_cast<size_t>(j)], d.z(num_states + p) * c1.shape[static_cast<size_t>(j)]);
        if (c0.stored[static_cast<size_t>(j)] >= 0) {
          add_to_r(c0.stored[static_cast<size_t>(j)], -al / (1.0 + al) * d.contact_force(p) * c0.shape[static_cast<size_t>(j)]);
        }
      }
    }
  }
  d.slack = d.trial_slack;
  int num_slack = 0;
  for (size_t k = 0; k < D; ++k) num_slack += d.slack[k];
  d.statistics.max_slack = std::max(d.statistics.max_slack, num_slack);

  for (int k = 0; k < num_states; ++k) d.panto_state(k) = d.z(k);
  for (int p = 0; p < P; ++p) {
    const Pantograph& panto = *pantographs[static_cast<size_t>(p)].dynamics;
    const int off = d.state_offset[static_cast<size_t>(p)];
    const double force = d.z(num_states + p);
    d.contact_force(p) = force;
    panto.derivative(std::span<const double>(d.panto_state.data() + off, static_cast<size_t>(panto.num_states())),
                     force, std::span<double>(d.panto_rate.data() + off, static_cast<size_t>(panto.num_states())));
    d.contact[static_cast<size_t>(p)] = d.next_contact[static_cast<size_t>(p)];
    d.wire_height(p) = contact_value(d.contact[static_cast<size_t>(p)], d.u);
  }
  ++d.step_index;
  ++d.statistics.steps;
  if (!std::isfinite(finite + d.panto_state.sum())) {
    throw SimulationError(fmt::format(
        "the FE state became non-finite at t = {:.6g} s (step {}): an input is unphysical "
        "(check stiffnesses, masses and run.time_step_s)", d.time(), d.step_index));
  }
  observe(model, pantographs, d);
}

SimulationResult fe_simulate(const FeModel& model, const FeStatics& statics,
                             const std::vector<MovingPantograph>& pantographs, const RunConfig& run,
                             const ProgressCallback& progress, FeRunStatistics* statistics) {
  FeSimulationData d = prepare_fe_simulation(model, statics, pantographs, run);
  const long report_every = std::max(1L, d.num_steps / 100);
  while (!d.done()) {
    fe_step(model, pantographs, d);
    if (progress && d.step_index % report_every == 0) {
      progress(static_cast<double>(d.step_index) / static_cast<double>(d.num_steps));
    }
  }
  if (statistics != nullptr) *statistics = d.statistics;
  return std::move(d.result);
}

}  // namespace pantosim
