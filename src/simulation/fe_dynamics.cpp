// The finite-element wire of a run (docs/fe-model.md, "Dynamics"), in the phases the run loop's
// implicit scheme calls (simulation.cpp).
//
// Wire (HHT-alpha, Hilber-Hughes-Taylor 1977; alpha = 0 is Newmark average acceleration):
//   M a1 + (1+alpha) r(u1, v1) - alpha r(u0, v0) = (1+alpha) f1 - alpha f0,
//   u1 = u0 + dt v0 + dt^2 ((1/2 - beta) a0 + beta a1),  v1 = v0 + dt ((1 - gamma) a0 + gamma a1),
//   r(u, v) = C v + K0 u + sum_d c_d(u) g_d (K0: every dropper taut; c_d: the slack correction),
// so that with the predictors up, vp the step solves S a1 = rhs with
//   S = M + (1+alpha) (gamma dt C + beta dt^2 (K0 + sum_slack (kc - k) g g^T)).
// The contact forces f1 = sum_c F_c n_c enter through the local responses s_c = S^{-1} n_c,
// so that the run loop's contact solve has only the pantograph states and forces as unknowns.

#include "pantosim/simulation/fe_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "../simd/kernels.hpp"
#include "pantosim/error.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "pantosim/task_team.hpp"

