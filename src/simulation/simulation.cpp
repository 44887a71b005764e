// The run loop (simulation.hpp): time, pantograph states, the contact solution, recording,
// progress and the finite-state check, for every catenary method. The method's dynamics answer
// for the wire (modal_dynamics.cpp, fe_dynamics.cpp); the two schemes below couple them to the
// pantographs:
//  - explicit (modal): classical RK4 on [modal state, pantograph states] (thesis B.3), the
//    contact forces evaluated at every stage from the wire's motion at the strips;
//  - implicit (FE): the trapezoidal rule on the pantograph states, coupled to the wire's
//    implicit step through the contact forces: the wire's motion at the contact points is
//    affine in the forces (height0 + compliance F), so the coupled unknowns are only the
//    pantograph states and the forces (Newton, finite-difference Jacobian).

#include "pantosim/simulation/simulation.hpp"
#include "pantosim/task_team.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "../simd/kernels.hpp"
#include "pantosim/error.hpp"

namespace pantosim {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& valid) {
  throw InputError(key, value, valid);
}

/// The schemes of each method, and the default first.
IntegratorConfig check_integrator(const CatenaryLine& line, const IntegratorConfig& asked) {
  IntegratorConfig integrator = asked;
  const bool fe = line.is_fe();
  if (integrator.scheme.empty()) integrator.scheme = fe ? "hht" : "rk4";
  const std::string quoted = '"' + integrator.scheme + '"';
  if (!fe && integrator.scheme != "rk4") {
    fail("run.integrator.scheme", quoted,
         "must be \"rk4\" for catenary.method = \"modal\" (\"hht\" and \"newmark\" integrate "
         "the finite elements: catenary.method = \"fe\")");
  }
  if (fe && integrator.scheme != "hht" && integrator.scheme != "newmark") {
    fail("run.integrator.scheme", quoted,
         "must be \"hht\" (HHT-alpha) or \"newmark\" (average acceleration) for catenary.method = "
         "\"fe\" (\"rk4\" is the modal method's)");
  }
  if (!(integrator.alpha >= -1.0 / 3.0 && integrator.alpha <= 0.0)) {
    fail("run.integrator.alpha", format_value(integrator.alpha),
         "must be in [-1/3, 0] (HHT-alpha)");
  }
  if (integrator.max_iterations < 1 || integrator.max_iterations > 1000) {
    fail("run.integrator.max_iterations", std::to_string(integrator.max_iterations),
         "must be an integer in 1..1000");
  }
  return integrator;
}

/// The RK4 step limit of the modal method, as a run check.
TimeStepCheck rk4_step_check(const ModalBasis& modes,
                             const std::vector<MovingPantograph>& pantographs) {
  return [&modes, &pantographs](double time_step) {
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
  };
}

[[noreturn]] void non_finite(double t, long step) {
  throw SimulationError(fmt::format(
      "the state became non-finite at t = {:.6g} s (step {}): the step is too large for the "
      "model or an input is unphysical (check stiffnesses, masses and run.time_step_s)",
      t, step));
}

/// The state of pantograph p inside a state vector.
std::span<const double> pantograph_state(const RunModel& m, const Eigen::VectorXd& y, size_t p) {
  return {y.data() + m.contacts.state_offset[p], static_cast<size_t>(m.contacts.state_size[p])};
}
std::span<double> pantograph_state(const RunModel& m, Eigen::VectorXd& y, size_t p) {
  return {y.data() + m.contacts.state_offset[p], static_cast<size_t>(m.contacts.state_size[p])};
}

/// The contact forces of pantograph p's strips from the forces per contact point `forces`:
/// the points themselves with one contact wire, else each strip's sum over its contact wires
/// (into `sums`).
std::span<const double> strip_forces(const RunModel& m, const double* forces, size_t p,
                                     std::vector<double>& sums) {
  const int first = m.contacts.first_point[p];
  const int count = m.contacts.first_point[p + 1] - first;
  const int slots = m.contacts.num_slots;
  if (slots == 1) return {forces + first, static_cast<size_t>(count)};
  const int strips = count / slots;
  for (int k = 0; k < strips; ++k) {
    double f = 0.0;
    for (int j = 0; j < slots; ++j) f += forces[first + k * slots + j];
    sums[static_cast<size_t>(k)] = f;
  }
  return {sums.data(), static_cast<size_t>(strips)};
}

/// N, the total contact force of pantograph p.
double total_force(const RunModel& m, const RunData& d, size_t p) {
  const int first = m.contacts.first_point[p];
  const int last = m.contacts.first_point[p + 1];
  double force = d.contact_force(first);
  for (int c = first + 1; c < last; ++c) force += d.contact_force(c);
  return force;
}

/// The contact point of strip `strip` of pantograph p that stands for it in the histories: the
/// one carrying the most force, or while out of contact the first whose wire is under it.
int leading_point(const RunModel& m, const RunData& d, size_t p, int strip) {
  const int slots = m.contacts.num_slots;
  const int first = m.contacts.first_point[p] + strip * slots;
  if (slots == 1) return first;
  int best = -1;
  for (int j = 0; j < slots; ++j) {
    if (d.contact_force(first + j) > 0.0 &&
        (best < 0 || d.contact_force(first + j) > d.contact_force(best)))
      best = first + j;
  }
  if (best >= 0) return best;
  for (int j = 0; j < slots; ++j) {
    if (d.point_wire[static_cast<size_t>(first + j)] >= 0) return first + j;
  }
  return first;
}

/// m, the wire's displacement under pantograph p (the mean over its strips).
double mean_wire_height(const RunModel& m, const RunData& d, size_t p) {
  const int strips =
      (m.contacts.first_point[p + 1] - m.contacts.first_point[p]) / m.contacts.num_slots;
  if (strips == 1) return d.wire_height(leading_point(m, d, p, 0));
  double sum = 0.0;
  for (int k = 0; k < strips; ++k) sum += d.wire_height(leading_point(m, d, p, k));
  return sum / strips;
}

/// m, where contact point c is when the leading pantograph is at `leading`.
double point_position(const RunModel& m, double leading, int c) {
  return leading - m.contacts.offset[static_cast<size_t>(c)];
}

