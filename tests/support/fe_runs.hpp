#pragma once
// Helpers of the FE dynamics tests: free-wire runs, an initial Gaussian pulse and the wire's
// energy, on a RunModel/RunData of the FE method.

#include <Eigen/Core>
#include <cmath>
#include <variant>

#include "pantosim/simulation/simulation.hpp"
#include "support/thesis_specs.hpp"

namespace pantosim::test {

inline const FeDynamics& fe_of(const RunModel& model) {
  return std::get<FeDynamics>(model.dynamics);
}
inline FeData& fe_of(RunData& data) { return std::get<FeData>(data.line); }

/// One FE wire over a single span, no gravity, elements of `h` metres.
inline CatenarySpec fe_wire(double length, double tension, double density, double bending,
                            double h) {
  CatenarySpec c;
  c.method = "fe";
  c.spans.lengths = {length};
  c.wires = {{"wire", tension, density, bending}};
  c.fe.element_length = h;
  c.fe.gravity = 0.0;
  return c;
}

/// A run on `line` whose pantograph stays 10 km behind the leading position (never on the
/// line): the wire moves freely from an initial shape set by the test.
inline RunModel free_run(const CatenaryLine& line, double dt, double end,
                         const char* scheme = "newmark", double alpha = 0.0) {
  PantographSpec p = one_mass(10.0, 1000.0, 10.0, 5e4, 50.0);
  p.offset = 1e4;
  RunConfig run;
  run.speed = 1.0;
  run.start_position = 0.0;
  run.end_position = end;
  run.time_step = dt;
  run.output_interval = 100 * dt;
  run.integrator.scheme = scheme;
  run.integrator.alpha = alpha;
  return prepare_run(line, {p}, run);
}

/// A Gaussian pulse of amplitude `amp` at x0 (w, and the slope on the rotations), at rest,
/// with a = -M^-1 K0 u for a lumped mass. The state vectors are in the solver's order: set
/// through set_natural.
inline void set_pulse(const RunModel& run, RunData& data, double x0, double width, double amp) {
  const FeModel& model = run.line->fe()->model;
  const FeDynamics& fe = fe_of(run);
  FeData& d = fe_of(data);
  Eigen::VectorXd u(model.num_dofs);
  for (int i = 0; i < model.num_dofs; ++i) {
    const double x = model.dof_position[static_cast<size_t>(i)];
    const double g = amp * std::exp(-std::pow((x - x0) / width, 2));
    u(i) =
        model.dof_is_rotation[static_cast<size_t>(i)] ? -2.0 * (x - x0) / (width * width) * g : g;
  }
  Eigen::VectorXd ku(model.num_dofs);
  fe.stiffness.multiply(u.data(), ku.data());
  Eigen::VectorXd a(model.num_dofs);
  for (int i = 0; i < model.num_dofs; ++i) a(i) = -ku(i) / fe.mass.diagonal(i);
  fe.sync_state(d);
  fe.set_natural(d.u, u);
  fe.set_natural(d.a, a);
  d.predicted = false;
}

/// Strain and kinetic energy of the wire, 1/2 u^T K0 u + 1/2 v^T M v.
inline double wire_energy(const RunModel& run, RunData& data) {
  const FeDynamics& fe = fe_of(run);
  FeData& d = fe_of(data);
  fe.sync_state(d);
  const int n = run.line->fe()->model.num_dofs;
  Eigen::VectorXd ku(n), mv(n);
  const Eigen::VectorXd u = fe.natural(d.u);
  const Eigen::VectorXd v = fe.natural(d.v);
  fe.stiffness.multiply(u.data(), ku.data());
  fe.mass.multiply(v.data(), mv.data());
  return 0.5 * u.dot(ku) + 0.5 * v.dot(mv);
}

}  // namespace pantosim::test