namespace pantosim {
namespace {

constexpr double kLocalTolerance = 1e-14;  // relative truncation of the local responses
constexpr long kStiffnessResync = 256;     // steps between exact products (FeData::linear_force)

double at(const Eigen::VectorXd& x, int dof) { return dof < 0 ? 0.0 : x(dof); }

// The velocity at the start of the step from the next predictor vp and the acceleration a
// while the state is held as predictors (FeDynamics::velocity(); vp = v + (1 - gamma) dt a).
inline double velocity_from_predictor(double vp, double a, double gamma, double dt) {
  return vp - (1.0 - gamma) * dt * a;
}

// sum_j N_j value(index_j) over the contact point's shape functions, skipping fixed DOFs (-1).
template <class Value>
double contact_sum(const FeContactPoint& c, const std::array<int, 4>& index, Value value) {
  double s = 0.0;
  for (int j = 0; j < 4; ++j) {
    const int i = index[static_cast<size_t>(j)];
    if (i >= 0) s += c.shape[static_cast<size_t>(j)] * value(i);
  }
  return s;
}

// A stored vector at the contact point.
double contact_value(const FeContactPoint& c, const Eigen::VectorXd& x) {
  return contact_sum(c, c.stored, [&](int i) { return x(i); });
}

// A vector in model DOF order (a local response) at the contact point.
double contact_response(const FeContactPoint& c, const Eigen::VectorXd& x) {
  return contact_sum(c, c.dofs, [&](int i) { return x(i); });
}

// Dropper correction c_d(u) = f(e) - f(e0) - k (e - e0), e = e0 + u_upper - u_lower, for the
// state `slack` (f = kc e while slack, k e while taut).
double dropper_correction_at(const FeDynamics& m, size_t i, double delta, bool slack) {
  const double e = m.dropper_e0[i] + delta;
  const double f = (slack ? m.dropper_kc[i] : m.dropper_k[i]) * e;
  return f - m.dropper_f0[i] - m.dropper_k[i] * delta;
}

double dropper_correction(const FeDynamics& m, size_t i, const Eigen::VectorXd& u, bool slack) {
  return dropper_correction_at(
      m, i, at(u, m.dropper_upper_stored[i]) - at(u, m.dropper_lower_stored[i]), slack);
}

// The dampers' and slack droppers' share of the next right-hand side, which the vector passes
// leave out (their C v is the Rayleigh terms', their internal force the linear one): at each
// damper c (alpha v - (1+alpha) vp) (HHT's alpha r at the state FeDynamics::velocity() gives,
// the predictor's -(1+alpha) r(vp)), and alpha times the corrections of the droppers slack in
// `slack` at the state displacement() gives (their predictor part is solve_free()'s, which
// depends on the pass's dropper states).
void add_sparse_forces(const FeDynamics& m, FeData& d, const std::vector<unsigned char>& slack) {
  double* base = d.rhs_base.data();
  const double* vp = d.vp.data();
  // FeDynamics::velocity() in the loop (no call per damper).
  const bool stored = d.state_stored;
  const double* v = d.v.data();
  const double* a = d.a.data();
  for (size_t k = 0; k < m.damper_stored.size(); ++k) {
    const int i = m.damper_stored[k];
    const double vi = stored ? v[i] : velocity_from_predictor(vp[i], a[i], m.gamma, m.time_step);
    base[i] += m.damper_coefficient[k] * (m.alpha * vi - (1.0 + m.alpha) * vp[i]);
  }
  if (m.alpha == 0.0) return;
  for (size_t k = 0; k < slack.size(); ++k) {
    if (!slack[k]) continue;
    const int iu = m.dropper_upper_stored[k];
    const int il = m.dropper_lower_stored[k];
    const double delta =
        (iu >= 0 ? m.displacement(d, iu) : 0.0) - (il >= 0 ? m.displacement(d, il) : 0.0);
    const double c = m.alpha * dropper_correction_at(m, k, delta, true);
    if (iu >= 0) base[iu] += c;
    if (il >= 0) base[il] -= c;
  }
}

// y = M x in the stored order (the diagonal when lumped), a consistent M's product shared by
// `team` when there is one.
void stored_mass_times(const FeDynamics& m, const double* x, double* y, TaskTeam* team) {
  if (m.lumped) {
    const double* diag = m.mass_diagonal.data();
    for (Eigen::Index i = 0; i < m.mass_diagonal.size(); ++i) y[i] = diag[i] * x[i];
  } else {
    m.mass_product.multiply(x, y, team);
  }
}

// Update the solver of S for the droppers marked in trial_slack: each slack dropper adds
// (1+alpha) beta dt^2 (kc - k) g g^T to S0.
void update_solver(const FeDynamics& m, FeData& d, RunStatistics& statistics) {
  const double c = (1.0 + m.alpha) * m.beta * m.time_step * m.time_step;
  for (size_t i = 0; i < d.slack.size(); ++i) {
    d.update_coefficient[i] = d.trial_slack[i] ? c * (m.dropper_kc[i] - m.dropper_k[i]) : 0.0;
  }
  if (!d.solver.set_updates(m.dropper_upper, m.dropper_lower, d.update_coefficient)) {
    throw SimulationError(
        "the FE iteration matrix became singular with the slack droppers (check "
        "the dropper and support stiffnesses)");
  }
  d.factored_slack = d.trial_slack;
  ++statistics.solver_updates;
}

// The constants of the two vector passes of a step (predict and correct, simd/kernels.hpp).
simd::StepPass step_pass(const FeDynamics& m, FeData& d) {
  const double dt = m.time_step;
  const double al = m.alpha;
  const double be = m.beta;
  const double ga = m.gamma;
  simd::StepPass sc{};
  sc.n = static_cast<int>(d.u.size());
  sc.dt = dt;
  sc.al = al;
  sc.cu = (0.5 - be) * dt * dt;
  sc.cvel = (1.0 - ga) * dt;
  sc.bR = m.rayleigh_stiffness;
  sc.aR = m.rayleigh_mass;
  sc.bu = be * dt * dt;
  sc.gv = ga * dt;
  sc.cm1 = 1.0 + (1.0 + al) * ga * dt * sc.aR;
  sc.inv_ck = 1.0 / ((1.0 + al) * (ga * dt * sc.bR + be * dt * dt));
  sc.c_up = sc.bu + dt * sc.gv + sc.cu;
  sc.c_vp = sc.gv + sc.cvel;
  sc.cw = sc.c_up + sc.bR * sc.c_vp;
  sc.cmw = sc.aR * sc.c_vp;
  sc.cr = dt * sc.gv + sc.cu + sc.bR * sc.cvel;
  sc.cmr = sc.aR * sc.cvel;
  sc.lumped = m.lumped;
  sc.u = d.u.data();
  sc.v = d.v.data();
  sc.a = d.a.data();
  sc.w = d.linear_force.data();
  sc.kv = d.stiffness_vp.data();
  sc.up = d.up.data();
  sc.vp = d.vp.data();
  sc.base = d.rhs_base.data();
  if (m.lumped) sc.mass = m.mass_diagonal.data();
  return sc;
}

// The contact point at x on the contact wire of `slot`: its element and shape functions;
// returns the static height minus `reference`.
double locate_on(const FeDynamics& m, double x, double reference, int slot, FeContactPoint& c) {
  const FeModel& model = m.line->model;
  const Eigen::VectorXd& static_displacement = m.static_displacement;
  const auto off = [&c]() {
    c.wire = -1;
    c.element = -1;
    c.dofs = {-1, -1, -1, -1};
    c.stored = {-1, -1, -1, -1};
    c.shape = {0.0, 0.0, 0.0, 0.0};
  };
  const int w = model.contact_wires[static_cast<size_t>(slot)];
  const FeWireMesh& mesh = model.wires[static_cast<size_t>(w)];
  if (x < mesh.start || x > mesh.end) {
    off();
    for (int other : model.contact_wires) {
      const FeWireMesh& om = model.wires[static_cast<size_t>(other)];
      if (x >= om.start && x <= om.end) return kAbsentHeight;  // another wire is there
    }
    if (slot != 0) return kAbsentHeight;
    // Off every contact wire: the pantograph runs against a rigid line at the height of the
    // nearest anchored end of the first contact wire.
    return model.datum(w, std::clamp(x, mesh.start, mesh.end)) - reference;
  }
  const int k = model.element_at(w, x);
  const FeElement& e = model.elements[static_cast<size_t>(k)];
  const double xi = std::clamp((x - e.x0) / e.length, 0.0, 1.0);
  const std::array<double, 4> n = hermite_shape(xi, e.length);
  double ys = model.datum(w, x);
  for (int j = 0; j < 4; ++j)
    ys += n[static_cast<size_t>(j)] * at(static_displacement, e.dofs[static_cast<size_t>(j)]);
  c.wire = w;
  c.element = k;
  c.dofs = e.dofs;
  for (int j = 0; j < 4; ++j)
    c.stored[static_cast<size_t>(j)] = m.stored(e.dofs[static_cast<size_t>(j)]);
  c.shape = n;
  return ys - reference;
}

}  // namespace

FeDynamics make_fe_dynamics(const FeLine& line, const IntegratorConfig& integrator,
                            double time_step, const std::vector<double>& snapshot_positions,
                            const std::vector<double>& support_positions, int threads) {
  const FeModel& model = line.model;
  const FeStatics& statics = line.statics;
  const CatenaryModel& cat = model.catenary;
  FeDynamics d;
  d.line = &line;

  // Integrator constants.
  const FeSpec& fe = model.fe;
  d.alpha = integrator.scheme == "hht" ? integrator.alpha : 0.0;
  d.beta = (1.0 - d.alpha) * (1.0 - d.alpha) / 4.0;
  d.gamma = 0.5 - d.alpha;
  d.rayleigh_mass = fe.rayleigh_mass;
  d.rayleigh_stiffness = fe.rayleigh_stiffness;
  d.max_iterations = integrator.max_iterations;
  d.lumped = fe.mass_matrix == "lumped";
  d.time_step = time_step;
  const double dt = time_step;
  d.static_displacement = statics.displacement;
  d.stiffness = fe_stiffness_with_droppers(model, statics);
  d.mass = fe_mass_with_droppers(model, statics);
  // S0 = M + (1+alpha) gamma dt (aR M + bR K0) + (1+alpha) beta dt^2 K0.
  {
    const double cm = (1.0 + d.alpha) * d.gamma * dt * d.rayleigh_mass;
    const double ck = (1.0 + d.alpha) * (d.gamma * dt * d.rayleigh_stiffness + d.beta * dt * dt);
    d.iteration_base = BandedMatrix(d.mass.size(), d.mass.bandwidth());
    d.iteration_base.add_scaled(d.mass, 1.0 + cm);
    d.iteration_base.add_scaled(d.stiffness, ck);
  }
  // Dampers to ground: C gains c e e^T at each damper's DOF, S0 (1+alpha) gamma dt c.
  for (const FeDamper& damper : model.dampers) {
    if (damper.dof < 0) continue;
    if (!(damper.coefficient >= 0.0) || !std::isfinite(damper.coefficient)) {
      throw SimulationError(fmt::format(
          "an FE damper at x = {} m has coefficient {} N s/m; it must be finite and >= 0",
          format_value(damper.position), format_value(damper.coefficient)));
    }
    d.iteration_base.add(damper.dof, damper.dof,
                         (1.0 + d.alpha) * d.gamma * dt * damper.coefficient);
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
    d.static_slack.push_back(s.taut ? 0 : 1);
  }
  if (!d.solver.factor(d.iteration_base, {}, threads >= 2 ? 2 : 1)) {
    throw SimulationError(
        "the FE iteration matrix is not positive definite (check the dropper "
        "and support stiffnesses)");
  }
  // The stored order of the state vectors: the solver's, in which the products are made too.
  d.stiffness_product = StoredBandedProduct(d.stiffness, d.solver.full_factor());
  if (!d.lumped) d.mass_product = StoredBandedProduct(d.mass, d.solver.full_factor());
  const int n = model.num_dofs;
  const int stored_size = d.solver.storage_size();
  d.storage.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) d.storage[static_cast<size_t>(i)] = d.solver.storage_index(i);
  d.mass_diagonal = Eigen::VectorXd::Zero(stored_size);
  for (int i = 0; i < n; ++i) d.mass_diagonal(d.stored(i)) = d.mass.diagonal(i);
  for (size_t i = 0; i < D; ++i) {
    d.dropper_upper_stored.push_back(d.stored(d.dropper_upper[i]));
    d.dropper_lower_stored.push_back(d.stored(d.dropper_lower[i]));
  }
  for (const FeDamper& damper : model.dampers) {
    if (damper.dof < 0) continue;
    d.damper_stored.push_back(d.stored(damper.dof));
    d.damper_coefficient.push_back(damper.coefficient);
  }