/// m, the surface offset of `wire` at x (irregularity), 0 off the wires.
double surface_at(const RunModel& m, int wire, double x) {
  if (!m.surface_offsets || wire < 0) return 0.0;
  return m.line->catenary().geometry[static_cast<size_t>(wire)].surface_offset(x);
}

// ---- recording -------------------------------------------------------------------------------

PantographHistory make_history(const RunModel& m, const MovingPantograph& mp, bool active,
                               size_t num_samples) {
  PantographHistory h;
  const Pantograph& panto = *mp.dynamics;
  h.name = mp.name;
  h.static_uplift = panto.static_uplift();
  h.uplift = mp.uplift;
  h.working_width = mp.working_width;
  for (int b = 0; b < panto.num_bodies(); ++b) h.body_names.push_back(panto.body_name(b));
  if (panto.num_strips() > 1) {
    for (int s = 0; s < panto.num_strips(); ++s) {
      h.strip_names.push_back(panto.strip_name(s));
      h.strip_static_force.push_back(panto.static_strip_force(s));
      h.strip_force.emplace_back().reserve(num_samples);
    }
  }
  if (active) h.actuator_force.reserve(num_samples);
  if (m.contacts.num_slots > 1) {
    for (int w : m.contact_wires) {
      h.wire_names.push_back(m.line->catenary().wires[static_cast<size_t>(w)].name);
      h.wire_force.emplace_back().reserve(num_samples);
    }
  }
  if (m.stagger) {
    for (int k = 0; k < panto.num_strips(); ++k)
      h.lateral_position.emplace_back().reserve(num_samples);
  }
  h.time.reserve(num_samples);
  h.position.reserve(num_samples);
  h.contact_force.reserve(num_samples);
  h.wire_height.reserve(num_samples);
  h.in_contact.reserve(num_samples);
  h.body_displacement.assign(static_cast<size_t>(mp.dynamics->num_bodies()), {});
  for (auto& b : h.body_displacement) b.reserve(num_samples);
  return h;
}

/// Record what falls on the current step: a history sample every output_stride steps, and any
/// snapshot due now. `support_uplift(j)` and `wire_shape(w, out)` ask the method.
template <class SupportUplift, class WireShape>
void record(const RunModel& m, RunData& d, const SupportUplift& support_uplift,
            const WireShape& wire_shape) {
  SimulationResult& r = d.result;
  const double t = run_time(m, d);
  const double leading = m.schedule.leading_position(t);
  const size_t P = m.pantographs.size();
  if (d.step_index % m.schedule.output_stride == 0) {
    for (size_t p = 0; p < P; ++p) {
      PantographHistory& h = r.pantographs[p];
      const Pantograph& panto = *m.pantographs[p].dynamics;
      const std::span<const double> state = pantograph_state(m, d.state, p);
      h.time.push_back(t);
      h.position.push_back(leading - m.pantographs[p].offset);
      const double force = total_force(m, d, p);
      h.contact_force.push_back(force);
      h.wire_height.push_back(mean_wire_height(m, d, p));
      h.in_contact.push_back(force > 0.0 ? 1 : 0);
      for (int b = 0; b < panto.num_bodies(); ++b) {
        h.body_displacement[static_cast<size_t>(b)].push_back(panto.body_displacement(state, b));
      }
      const int first = m.contacts.first_point[p];
      const int slots = m.contacts.num_slots;
      for (size_t s = 0; s < h.strip_force.size(); ++s) {
        double f = 0.0;
        for (int j = 0; j < slots; ++j)
          f += d.contact_force(first + static_cast<int>(s) * slots + j);
        h.strip_force[s].push_back(f);
      }
      if (slots > 1) {
        const int strips = (m.contacts.first_point[p + 1] - first) / slots;
        for (int j = 0; j < slots; ++j) {
          double f = 0.0;
          for (int k = 0; k < strips; ++k) f += d.contact_force(first + k * slots + j);
          h.wire_force[static_cast<size_t>(j)].push_back(f);
        }
      }
      for (size_t k = 0; k < h.lateral_position.size(); ++k) {
        const int c = leading_point(m, d, p, static_cast<int>(k));
        const int wire = d.point_wire[static_cast<size_t>(c)];
        const double x = point_position(m, leading, c);
        h.lateral_position[k].push_back(
            wire < 0 ? 0.0
                     : m.line->catenary().geometry[static_cast<size_t>(wire)].lateral_position(x));
      }
      if (m.actuators[p].active) h.actuator_force.push_back(d.actuators[p].force);
    }
    for (size_t j = 0; j < r.support_uplift.size(); ++j) {
      r.support_uplift[j].push_back(support_uplift(static_cast<int>(j)));
    }
  }
  while (d.next_snapshot < static_cast<long>(m.schedule.snapshot_steps.size()) &&
         m.schedule.snapshot_steps[static_cast<size_t>(d.next_snapshot)] == d.step_index) {
    WireSnapshot& s = r.snapshots[static_cast<size_t>(d.next_snapshot)];
    s.time = t;
    for (size_t p = 0; p < P; ++p) s.pantograph_positions[p] = leading - m.pantographs[p].offset;
    for (size_t w = 0; w < s.wire_displacement.size(); ++w) {
      wire_shape(static_cast<int>(w), std::span<double>(s.wire_displacement[w]));
    }
    ++d.next_snapshot;
  }
}

// ---- actuators (active pantographs) ----------------------------------------------------------

