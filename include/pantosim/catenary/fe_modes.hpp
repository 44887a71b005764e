#pragma once
/// \file
/// Natural modes of the FE catenary about its static equilibrium, every dropper taut (the
/// linear model the modal method also solves): K0 phi = omega^2 M phi, by shift-and-invert
/// Lanczos (the Spectra library) on slices of the spectrum, each slice's modes counted first by
/// Sylvester's law of inertia so that none is missed (docs/fe-model.md, "Natural modes").

#include <Eigen/Core>
#include <limits>

#include "pantosim/catenary/fe_statics.hpp"

namespace pantosim {

/// The lowest natural modes of the FE model.
struct FeModes {
  Eigen::VectorXd omega;   ///< rad/s, ascending
  Eigen::MatrixXd shapes;  ///< n x N, M-orthonormal (phi^T M phi = 1)
  int iterations = 0;      ///< Lanczos restarts, summed over the slices (0: solved dense)
  /// compute_fe_modes_below(): its max_hz and the number of modes up to it, counted by
  /// inertia (more than num_modes() when its max_modes kept only the lowest); otherwise
  /// infinity and num_modes().
  double max_hz = std::numeric_limits<double>::infinity();
  int modes_below = 0;

  /// Hz, natural frequency of mode i.
  double frequency_hz(int i) const;
  /// Number of modes.
  int num_modes() const { return static_cast<int>(omega.size()); }
};

/// Eigenpairs of a symmetric banded pencil, K positive definite, M positive definite.
struct BandedEigenpairs {
  Eigen::VectorXd values;   ///< lambda, ascending
  Eigen::MatrixXd vectors;  ///< n x N, M-orthonormal, each with its largest entry positive
  int iterations = 0;       ///< Lanczos restarts, summed over the slices (0: solved dense)
  int slices = 0;           ///< slices of the spectrum solved apart (0: solved dense)
  int counted = -1;         ///< eigenvalues below `below`, counted by inertia (-1: not counted, as
                            ///< for an infinite `below`)
};

/// Every eigenpair of K phi = lambda M phi with lambda < `below` (infinity: no bound), at most
/// the `max_count` lowest. The eigenvalues below the top are counted by the inertia of
/// K - sigma M (its indefinite LDL^T); [0, top) is cut into slices of at most 40, each solved
/// by shift-and-invert Lanczos about its middle; the slice's count of modes nearest the shift
/// must all lie inside it, else it is an error (SimulationError): no mode is missed unnoticed. `tolerance`: the Lanczos iteration's relative
/// residual (eigenvalues are then exact to about its square). Systems of at most 200 unknowns
/// are solved dense. Deterministic (seeded starts).
BandedEigenpairs lowest_eigenpairs(const BandedMatrix& k, const BandedMatrix& m, int max_count,
                                   double below, double tolerance = 1e-10);

/// The `num_modes` lowest modes (1 <= num_modes <= n), by lowest_eigenpairs() with `tolerance`.
/// Absorbing ends count as anchored (their dampers are not part of the undamped problem).
/// Throws InputError ("catenary") if K0 is not positive definite.
FeModes compute_fe_modes(const FeModel& model, const FeStatics& statics, int num_modes,
                         double tolerance = 1e-10);

/// Every mode up to `max_hz`, at most the `max_modes` lowest (FeModes::modes_below tells how
/// many there are).
FeModes compute_fe_modes_below(const FeModel& model, const FeStatics& statics, double max_hz,
                               int max_modes = 1000);

}  // namespace pantosim