  // Output sampling.
  const size_t num_points = snapshot_positions.size();
  d.snapshot_element.assign(cat.wires.size(), std::vector<int>(num_points, -1));
  d.snapshot_shape.assign(cat.wires.size(), std::vector<std::array<double, 4>>(num_points));
  for (int w = 0; w < cat.num_wires(); ++w) {
    const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    for (size_t k = 0; k < num_points; ++k) {
      const double x = snapshot_positions[k];
      if (x < m.start || x > m.end) continue;
      const int e = model.element_at(w, x);
      const FeElement& el = model.elements[static_cast<size_t>(e)];
      d.snapshot_element[static_cast<size_t>(w)][k] = e;
      d.snapshot_shape[static_cast<size_t>(w)][k] =
          hermite_shape(std::clamp((x - el.x0) / el.length, 0.0, 1.0), el.length);
    }
  }
  for (double x : support_positions) {
    int dof = -1;
    for (int w : model.contact_wires) {
      const int node = model.node_at(w, x);
      if (node >= 0) {
        dof = model.wires[static_cast<size_t>(w)].w_dof[static_cast<size_t>(node)];
        break;
      }
    }
    d.support_dof.push_back(d.stored(dof));
  }
  return d;
}

Eigen::VectorXd FeDynamics::natural(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(storage.size()));
  for (size_t i = 0; i < storage.size(); ++i) out(static_cast<Eigen::Index>(i)) = x(storage[i]);
  return out;
}