/// Set the actuator force of every active pantograph for the coming step: the force sensor's
/// low-pass, the controller's command at a control instant, the delay, the saturation and the
/// first-order lag (exact for a command held over the step). Returns true when an input force
/// changed (the pantograph rates at the current time must then be evaluated again).
bool drive_actuators(const RunModel& m, RunData& d) {
  bool changed = false;
  const double t = run_time(m, d);
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    const ActuatorPlan& plan = m.actuators[p];
    if (!plan.active) continue;
    ActuatorState& a = d.actuators[p];
    a.sensed_force += plan.sensor_gain * (total_force(m, d, p) - a.sensed_force);
    if (d.step_index % plan.control_every == 0) {
      const Pantograph& panto = *m.pantographs[p].dynamics;
      const std::span<const double> state = pantograph_state(m, d.state, p);
      const int head = panto.num_bodies() - 1;
      ControllerSensors sensors;
      sensors.time = t;
      sensors.position = m.schedule.leading_position(t) - m.pantographs[p].offset;
      sensors.speed = m.schedule.speed;
      sensors.frame_displacement = panto.body_displacement(state, 0);
      sensors.frame_velocity = panto.body_velocity(state, 0);
      sensors.head_displacement = panto.body_displacement(state, head);
      sensors.head_velocity = panto.body_velocity(state, head);
      sensors.contact_force = a.sensed_force;
      sensors.interval = static_cast<double>(plan.control_every) * m.schedule.time_step;
      const double command =
          std::clamp(a.controller->command(sensors), -plan.max_force, plan.max_force);
      if (a.pending.empty()) {
        a.demand = command;
      } else {  // the command issued delay_instants control instants ago arrives now
        a.demand = a.pending[static_cast<size_t>(a.next)];
        a.pending[static_cast<size_t>(a.next)] = command;
        a.next = (a.next + 1) % static_cast<long>(a.pending.size());
      }
    }
    a.force = a.demand + (a.force - a.demand) * plan.lag;
    double& input = plan.at_head ? d.inputs[p].head_force : d.inputs[p].frame_force;
    if (input != a.force) changed = true;
    input = a.force;
  }
  return changed;
}

// ---- explicit scheme (modal: RK4 on [modal state, pantograph states]) ---------------------

/// f(t, y) into dy: the wire's motion at every contact point, the contact forces, the
/// pantographs' and the wire's rates (thesis A.8 with B.5/B.6 forcing). `moved`: the points
/// are located at t and the wire's motion there for y is in ls.motion (ModalDynamics::stage).
void evaluate(const RunModel& m, const ModalDynamics& line, ModalScratch& ls, RunData& d, double t,
              const Eigen::VectorXd& y, Eigen::VectorXd& dy, bool moved = false) {
  const double leading = m.schedule.leading_position(t);
  const ContactLayout& cl = m.contacts;
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    const Pantograph& panto = *m.pantographs[p].dynamics;
    const std::span<const double> state = pantograph_state(m, y, p);
    for (int c = cl.first_point[p]; c < cl.first_point[p + 1]; ++c) {
      const double x = point_position(m, leading, c);
      double height = 0.0;
      double velocity = 0.0;
      if (moved) {
        height = ls.motion(2 * c);
        velocity = ls.motion(2 * c + 1);
      } else {
        line.locate(x, c, ls);
        line.contact_motion(y, c, ls, height, velocity);
      }
      const double surface =
          m.surface_offsets
              ? surface_at(m, x >= 0.0 && x <= line.length ? m.contact_wires.front() : -1, x) -
                    d.scratch.surface_reference(c)
              : 0.0;
      d.contact_force(c) =
          panto.contact_force(state, cl.strip[static_cast<size_t>(c)], height + surface, velocity);
      d.wire_height(c) = height;
    }
    panto.derivative(state, strip_forces(m, d.contact_force.data(), p, d.scratch.strip_forces),
                     d.inputs[p], pantograph_state(m, dy, p));
  }
  line.rate(y, ls, d.contact_force, dy);
}

/// k1 = f(t, state) (reused by the next step), then record.
void observe_explicit(const RunModel& m, const ModalDynamics& line, RunData& d) {
  ModalScratch& ls = std::get<ModalScratch>(d.line);
  const double t = run_time(m, d);
  evaluate(m, line, ls, d, t, d.state, d.scratch.k1);
  if (m.stagger) {
    const double leading = m.schedule.leading_position(t);
    for (int c = 0; c < m.contacts.num_points(); ++c) {
      const double x = point_position(m, leading, c);
      d.point_wire[static_cast<size_t>(c)] =
          x >= 0.0 && x <= line.length ? m.contact_wires.front() : -1;
    }
  }
  record(
      m, d, [&](int j) { return line.support_uplift(d.state, j); },
      [&](int w, std::span<double> out) { line.wire_shape(d.state, w, ls, out); });
}

void step_explicit(const RunModel& m, const ModalDynamics& line, RunData& d) {
  // Classical fourth-order Runge-Kutta (thesis B.3); k1 = f(t, y) was left by observe_explicit(),
  // unless an actuator force changed for this step.
  ModalScratch& ls = std::get<ModalScratch>(d.line);
  RunScratch& s = d.scratch;
  const double t = run_time(m, d);
  const double h = m.schedule.time_step;
  if (drive_actuators(m, d)) evaluate(m, line, ls, d, t, d.state, s.k1);
  // Each stage is formed with the wire's motion at the contact points (located first), in one
  // pass. The last stage at the next step's time as run_time() gives it (not t + h, which may
  // differ in the last bit): the points located there serve the next step's first stage too.
  const double t_mid = t + 0.5 * h;
  const double t_next = m.schedule.time(d.step_index + 1);
  const auto locate_at = [&](double time) {
    const double leading = m.schedule.leading_position(time);
    for (int c = 0; c < m.contacts.num_points(); ++c) {
      line.locate(point_position(m, leading, c), c, ls);
    }
  };
  locate_at(t_mid);
  line.stage(d.state, 0.5 * h, s.k1, s.stage, ls);
  evaluate(m, line, ls, d, t_mid, s.stage, s.k2, true);
  line.stage(d.state, 0.5 * h, s.k2, s.stage, ls);
  evaluate(m, line, ls, d, t_mid, s.stage, s.k3, true);
  locate_at(t_next);
  line.stage(d.state, h, s.k3, s.stage, ls);
  evaluate(m, line, ls, d, t_next, s.stage, s.k4, true);
  const int n = static_cast<int>(d.state.size());
  const double finite = simd::simd_kernels().rk4_update(n, h / 6.0, s.k1.data(), s.k2.data(),
                                                        s.k3.data(), s.k4.data(), d.state.data());
  ++d.step_index;
  ++d.statistics.steps;
  if (finite != 0.0) non_finite(run_time(m, d), d.step_index);
  observe_explicit(m, line, d);
}

// ---- implicit scheme (FE: the wire's implicit step, pantographs by the trapezoidal rule) ----

