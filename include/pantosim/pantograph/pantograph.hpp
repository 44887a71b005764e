#pragma once
/// \file
/// The interface through which the simulation talks to a pantograph. The integrator only sees
/// a state vector, a contact force law and a derivative; any model (lumped, multibody,
/// actively controlled) plugs in by implementing this class.

#include <memory>
#include <span>
#include <string>

#include "pantosim/pantograph/pantograph_spec.hpp"

namespace pantosim {

/// Pantograph dynamics. Implementations are immutable after construction: every time-varying
/// number lives in the state vector the integrator owns. No method may allocate or throw.
class Pantograph {
 public:
  virtual ~Pantograph() = default;

  /// Length of the state vector.
  virtual int num_states() const = 0;
  /// Number of bodies whose displacement is recorded (base to head).
  virtual int num_bodies() const = 0;
  /// Name of body i (for output columns).
  virtual const std::string& body_name(int i) const = 0;
  /// N, static contact force F0.
  virtual double static_uplift() const = 0;

  /// The state at static equilibrium (all displacements measured from it, so zero).
  virtual void initial_state(std::span<double> state) const = 0;
  /// N, contact force for the wire at `wire_height` (m) moving at `wire_velocity` (m/s);
  /// zero while the pantograph is out of contact.
  virtual double contact_force(std::span<const double> state, double wire_height,
                               double wire_velocity) const = 0;
  /// Time derivative of the state under the given contact force.
  virtual void derivative(std::span<const double> state, double contact_force,
                          std::span<double> state_rate) const = 0;
  /// m, displacement of body i from static equilibrium, upward positive.
  virtual double body_displacement(std::span<const double> state, int i) const = 0;
  /// 1/s, an upper bound of |eigenvalue| of the linearised dynamics with every element engaged
  /// (contact, one-way dampers, stops) and the wire held; the step check uses it.
  virtual double max_rate() const = 0;
  /// N/m, stiffness between the head and the wire while in contact (for the coupled step check).
  virtual double contact_stiffness() const = 0;
  /// kg, mass of the body in contact (for the coupled step check).
  virtual double head_mass() const = 0;
};

/// Check a lumped pantograph spec (throws InputError naming `key`, e.g. "pantographs[0]") and
/// build its dynamics.
std::unique_ptr<Pantograph> make_pantograph(const PantographSpec& spec, const std::string& key);

}  // namespace pantosim