void FeDynamics::set_natural(Eigen::VectorXd& x, const Eigen::VectorXd& values) const {
  for (size_t i = 0; i < storage.size(); ++i) x(storage[i]) = values(static_cast<Eigen::Index>(i));
}

FeData FeDynamics::make_data(int num_points, const std::vector<int>& slots) const {
  const int n = static_cast<int>(storage.size());
  const int stored_size = solver.storage_size();
  const size_t D = dropper_k.size();
  FeData d;
  d.u = d.v = d.a = d.internal = d.linear_force = d.stiffness_vp =
      Eigen::VectorXd::Zero(stored_size);
  d.up = d.vp = d.rhs_base = d.rhs = Eigen::VectorXd::Zero(stored_size);
  d.work = Eigen::VectorXd::Zero(n);
  d.slack = static_slack;
  d.trial_slack = d.slack;
  d.solver = solver;
  // Room for every dropper slack at once with long responses, so that stepping does not allocate.
  d.solver.reserve(static_cast<int>(D), 512L * static_cast<long>(D));
  d.update_coefficient.assign(D, 0.0);
  d.dropper_applied.assign(D, 0.0);
  d.response.assign(static_cast<size_t>(num_points), Eigen::VectorXd::Zero(n));
  d.response_first.assign(static_cast<size_t>(num_points), 0);
  d.response_last.assign(static_cast<size_t>(num_points), -1);
  // Two elements' DOFs per contact point (the one it is in and the last), each response with
  // room for a typical length, so that stepping does not allocate.
  d.unit_responses.resize(static_cast<size_t>(8 * std::max(num_points, 1)));
  for (FeData::UnitResponse& r : d.unit_responses) r.values.reserve(1024);
  d.unit_scratch = Eigen::VectorXd::Zero(n);
  d.contact.resize(static_cast<size_t>(num_points));
  d.next_contact.resize(static_cast<size_t>(num_points));
  d.slot = slots.empty() ? std::vector<int>(static_cast<size_t>(num_points), 0) : slots;
  return d;
}

double FeDynamics::reference_height(double x) const {
  // The static contact-wire height where the point starts (or at the nearest end).
  const FeModel& model = line->model;
  int wire = model.contact_wires.front();
  for (int w : model.contact_wires) {
    const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    if (x >= m.start && x <= m.end) {
      wire = w;
      break;
    }
  }
  const FeWireMesh& m = model.wires[static_cast<size_t>(wire)];
  return line->statics.height(model, wire, std::clamp(x, m.start, m.end));
}

int FeDynamics::reference_wire(double x) const {
  const FeModel& model = line->model;
  for (int w : model.contact_wires) {
    const FeWireMesh& m = model.wires[static_cast<size_t>(w)];
    if (x >= m.start && x <= m.end) return w;
  }
  return -1;
}