/// The contact law's force at contact point c of pantograph `panto` (its states `state`) for
/// the unknowns z: the wire there is affine in the forces through the compliance.
double law_force(const RunModel& m, const FeDynamics& line, const RunData& d,
                 const Eigen::VectorXd& z, const Pantograph& panto, std::span<const double> state,
                 int c) {
  const RunScratch& s = d.scratch;
  const int num_states = m.pantograph_state_size;
  const double dt = m.schedule.time_step;
  const double ch = (1.0 + line.alpha) * line.beta * dt * dt;
  const double cv = (1.0 + line.alpha) * line.gamma * dt;
  double coupling = 0.0;
  for (int q = 0; q < m.contacts.num_points(); ++q)
    coupling += s.compliance(c, q) * z(num_states + q);
  const double height = s.static_offset(c) + s.height0(c) + ch * coupling;
  const double velocity = s.velocity0(c) + cv * coupling;
  return panto.contact_force(state, m.contacts.strip[static_cast<size_t>(c)], height, velocity);
}

/// Residual of the coupled contact equations at z = [states of every pantograph, then the
/// force of every contact point]:
///   R_x = x - x0 - dt/2 (rate0 + f(x, F)),  R_F = F - contact_force(x, height(F), velocity(F)),
/// with the wire at the contact points affine in the forces through the compliance.
void contact_residual(const RunModel& m, const FeDynamics& line, RunData& d,
                      const Eigen::VectorXd& z, Eigen::VectorXd& out) {
  const RunScratch& s = d.scratch;
  const ContactLayout& cl = m.contacts;
  const int num_states = m.pantograph_state_size;
  const double dt = m.schedule.time_step;
  Eigen::VectorXd& rate = d.scratch.rate_trial;
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    const Pantograph& panto = *m.pantographs[p].dynamics;
    const int off = cl.state_offset[p];
    const int ns = panto.num_states();
    const std::span<const double> state(z.data() + off, static_cast<size_t>(ns));
    for (int c = cl.first_point[p]; c < cl.first_point[p + 1]; ++c) {
      out(num_states + c) = z(num_states + c) - law_force(m, line, d, z, panto, state, c);
    }
    panto.derivative(state, strip_forces(m, z.data() + num_states, p, d.scratch.strip_forces),
                     d.inputs[p], std::span<double>(rate.data() + off, static_cast<size_t>(ns)));
    for (int k = 0; k < ns; ++k) {
      out(off + k) = z(off + k) - d.state(off + k) - 0.5 * dt * (s.rate(off + k) + rate(off + k));
    }
  }
}

/// LU factorisation with partial pivoting in place: P J = L U, L unit lower (below the
/// diagonal), U upper; row k was swapped with row pivot[k]. A zero pivot (a column that is zero
/// on and below the diagonal) is left in U and its unknown solves to zero. No allocation.
void lu_factor(Eigen::MatrixXd& j, std::vector<int>& pivot) {
  const Eigen::Index m = j.rows();
  pivot.resize(static_cast<size_t>(m));
  for (Eigen::Index k = 0; k < m; ++k) {
    Eigen::Index piv = k;
    for (Eigen::Index i = k + 1; i < m; ++i) {
      if (std::abs(j(i, k)) > std::abs(j(piv, k))) piv = i;
    }
    pivot[static_cast<size_t>(k)] = static_cast<int>(piv);
    if (piv != k) j.row(k).swap(j.row(piv));
    const double p = j(k, k);
    if (p == 0.0) continue;
    for (Eigen::Index i = k + 1; i < m; ++i) {
      const double f = j(i, k) / p;
      j(i, k) = f;
      if (f == 0.0) continue;
      for (Eigen::Index c = k + 1; c < m; ++c) j(i, c) -= f * j(k, c);
    }
  }
}

/// b <- J^{-1} b from lu_factor()'s factors. No allocation.
void lu_solve(const Eigen::MatrixXd& lu, const std::vector<int>& pivot, Eigen::VectorXd& b) {
  const Eigen::Index m = b.size();
  for (Eigen::Index k = 0; k < m; ++k) std::swap(b(k), b(pivot[static_cast<size_t>(k)]));
  for (Eigen::Index i = 1; i < m; ++i) {
    double s = b(i);
    for (Eigen::Index k = 0; k < i; ++k) s -= lu(i, k) * b(k);
    b(i) = s;
  }
  for (Eigen::Index k = m - 1; k >= 0; --k) {
    double s = b(k);
    for (Eigen::Index c = k + 1; c < m; ++c) s -= lu(k, c) * b(c);
    b(k) = lu(k, k) != 0.0 ? s / lu(k, k) : 0.0;
  }
}

/// The largest change of an unknown relative to its size, as the convergence test measures it.
double relative_step(const Eigen::VectorXd& dz, const Eigen::VectorXd& z) {
  double r = 0.0;
  for (Eigen::Index k = 0; k < dz.size(); ++k)
    r = std::max(r, std::abs(dz(k)) / (1.0 + std::abs(z(k))));
  return r;
}

/// A contact force that the contact law makes zero at the solution (the strip has left the
/// wire) is set to exactly zero: the last Newton step leaves round-off there (of either sign,
/// down to 1e-300 N), which would count as contact (force > 0) or not by chance.
void settle_separations(const RunModel& m, const FeDynamics& line, RunData& d) {
  RunScratch& s = d.scratch;
  const ContactLayout& cl = m.contacts;
  const int num_states = m.pantograph_state_size;
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    const Pantograph& panto = *m.pantographs[p].dynamics;
    const std::span<const double> state(s.z.data() + cl.state_offset[p],
                                        static_cast<size_t>(panto.num_states()));
    for (int c = cl.first_point[p]; c < cl.first_point[p + 1]; ++c) {
      if (law_force(m, line, d, s.z, panto, state, c) == 0.0) s.z(num_states + c) = 0.0;
    }
  }
}

/// The contact Newton's convergence test: every unknown's step at most this times (1 + |z|).
constexpr double kContactTolerance = 1e-11;

/// A kept Jacobian serves while each step is at most this fraction of the one before (and the
/// iterations left suffice at that rate).
constexpr double kChordContraction = 0.1;

