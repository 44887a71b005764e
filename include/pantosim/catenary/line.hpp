#pragma once
/// \file
/// CatenaryLine: a catenary built by the method its spec names (`catenary.method`), ready to
/// run: the modal method's compiled line and kept modes (thesis Appendix A), or the finite
/// elements' mesh and static equilibrium (docs/fe-model.md). build_line() is the one entry
/// point that the run, the statics and the modes commands share, so no caller has to choose
/// the method itself.

#include <string>
#include <variant>
#include <vector>

#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/fe_statics.hpp"
#include "pantosim/catenary/modes.hpp"

namespace pantosim {

/// catenary.method = "modal": the compiled line and its kept modes.
struct ModalLine {
  CatenaryModel model;  ///< checked line
  ModalBasis modes;     ///< kept modes (compute_modes(model))
};

/// catenary.method = "fe": the meshed line and its static equilibrium under gravity.
struct FeLine {
  FeModel model;      ///< mesh and assembled matrices
  FeStatics statics;  ///< form-found droppers and the static displacement
  /// A window of a longer line (fe_window()): its first DOF in that line's numbering (its DOF
  /// i is the line's first_dof + i) and each of its droppers' index there. 0 and empty for a
  /// whole line.
  int first_dof = 0;
  std::vector<int> dropper_origin;
};

/// The part of an FE line between the cuts at x = start and x = end (m; -inf and +inf: no
/// cut), for a run's moving window (docs/fe-model.md, "Moving window"). Its DOFs are those of
/// the nodes strictly between the cuts, numbered as in `line`; the nodes on and beyond a cut
/// are held at their static state (an element across a cut keeps its outer end fixed). The
/// droppers with a DOF inside are kept, with their statics. Every w DOF within `absorbing` m
/// of a cut gets a damper to ground of c = 30 Z h (1 - s / absorbing)^2 / absorbing, with Z =
/// sqrt(T rho) the wire's impedance, h the node's share of the wire and s its distance from the
/// cut (gathered into one dashpot per metre of wire): a wave crossing the layer to the cut and
/// back is attenuated by e^-10.
FeLine fe_window(const FeLine& line, double start, double end, double absorbing);

/// A line built by either method. Read-only once built.
struct CatenaryLine {
  std::variant<ModalLine, FeLine> method;  ///< the built line of the method the spec named

  /// The checked line (spans, wires, point elements) whatever the method.
  const CatenaryModel& catenary() const;
  /// "modal" or "fe".
  std::string method_name() const;
  bool is_fe() const { return std::holds_alternative<FeLine>(method); }
  /// The modal line, or nullptr for an FE line.
  const ModalLine* modal() const { return std::get_if<ModalLine>(&method); }
  /// The FE line, or nullptr for a modal line.
  const FeLine* fe() const { return std::get_if<FeLine>(&method); }
};

/// Check `spec` and build it by `spec.method`: build_catenary() and compute_modes() for
/// "modal", build_fe_model() and solve_fe_statics() for "fe". Throws InputError naming the
/// "catenary.*" key.
CatenaryLine build_line(const CatenarySpec& spec);

}  // namespace pantosim