void FeDynamics::predict(FeData& d, std::span<const double> forces) const {
  // Predictors, and rhs_base = alpha r0 - (1+alpha) w - alpha f0 (+ (1+alpha) f1 through the
  // responses), w = r(up, vp) = K0 (up + bR vp) + aR M vp, from the recursion of the previous
  // step's fused pass; here, where that pass did not run (step 0, before every
  // kStiffnessResync-th step, after a window's move), from exact products. The solve then
  // writes a1 into a (the acceleration at the start of the step is only needed by the predictor).
  const int n = static_cast<int>(d.u.size());  // stored size
  const double dt = time_step;
  if (!d.predicted) {
    sync_state(d);
    const simd::StepPass sc = step_pass(*this, d);
    const double* u = d.u.data();
    const double* v = d.v.data();
    const double* a = d.a.data();
    double* r = d.internal.data();  // scratch: u + bR v
    double* up = d.up.data();
    double* vp = d.vp.data();
    double* w = d.linear_force.data();
    double* kv = d.stiffness_vp.data();
    double* base = d.rhs_base.data();
    double* mx = d.rhs.data();  // scratch: M vp, then M v
    for (int i = 0; i < n; ++i) {
      up[i] = u[i] + dt * v[i] + sc.cu * a[i];
      vp[i] = v[i] + sc.cvel * a[i];
    }
    stiffness_product.multiply(up, w, d.team);
    stiffness_product.multiply(vp, kv, d.team);
    stored_mass_times(*this, vp, mx, d.team);
    for (int i = 0; i < n; ++i) w[i] += rayleigh_stiffness * kv[i] + rayleigh_mass * mx[i];
    // HHT: alpha r0, the internal force at the current state; its linear part
    // K0 (u + bR v) + aR M v by products too (base as scratch).
    if (alpha != 0.0) {
      for (int i = 0; i < n; ++i) r[i] = u[i] + rayleigh_stiffness * v[i];
      stiffness_product.multiply(r, base, d.team);
      stored_mass_times(*this, v, mx, d.team);
      for (int i = 0; i < n; ++i) base[i] = alpha * (base[i] + rayleigh_mass * mx[i]);
    } else {
      std::fill(base, base + n, 0.0);
    }
    for (int i = 0; i < n; ++i) base[i] -= (1.0 + alpha) * w[i];
    add_sparse_forces(*this, d, d.slack);
  }
  d.predicted = false;
  if (alpha != 0.0) {
    double* base = d.rhs_base.data();
    for (size_t p = 0; p < d.contact.size(); ++p) {
      const FeContactPoint& c = d.contact[p];
      for (int j = 0; j < 4; ++j) {
        const int dof = c.stored[static_cast<size_t>(j)];
        if (dof < 0) continue;
        base[dof] -= alpha * forces[p] * c.shape[static_cast<size_t>(j)];
      }
    }
  }
}

double FeDynamics::locate(FeData& d, int point, double x, double reference) const {
  return locate_on(*this, x, reference, d.slot[static_cast<size_t>(point)],
                   d.next_contact[static_cast<size_t>(point)]);
}

double FeDynamics::locate_now(FeData& d, int point, double x, double reference) const {
  return locate_on(*this, x, reference, d.slot[static_cast<size_t>(point)],
                   d.contact[static_cast<size_t>(point)]);
}

void FeDynamics::begin_passes(FeData& d, RunStatistics& statistics) const {
  d.trial_slack = d.slack;
  if (d.trial_slack != d.factored_slack) update_solver(*this, d, statistics);
}

const FeData::UnitResponse& FeDynamics::unit_response(FeData& d, int dof) const {
  FeData::UnitResponse* oldest = &d.unit_responses.front();
  for (FeData::UnitResponse& r : d.unit_responses) {
    if (r.dof == dof) {
      r.used = d.unit_response_clock;
      return r;
    }
    if (r.used < oldest->used) oldest = &r;
  }
  FeData::UnitResponse& r = *oldest;
  int first = 0;
  int last = -1;
  double* out = d.unit_scratch.data();
  d.solver.base_response(dof, kLocalTolerance, out, d.work.data(), first, last);
  r.dof = dof;
  r.first = first;
  r.used = d.unit_response_clock;
  r.values.assign(out + first, out + last + 1);
  std::fill(out + first, out + last + 1, 0.0);
  return r;
}