/// Newton iterations on the contact unknowns from the explicit predictor; returns the
/// iterations used (max + 1 if not converged). On exit scratch.z holds the solution.
///
/// The Jacobian (by finite differences: one residual per unknown) is kept, factorised, from
/// one iteration, pass and step to the next, and made afresh at the current iterate only when
/// the steps stop shrinking by kChordContraction per iteration (a contact lost or regained, a
/// stop reached), when the iterations left would not reach the tolerance at the rate seen, or
/// when none is kept yet. Over the 0.1-1 ms steps of an FE run it changes little, so most
/// iterations cost one residual instead of one per unknown, and the solution is the same to
/// the convergence test's 1e-11 (docs/fe-model.md, "Contact").
int solve_contact(const RunModel& m, const FeDynamics& line, RunData& d) {
  RunScratch& s = d.scratch;
  const int num_states = m.pantograph_state_size;
  const double dt = m.schedule.time_step;
  for (int k = 0; k < num_states; ++k) s.z(k) = d.state(k) + dt * s.rate(k);
  for (int c = 0; c < m.contacts.num_points(); ++c) s.z(num_states + c) = d.contact_force(c);
  const Eigen::Index size = s.z.size();
  const int max_iterations = m.integrator.max_iterations;
  const bool kept = s.jacobian_factored;  // from an earlier pass or step
  double last_step = 0.0;
  for (int it = 1; it <= max_iterations; ++it) {
    contact_residual(m, line, d, s.z, s.residual);
    if (it == 1 && kept) {
      s.z_start = s.z;
      s.residual_start = s.residual;
    }
    bool fresh = false;  // the factors were made at this iterate
    for (;;) {
      if (!s.jacobian_factored) {
        for (Eigen::Index k = 0; k < size; ++k) {
          const double h = 1e-7 * (1.0 + std::abs(s.z(k)));
          s.z_trial = s.z;
          s.z_trial(k) += h;
          contact_residual(m, line, d, s.z_trial, s.residual_trial);
          s.jacobian.col(k) = (s.residual_trial - s.residual) / h;
        }
        lu_factor(s.jacobian, s.jacobian_pivot);
        s.jacobian_factored = true;
        fresh = true;
        ++d.statistics.contact_jacobians;
      }
      s.dz = -s.residual;
      lu_solve(s.jacobian, s.jacobian_pivot, s.dz);
      const double step = relative_step(s.dz, s.z);
      bool keep = fresh || it == 1;
      if (!keep && step <= kChordContraction * last_step) {
        // ... and only if at this rate the remaining iterations reach the tolerance.
        const double rate = step / last_step;
        const double needed = step > kContactTolerance && rate > 0.0
                                  ? std::ceil(std::log(kContactTolerance / step) / std::log(rate))
                                  : 0.0;
        keep = it + needed <= max_iterations;
      }
      if (keep) {
        last_step = step;
        break;
      }
      // Too slow a contraction: a new Jacobian at this iterate, or, when the kept one made the
      // first step (which may have gone astray), at the predictor, as if none had been kept.
      s.jacobian_factored = false;
      if (it == 2 && kept) {
        s.z = s.z_start;
        s.residual = s.residual_start;
      }
    }
    s.z += s.dz;
    bool converged = true;
    for (Eigen::Index k = 0; k < size; ++k) {
      if (std::abs(s.dz(k)) > kContactTolerance * (1.0 + std::abs(s.z(k)))) converged = false;
    }
    if (converged) {
      settle_separations(m, line, d);
      return it;
    }
  }
  return max_iterations + 1;
}

/// The pantographs' rates at the current state and forces (the trapezoidal rule's rate0).
void pantograph_rates(const RunModel& m, RunData& d) {
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    m.pantographs[p].dynamics->derivative(
        pantograph_state(m, d.state, p),
        strip_forces(m, d.contact_force.data(), p, d.scratch.strip_forces), d.inputs[p],
        pantograph_state(m, d.scratch.rate, p));
  }
}

void observe_implicit(const RunModel& m, const FeDynamics& line, RunData& d) {
  const FeData& ld = std::get<FeData>(d.line);
  record(
      m, d, [&](int j) { return line.support_uplift(ld, j); },
      [&](int w, std::span<double> out) { line.wire_shape(ld, w, out); });
}

void step_implicit(const RunModel& m, const FeDynamics& line, RunData& d) {
  FeData& ld = std::get<FeData>(d.line);
  RunScratch& s = d.scratch;
  const ContactLayout& cl = m.contacts;
  const int C = cl.num_points();
  const int num_states = m.pantograph_state_size;
  const std::span<const double> forces_now(d.contact_force.data(), static_cast<size_t>(C));
  const std::span<const double> forces_new(s.z.data() + num_states, static_cast<size_t>(C));

  if (drive_actuators(m, d)) pantograph_rates(m, d);
  line.predict(ld, forces_now);
  // Contact points at the end of the step.
  const double leading = m.schedule.leading_position(m.schedule.time(d.step_index + 1));
  for (int c = 0; c < C; ++c) {
    const double x = point_position(m, leading, c);
    s.static_offset(c) = line.locate(ld, c, x, s.reference_height(c));
    if (m.surface_offsets) {
      s.static_offset(c) +=
          surface_at(m, ld.next_contact[static_cast<size_t>(c)].wire, x) - s.surface_reference(c);
    }
  }
  // Dropper passes: each solves the contact with the wire's response for the dropper states
  // assumed, until they hold at the end of the step.
  line.begin_passes(ld, d.statistics);
  const int max_passes = m.integrator.max_iterations;
  bool settled = false;
  for (int pass = 1; pass <= max_passes; ++pass) {
    line.solve_free(ld, pass, std::span<double>(s.height0.data(), static_cast<size_t>(C)),
                    std::span<double>(s.velocity0.data(), static_cast<size_t>(C)), s.compliance,
                    d.statistics);
    const int iterations = solve_contact(m, line, d);
    d.statistics.newton_iterations += std::min(iterations, max_passes);
    if (iterations > max_passes) ++d.statistics.unconverged_steps;
    if (!line.droppers_changed(ld, forces_new, pass < max_passes, d.statistics)) {
      settled = true;
      break;
    }
  }
  if (!settled) ++d.statistics.unconverged_steps;
  line.end_passes(ld, settled);

  // Accept: the wire, then the pantographs.
  const double finite = line.accept(ld, d.step_index, forces_new, d.statistics);
  for (int k = 0; k < num_states; ++k) d.state(k) = s.z(k);
  for (int c = 0; c < C; ++c) d.contact_force(c) = s.z(num_states + c);
  pantograph_rates(m, d);
  for (int c = 0; c < C; ++c) {
    d.wire_height(c) = line.contact_displacement(ld, c);
    d.point_wire[static_cast<size_t>(c)] = ld.contact[static_cast<size_t>(c)].wire;
  }
  ++d.step_index;
  ++d.statistics.steps;
  if (!std::isfinite(finite + d.state.sum())) non_finite(run_time(m, d), d.step_index);
  observe_implicit(m, line, d);
}