void FeDynamics::solve_free(FeData& d, int pass, std::span<double> height0,
                            std::span<double> velocity0, Eigen::MatrixXd& compliance,
                            RunStatistics& statistics) const {
  const double dt = time_step;
  double* base = d.rhs_base.data();
  const size_t D = d.slack.size();
  // The slack corrections at the predictor go into rhs_base itself (the solve reads it); a
  // pass with other dropper states first takes the previous pass's back out.
  const auto apply_corrections = [&](double sign) {
    for (size_t k = 0; k < D; ++k) {
      const double c = d.dropper_applied[k];
      if (c == 0.0) continue;
      if (dropper_upper_stored[k] >= 0) base[dropper_upper_stored[k]] -= sign * c;
      if (dropper_lower_stored[k] >= 0) base[dropper_lower_stored[k]] += sign * c;
    }
  };
  // Right-hand side with the slack corrections at the predictor, and the free solve.
  if (pass > 1) apply_corrections(-1.0);
  for (size_t k = 0; k < D; ++k) {
    d.dropper_applied[k] =
        (1.0 + alpha) * dropper_correction(*this, k, d.up, d.trial_slack[k] != 0);
  }
  apply_corrections(1.0);
  // The local responses to unit contact loads (model order, in their own vectors) while the
  // full solve runs: with a team, in the time the other thread takes for its part.
  const int P = static_cast<int>(d.next_contact.size());
  const auto responses = [&] {
    ++d.unit_response_clock;
    for (int p = 0; p < P; ++p) {
      const FeContactPoint& c = d.next_contact[static_cast<size_t>(p)];
      Eigen::VectorXd& s = d.response[static_cast<size_t>(p)];
      int& first = d.response_first[static_cast<size_t>(p)];
      int& last = d.response_last[static_cast<size_t>(p)];
      for (int i = first; i <= last; ++i) s(i) = 0.0;
      first = static_cast<int>(s.size());
      last = -1;
      for (int j = 0; j < 4; ++j) {
        const int dof = c.dofs[static_cast<size_t>(j)];
        if (dof < 0) continue;
        const FeData::UnitResponse& r = unit_response(d, dof);
        const double shape = c.shape[static_cast<size_t>(j)];
        const int len = static_cast<int>(r.values.size());
        for (int i = 0; i < len; ++i) s(r.first + i) += shape * r.values[static_cast<size_t>(i)];
        if (len > 0) {
          first = std::min(first, r.first);
          last = std::max(last, r.first + len - 1);
        }
      }
      if (last < first) {
        first = 0;
        last = -1;
      }
      d.solver.correct_local(s.data(), first, last);
    }
  };
  const Alongside alongside = Alongside::of(responses);
  d.solver.solve_stored(base, d.a.data(), d.team, &alongside);
  ++statistics.solves;
  // The wire's motion at the contact points without contact forces, and the compliance
  // between them.
  for (int p = 0; p < P; ++p) {
    const FeContactPoint& c = d.next_contact[static_cast<size_t>(p)];
    height0[static_cast<size_t>(p)] =
        contact_value(c, d.up) + beta * dt * dt * contact_value(c, d.a);
    velocity0[static_cast<size_t>(p)] = contact_value(c, d.vp) + gamma * dt * contact_value(c, d.a);
  }
  for (int p = 0; p < P; ++p) {
    for (int q = 0; q < P; ++q) {
      compliance(p, q) = contact_response(d.next_contact[static_cast<size_t>(p)],
                                          d.response[static_cast<size_t>(q)]);
    }
  }
}

bool FeDynamics::droppers_changed(FeData& d, std::span<const double> forces, bool update,
                                  RunStatistics& statistics) const {
  // Dropper states at the end of the step.
  const double dt = time_step;
  const size_t D = d.slack.size();
  const size_t P = d.next_contact.size();
  const double* a1 = d.a.data();
  const double* up = d.up.data();
  bool changed = false;
  for (size_t k = 0; k < D; ++k) {
    if (!dropper_can_slack[k]) continue;
    double delta = 0.0;
    for (int side = 0; side < 2; ++side) {
      const int dof = side == 0 ? dropper_upper[k] : dropper_lower[k];
      if (dof < 0) continue;
      const int at_dof = side == 0 ? dropper_upper_stored[k] : dropper_lower_stored[k];
      double acc = a1[at_dof];
      // Each response is zero outside its range (solve_free() clears it there).
      for (size_t p = 0; p < P; ++p) {
        if (dof >= d.response_first[p] && dof <= d.response_last[p])
          acc += (1.0 + alpha) * forces[p] * d.response[p](dof);
      }
      const double disp = up[at_dof] + beta * dt * dt * acc;
      delta += side == 0 ? disp : -disp;
    }
    const unsigned char s = dropper_e0[k] + delta < 0.0 ? 1 : 0;
    if (s != d.trial_slack[k]) {
      d.trial_slack[k] = s;
      changed = true;
    }
  }
  if (changed) {
    ++statistics.dropper_iterations;
    if (update) update_solver(*this, d, statistics);
  }
  return changed;
}

void FeDynamics::end_passes(FeData& d, bool settled) const {
  if (!settled)
    d.trial_slack = d.factored_slack;  // the last solve was made with the solver's states
}

double FeDynamics::accept(FeData& d, long step, std::span<const double> forces,
                          RunStatistics& statistics) const {
  const double al = alpha;
  const double dt = time_step;
  const size_t P = d.next_contact.size();
  const size_t D = d.slack.size();
  double* a1 = d.a.data();
  double* base = d.rhs_base.data();
  simd::StepPass sc = step_pass(*this, d);
  // a1 = the free solution + (1+alpha) sum_c F_c s_c (in place), then the Newmark updates.
  for (size_t p = 0; p < P; ++p) {
    const double f = (1.0 + al) * forces[p];
    const double* s = d.response[p].data();
    for (int i = d.response_first[p]; i <= d.response_last[p]; ++i) {
      a1[storage[static_cast<size_t>(i)]] += f * s[i];
    }
  }
  // S0 a1 = rhs - (S - S0) a1: rhs_base (which holds the slack corrections of the last solve,
  // made with the solver's states) plus the contact loads, minus the slack droppers' change of
  // S. Then K0 a1 = (S0 a1 - (1 + cm) M a1) / ck advances the linear internal force w and
  // K0 vp to the next predictors.
  const double slack_scale = (1.0 + al) * beta * dt * dt;
  for (size_t k = 0; k < D; ++k) {
    if (!d.factored_slack[k]) continue;
    const int iu = dropper_upper_stored[k];
    const int il = dropper_lower_stored[k];
    const double change = slack_scale * (dropper_kc[k] - dropper_k[k]) *
                          ((iu >= 0 ? a1[iu] : 0.0) - (il >= 0 ? a1[il] : 0.0));
    if (iu >= 0) base[iu] -= change;
    if (il >= 0) base[il] += change;
  }
  for (size_t p = 0; p < P; ++p) {
    const FeContactPoint& c = d.next_contact[p];
    for (int j = 0; j < 4; ++j) {
      const int dof = c.stored[static_cast<size_t>(j)];
      if (dof >= 0) base[dof] += (1.0 + al) * forces[p] * c.shape[static_cast<size_t>(j)];
    }
  }
  // The dampers' part of S a1, (1+alpha) gamma dt c a1, is not in (1 + cm) M + ck K0 either.
  const double damper_scale = (1.0 + al) * gamma * dt;
  for (size_t k = 0; k < damper_stored.size(); ++k) {
    const int i = damper_stored[k];
    base[i] -= damper_scale * damper_coefficient[k] * a1[i];
  }
  if (!lumped) {
    mass_product.multiply(a1, d.rhs.data(), d.team);
    sc.mass = d.rhs.data();
  }
  // The next step's predictors come out of the same pass, except before a step that makes the
  // products exact again (it needs u, v, a first).
  const simd::Kernels& kernels = simd::simd_kernels();
  const bool fuse = (step + 1) % kStiffnessResync != 0;
  // With a team, each member takes one group of the solver's lanes (the last also the
  // separators): the pass is entry by entry, so the split changes no result.
  double finite = 0.0;
  const BandedPartitionedLdlt& layout = d.solver.full_factor();
  const int threads = layout.groups();
  if (TaskTeam::shares(d.team, threads)) {
    double part[2] = {0.0, 0.0};
    const auto pass = [&](int member) {
      if (member >= threads) return;
      const int begin = layout.group_begin(member);
      const int end = member == threads - 1 ? sc.n : layout.group_begin(member + 1);
      simd::StepPass range = sc;
      range.n = end - begin;
      for (double** v :
           {&range.u, &range.v, &range.a, &range.w, &range.kv, &range.up, &range.vp, &range.base})
        *v += begin;
      range.mass += begin;
      part[member] = fuse ? kernels.correct_predict(range) : kernels.correct(range);
    };
    d.team->run(pass);
    finite = part[0] + part[1];
  } else {
    finite = fuse ? kernels.correct_predict(sc) : kernels.correct(sc);
  }
  d.predicted = fuse;
  d.state_stored = !fuse;
  if (fuse) add_sparse_forces(*this, d, d.factored_slack);  // the pass gave the linear part
  d.slack = d.trial_slack;
  int num_slack = 0;
  for (size_t k = 0; k < D; ++k) num_slack += d.slack[k];
  statistics.max_slack = std::max(statistics.max_slack, num_slack);
  for (size_t p = 0; p < P; ++p) d.contact[p] = d.next_contact[p];
  return finite;
}