/// The implicit scheme at t = 0: every contact point on the static wire, the pantographs at
/// static equilibrium, the wire's initial accelerations from the contact forces.
void start_implicit(const RunModel& m, const FeDynamics& line, RunData& d) {
  FeData& ld = std::get<FeData>(d.line);
  RunScratch& s = d.scratch;
  const ContactLayout& cl = m.contacts;
  const double start = m.schedule.start_position;
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    const Pantograph& panto = *m.pantographs[p].dynamics;
    const std::span<double> state = pantograph_state(m, d.state, p);
    panto.initial_state(state);
    // Every strip is measured from the static wire height under the pantograph's reference
    // point where it starts (so that the strips see the wire's profile between them).
    const double x_ref = start - m.pantographs[p].offset;
    const double reference = line.reference_height(x_ref);
    const double surface_ref = surface_at(m, line.reference_wire(x_ref), x_ref);
    for (int c = cl.first_point[p]; c < cl.first_point[p + 1]; ++c) {
      const double x0 = point_position(m, start, c);
      s.reference_height(c) = reference;
      s.surface_reference(c) = surface_ref;
      double offset = line.locate_now(ld, c, x0, s.reference_height(c));
      const int wire = ld.contact[static_cast<size_t>(c)].wire;
      d.point_wire[static_cast<size_t>(c)] = wire;
      if (m.surface_offsets) offset += surface_at(m, wire, x0) - surface_ref;
      d.contact_force(c) =
          panto.contact_force(state, cl.strip[static_cast<size_t>(c)], offset, 0.0);
    }
  }
  pantograph_rates(m, d);
  line.start(ld,
             std::span<const double>(d.contact_force.data(), static_cast<size_t>(cl.num_points())));
  d.statistics.factorizations = 1;  // the run model's factorisation of the iteration matrix
  line.begin_passes(ld, d.statistics);
}

// The FE constants the run uses now: the moving window's in use, or the run model's.
const FeDynamics& fe_dynamics_now(const RunModel& m, const RunData& d) {
  return d.fe_window_dynamics ? *d.fe_window_dynamics : std::get<FeDynamics>(m.dynamics);
}

// The windows of an FE run's moving window (docs/fe-model.md, "Moving window"): each keeps
// moving_window_behind_m behind the rearmost contact point and moving_window_ahead_m ahead of
// the foremost over every step it serves; a new one starts when a step would leave either
// margin short, reaching half an absorbing layer further in the direction of travel (so its cut
// behind lies in the middle of the last window's layer, where the wire has been damped). Empty
// when the line needs no cut.
std::vector<FeWindow> plan_fe_windows(const RunModel& m, const FeLine& line) {
  const FeSpec& fe = line.model.fe;
  if (!fe.uses_moving_window() || line.model.num_dofs == 0) return {};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double first = line.model.dof_position.front();
  const double last = line.model.dof_position.back();
  const auto [min_offset, max_offset] =
      std::minmax_element(m.contacts.offset.begin(), m.contacts.offset.end());
  const RunSchedule& sc = m.schedule;
  const bool forward = sc.speed >= 0.0;
  const double low_margin = forward ? fe.moving_window_behind : fe.moving_window_ahead;
  const double high_margin = forward ? fe.moving_window_ahead : fe.moving_window_behind;
  const double jump = 0.5 * fe.moving_window_absorbing;
  std::vector<FeWindow> out;
  for (long step = 0; step < sc.num_steps; ++step) {
    const double a = sc.leading_position(sc.time(step));
    const double b = sc.leading_position(sc.time(step + 1));
    const double low = std::min(a, b) - *max_offset - low_margin;
    const double high = std::max(a, b) - *min_offset + high_margin;
    if (!out.empty() && low >= out.back().start && high <= out.back().end) continue;
    FeWindow w{step, low - (forward ? 0.0 : jump), high + (forward ? jump : 0.0)};
    if (w.start <= first) w.start = -kInf;
    if (w.end >= last) w.end = kInf;
    out.push_back(w);
  }
  if (out.size() == 1 && out.front().start == -kInf && out.front().end == kInf) return {};
  return out;
}

// Move the FE run on to its next window: that window's line and constants, the state carried
// over, the contact points located on it again.
void move_window(const RunModel& m, RunData& d) {
  const FeDynamics& from = fe_dynamics_now(m, d);
  const FeWindow& w = m.fe_windows[++d.fe_window];
  const FeLine& whole = *m.line->fe();
  auto line = std::make_shared<const FeLine>(
      fe_window(whole, w.start, w.end, whole.model.fe.moving_window_absorbing));
  auto dynamics = std::make_shared<const FeDynamics>(
      make_fe_dynamics(*line, m.integrator, m.schedule.time_step, m.snapshot_positions,
                       m.support_positions, m.threads));
  FeData data = dynamics->carry_over(from, std::get<FeData>(d.line));
  const double leading = m.schedule.leading_position(run_time(m, d));
  const ContactLayout& cl = m.contacts;
  for (int c = 0; c < cl.num_points(); ++c) {
    dynamics->locate_now(data, c, point_position(m, leading, c), d.scratch.reference_height(c));
  }
  d.line = std::move(data);
  d.fe_window_line = std::move(line);
  d.fe_window_dynamics = std::move(dynamics);
  ++d.statistics.factorizations;
  ++d.statistics.window_moves;
}

}  // namespace

std::vector<MovingPantograph> make_pantographs(const std::vector<PantographSpec>& specs,
                                               double speed) {
  if (specs.empty()) fail("pantographs", "[]", "give at least one pantograph ([[pantographs]])");
  std::vector<MovingPantograph> out;
  for (size_t i = 0; i < specs.size(); ++i) {
    const PantographSpec& spec = specs[i];
    const std::string key = fmt::format("pantographs[{}]", i);
    MovingPantograph mp;
    mp.dynamics = make_pantograph(spec, key, speed);
    mp.name = spec.name.empty() ? fmt::format("pantograph {}", i + 1) : spec.name;
    mp.offset = spec.offset;
    const AppliedUplift uplift = applied_uplift(spec, speed, key);
    mp.uplift = {uplift.static_force, uplift.aerodynamic_force, uplift.law, uplift.direction};
    mp.control = spec.control;
    mp.working_width = spec.head.working_width;
    mp.controller = make_controller(spec.control, uplift.total(), key + ".control");
    out.push_back(std::move(mp));
  }
  return out;
}