void FeDynamics::start(FeData& d, std::span<const double> forces) const {
  // Consistent initial acceleration: M a = sum_c F_c n_c (the wire is at rest in statics).
  const int n = static_cast<int>(storage.size());
  bool loaded = false;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n);  // model order
  for (size_t p = 0; p < d.contact.size(); ++p) {
    const FeContactPoint& c = d.contact[p];
    for (int j = 0; j < 4; ++j) {
      if (c.dofs[static_cast<size_t>(j)] >= 0) {
        a(c.dofs[static_cast<size_t>(j)]) += forces[p] * c.shape[static_cast<size_t>(j)];
        loaded = true;
      }
    }
  }
  if (!loaded) return;
  BandedLdlt mass_factor;
  if (!mass_factor.factor(mass))
    throw SimulationError("the FE mass matrix is not positive definite");
  mass_factor.solve(a.data());
  set_natural(d.a, a);
}

FeData FeDynamics::carry_over(const FeDynamics& from, FeData& old) const {
  from.sync_state(old);
  FeData d = make_data(static_cast<int>(old.contact.size()), old.slot);
  const int shift = line->first_dof - from.line->first_dof;  // new DOF i is old DOF i + shift
  const int n_old = static_cast<int>(from.storage.size());
  for (size_t i = 0; i < storage.size(); ++i) {
    const int j = static_cast<int>(i) + shift;
    if (j < 0 || j >= n_old) continue;
    const int to = storage[i];
    const int at = from.storage[static_cast<size_t>(j)];
    d.u(to) = old.u(at);
    d.v(to) = old.v(at);
    d.a(to) = old.a(at);
  }
  // Droppers by their index in the whole line (both lists ascending).
  const std::vector<int>& origin = line->dropper_origin;
  const std::vector<int>& old_origin = from.line->dropper_origin;
  size_t k_old = 0;
  for (size_t k = 0; k < origin.size() && k < d.slack.size(); ++k) {
    while (k_old < old_origin.size() && old_origin[k_old] < origin[k]) ++k_old;
    if (k_old < old_origin.size() && old_origin[k_old] == origin[k]) d.slack[k] = old.slack[k_old];
  }
  d.trial_slack = d.slack;
  d.factored_slack.clear();  // the next begin_passes() updates the solver for these states
  d.state_stored = true;
  d.predicted = false;  // the next predict() makes the products exact
  return d;
}

double FeDynamics::velocity(const FeData& d, int i) const {
  if (d.state_stored) return d.v(i);
  return velocity_from_predictor(d.vp(i), d.a(i), gamma, time_step);
}

double FeDynamics::displacement(const FeData& d, int i) const {
  if (d.state_stored) return d.u(i);
  const double dt = time_step;
  return d.up(i) - dt * velocity(d, i) - (0.5 - beta) * dt * dt * d.a(i);
}

void FeDynamics::sync_state(FeData& d) const {
  if (d.state_stored) return;
  for (Eigen::Index i = 0; i < d.u.size(); ++i) {
    const int k = static_cast<int>(i);
    const double v = velocity(d, k);
    d.u(i) = displacement(d, k);
    d.v(i) = v;
  }
  d.state_stored = true;
}

double FeDynamics::contact_displacement(const FeData& d, int point) const {
  const FeContactPoint& c = d.contact[static_cast<size_t>(point)];
  return contact_sum(c, c.stored, [&](int i) { return displacement(d, i); });
}

double FeDynamics::support_uplift(const FeData& d, int support) const {
  const int i = support_dof[static_cast<size_t>(support)];
  return i < 0 ? 0.0 : displacement(d, i);
}

void FeDynamics::wire_shape(const FeData& d, int wire, std::span<double> out) const {
  const FeModel& model = line->model;
  const auto& elements = snapshot_element[static_cast<size_t>(wire)];
  const auto& shapes = snapshot_shape[static_cast<size_t>(wire)];
  for (size_t k = 0; k < out.size(); ++k) {
    const int e = elements[k];
    double y = 0.0;
    if (e >= 0) {
      const FeElement& el = model.elements[static_cast<size_t>(e)];
      for (int j = 0; j < 4; ++j) {
        const int i = stored(el.dofs[static_cast<size_t>(j)]);
        if (i >= 0) y += shapes[k][static_cast<size_t>(j)] * displacement(d, i);
      }
    }
    out[k] = y;
  }
}

}  // namespace pantosim