RunModel prepare_run(const CatenaryLine& line, std::vector<MovingPantograph> pantographs,
                     const RunConfig& run) {
  RunModel m;
  m.line = &line;
  m.integrator = check_integrator(line, run.integrator);
  m.threads = run.threads;
  const CatenaryModel& cat = line.catenary();
  // The shared run checks; the modal RK4 adds its step limit (the FE scheme is implicit).
  const RunPlan plan = line.modal() != nullptr
                           ? validate_run(cat, run, pantographs.size(),
                                          rk4_step_check(line.modal()->modes, pantographs))
                           : validate_run(cat, run, pantographs.size());
  m.schedule = make_run_schedule(run, plan);
  m.pantographs = std::move(pantographs);
  m.snapshot_positions = plan.snapshot_positions;
  for (int j = 1; j < cat.num_spans(); ++j) {
    m.support_positions.push_back(cat.span_boundaries[static_cast<size_t>(j)]);
  }

  // Contact points (one per strip) and the state layout: an explicit method's state first.
  int line_state = 0;
  if (const ModalLine* modal = line.modal()) {
    m.dynamics = make_modal_dynamics(*modal, m.snapshot_positions, m.support_positions);
    line_state = std::get<ModalDynamics>(m.dynamics).state_size();
  }
  ContactLayout& cl = m.contacts;
  if (const FeLine* fe = line.fe()) {
    m.contact_wires = fe->model.contact_wires;
  } else {
    m.contact_wires = {cat.contact_wire};
  }
  cl.num_slots = static_cast<int>(m.contact_wires.size());
  m.surface_offsets = cat.has_surface_offsets();
  m.stagger = cat.has_stagger();
  int offset = line_state;
  m.pantograph_state_begin = line_state;
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    const Pantograph& panto = *m.pantographs[p].dynamics;
    cl.first_point.push_back(cl.num_points());
    cl.state_offset.push_back(offset);
    cl.state_size.push_back(panto.num_states());
    for (int strip = 0; strip < panto.num_strips(); ++strip) {
      for (int slot = 0; slot < cl.num_slots; ++slot) {
        cl.pantograph.push_back(static_cast<int>(p));
        cl.strip.push_back(strip);
        cl.slot.push_back(slot);
        cl.offset.push_back(m.pantographs[p].offset - panto.strip_offset(strip));
      }
    }
    offset += panto.num_states();
  }
  cl.first_point.push_back(cl.num_points());
  m.state_size = offset;
  m.pantograph_state_size = offset - line_state;
  if (const FeLine* fe = line.fe()) {
    // The FE constants: of the whole line, or of the first window of a moving window.
    m.fe_windows = plan_fe_windows(m, *fe);
    const FeLine* first = fe;
    if (!m.fe_windows.empty()) {
      const FeWindow& w = m.fe_windows.front();
      m.fe_window_line = std::make_shared<const FeLine>(
          fe_window(*fe, w.start, w.end, fe->model.fe.moving_window_absorbing));
      first = m.fe_window_line.get();
    }
    m.dynamics = make_fe_dynamics(*first, m.integrator, run.time_step, m.snapshot_positions,
                                  m.support_positions, m.threads);
  }

  // Actuators: the ones a controller drives, with their rate, delay, lag, saturation, sensor.
  const double dt = run.time_step;
  for (size_t p = 0; p < m.pantographs.size(); ++p) {
    const MovingPantograph& mp = m.pantographs[p];
    ActuatorPlan plan;
    const ControlSpec& c = mp.control;
    check_control(c, dt, fmt::format("pantographs[{}].control", p));
    if (mp.controller) {
      plan.active = true;
      plan.at_head = c.actuator == "head" && mp.dynamics->num_bodies() > 1;
      plan.control_every = c.rate > 0.0 ? std::lround(1.0 / (c.rate * dt)) : 1;
      plan.delay_instants = std::lround(c.delay / (static_cast<double>(plan.control_every) * dt));
      plan.lag = c.time_constant > 0.0 ? std::exp(-dt / c.time_constant) : 0.0;
      plan.max_force = c.max_force;
      plan.sensor_gain = c.sensor_cutoff > 0.0
                             ? 1.0 - std::exp(-2.0 * std::numbers::pi * c.sensor_cutoff * dt)
                             : 1.0;
    }
    m.actuators.push_back(plan);
  }
  return m;
}

RunModel prepare_run(const CatenaryLine& line, const std::vector<PantographSpec>& pantographs,
                     const RunConfig& run, const std::vector<const Controller*>& controllers) {
  std::vector<MovingPantograph> moving = make_pantographs(pantographs, run.speed);
  if (controllers.size() > moving.size()) {
    fail("controllers", std::to_string(controllers.size()),
         fmt::format("at most one per pantograph ({})", moving.size()));
  }
  for (size_t p = 0; p < controllers.size(); ++p) {
    if (controllers[p] != nullptr) moving[p].controller = controllers[p]->clone();
  }
  return prepare_run(line, std::move(moving), run);
}

RunData make_run_data(const RunModel& m) {
  RunData d;
  const int C = m.contacts.num_points();
  const size_t P = m.pantographs.size();
  d.state = Eigen::VectorXd::Zero(m.state_size);
  d.contact_force = Eigen::VectorXd::Zero(C);
  d.wire_height = Eigen::VectorXd::Zero(C);
  d.point_wire.assign(static_cast<size_t>(C), -1);
  d.inputs.assign(P, PantographInput{});
  RunScratch& s = d.scratch;
  s.snapshot_row.assign(m.snapshot_positions.size(), 0.0);
  s.surface_reference = Eigen::VectorXd::Zero(C);
  int max_strips = 1;
  for (const MovingPantograph& mp : m.pantographs)
    max_strips = std::max(max_strips, mp.dynamics->num_strips());
  s.strip_forces.assign(static_cast<size_t>(max_strips), 0.0);

  // Result storage, sized now so that stepping never allocates.
  SimulationResult& r = d.result;
  const CatenaryModel& cat = m.line->catenary();
  r.time_step = m.schedule.time_step;
  r.num_steps = m.schedule.num_steps;
  r.duration = m.schedule.time(m.schedule.num_steps);
  for (const WireSpec& wire : cat.wires) r.wire_names.push_back(wire.name);
  r.snapshot_positions = m.snapshot_positions;
  const size_t num_samples =
      static_cast<size_t>(m.schedule.num_steps / m.schedule.output_stride + 1);
  for (size_t p = 0; p < P; ++p) {
    r.pantographs.push_back(make_history(m, m.pantographs[p], m.actuators[p].active, num_samples));
  }
  // Each active pantograph's own controller, reset, with its delay line.
  d.actuators.resize(P);
  for (size_t p = 0; p < P; ++p) {
    if (!m.actuators[p].active) continue;
    ActuatorState& a = d.actuators[p];
    a.controller = m.pantographs[p].controller->clone();
    a.controller->reset();
    a.pending.assign(static_cast<size_t>(m.actuators[p].delay_instants), 0.0);
  }
  r.support_positions = m.support_positions;
  for (size_t j = 0; j < m.support_positions.size(); ++j)
    r.support_uplift.emplace_back().reserve(num_samples);
  r.snapshots.resize(m.schedule.snapshot_steps.size());
  for (WireSnapshot& snap : r.snapshots) {
    snap.pantograph_positions.resize(P);
    snap.wire_displacement.assign(cat.wires.size(),
                                  std::vector<double>(m.snapshot_positions.size()));
  }

  if (const auto* modal = std::get_if<ModalDynamics>(&m.dynamics)) {
    d.line = modal->make_scratch(C);
    for (size_t p = 0; p < P; ++p) {
      m.pantographs[p].dynamics->initial_state(pantograph_state(m, d.state, p));
      // The surface where the pantograph starts is its reference (it starts in equilibrium).
      const double x_ref = m.schedule.start_position - m.pantographs[p].offset;
      const double surface_ref = surface_at(
          m, x_ref >= 0.0 && x_ref <= modal->length ? m.contact_wires.front() : -1, x_ref);
      for (int c = m.contacts.first_point[p]; c < m.contacts.first_point[p + 1]; ++c)
        s.surface_reference(c) = surface_ref;
    }
    s.k1 = s.k2 = s.k3 = s.k4 = s.stage = Eigen::VectorXd::Zero(m.state_size);
    observe_explicit(m, *modal, d);  // the state at t = 0
  } else {
    const FeDynamics& fe = std::get<FeDynamics>(m.dynamics);
    d.line = fe.make_data(C, m.contacts.slot);
    if (m.threads > 1 && TaskTeam::available_cpus() >= 2) {
      // The team serves every window of a moving window; a window too small to be split leaves
      // it idle (its constants then use one thread). With one CPU to run on, no team: two
      // threads that wait for each other there would take turns by time slices.
      d.team = std::make_shared<TaskTeam>(std::min(m.threads, 2));
    }
    const int unknowns = m.pantograph_state_size + C;
    s.rate = s.rate_trial = Eigen::VectorXd::Zero(m.pantograph_state_size);
    s.z = s.z_trial = s.residual = s.residual_trial = s.dz = Eigen::VectorXd::Zero(unknowns);
    s.z_start = s.residual_start = Eigen::VectorXd::Zero(unknowns);
    s.jacobian = Eigen::MatrixXd::Zero(unknowns, unknowns);
    s.jacobian_pivot.assign(static_cast<size_t>(unknowns), 0);
    s.jacobian_factored = false;
    s.compliance = Eigen::MatrixXd::Zero(C, C);
    s.height0 = s.velocity0 = s.static_offset = s.reference_height = Eigen::VectorXd::Zero(C);
    start_implicit(m, fe, d);
    observe_implicit(m, fe, d);
  }
  for (size_t p = 0; p < P; ++p) d.actuators[p].sensed_force = total_force(m, d, p);
  return d;
}

void step(const RunModel& m, RunData& d) {
  if (const auto* modal = std::get_if<ModalDynamics>(&m.dynamics)) {
    step_explicit(m, *modal, d);
  } else {
    if (d.fe_window + 1 < m.fe_windows.size() &&
        d.step_index >= m.fe_windows[d.fe_window + 1].first_step) {
      move_window(m, d);
    }
    if (d.team == nullptr) {
      step_implicit(m, fe_dynamics_now(m, d), d);
      return;
    }
    // With a team: with it or without, as d.team_choice says (the same results either way). The
    // FE data is given the team here, step by step, and nowhere else.
    const bool with_team = d.team_choice.use_team();
    FeData& data = std::get<FeData>(d.line);
    data.team = with_team ? d.team.get() : nullptr;
    const bool timed = d.team_choice.timed();
    const auto start =
        timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    step_implicit(m, fe_dynamics_now(m, d), d);
    d.team_choice.record(
        timed ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
              : 0.0);
    if (with_team && data.solver.full_factor().groups() > 1) ++d.statistics.team_steps;
  }
}

SimulationResult simulate(const RunModel& m, const ProgressCallback& progress,
                          RunStatistics* statistics) {
  RunData d = make_run_data(m);
  const long num_steps = m.schedule.num_steps;
  const long report_every = std::max(1L, num_steps / 100);
  while (!run_done(m, d)) {
    step(m, d);
    if (progress && d.step_index % report_every == 0) {
      progress(static_cast<double>(d.step_index) / static_cast<double>(num_steps));
    }
  }
  if (statistics != nullptr) *statistics = d.statistics;
  return std::move(d.result);
}

SimulationResult simulate(const CatenaryLine& line, const std::vector<PantographSpec>& pantographs,
                          const RunConfig& run, const ProgressCallback& progress,
                          RunStatistics* statistics,
                          const std::vector<const Controller*>& controllers) {
  return simulate(prepare_run(line, pantographs, run, controllers), progress, statistics);
}

SimulationResult simulate(const CatenaryLine& line, std::vector<MovingPantograph> pantographs,
                          const RunConfig& run, const ProgressCallback& progress,
                          RunStatistics* statistics) {
  return simulate(prepare_run(line, std::move(pantographs), run), progress, statistics);
}

}  // namespace pantosim
