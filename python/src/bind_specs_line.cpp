/// \file
/// The spec structs of the line's elements (case-file tables: wires, supports, droppers, point
/// masses, steady arms, stagger, irregularities, wear, stitch wires, overlaps), for bind_specs()
/// (bind_specs.cpp).

#include "spec_binding.hpp"

namespace pantosim::python {

void bind_line_specs(py::module_& m) {
  bind_spec<Placement>(
      m, "Placement",
      "Where a family of point elements (supports, droppers, point masses) sits "
      "along the line; exactly one of the four ways is used.",
      PANTOSIM_MEMBER(Placement, span_boundaries), PANTOSIM_MEMBER(Placement, per_span),
      PANTOSIM_MEMBER(Placement, span_offsets), PANTOSIM_MEMBER(Placement, positions));
  bind_spec<WireSpec>(
      m, "WireSpec",
      "One wire, pinned at x = 0 and x = L, constant tension, uniform density "
      "(thesis A.2).",
      PANTOSIM_MEMBER(WireSpec, name), PANTOSIM_MEMBER(WireSpec, tension),
      PANTOSIM_MEMBER(WireSpec, linear_density), PANTOSIM_MEMBER(WireSpec, bending_stiffness),
      PANTOSIM_MEMBER(WireSpec, start), PANTOSIM_MEMBER(WireSpec, end),
      PANTOSIM_MEMBER(WireSpec, height), PANTOSIM_MEMBER(WireSpec, contact),
      PANTOSIM_MEMBER(WireSpec, profile_positions), PANTOSIM_MEMBER(WireSpec, profile_heights),
      PANTOSIM_MEMBER(WireSpec, start_condition), PANTOSIM_MEMBER(WireSpec, end_condition),
      PANTOSIM_MEMBER(WireSpec, start_attached_to), PANTOSIM_MEMBER(WireSpec, end_attached_to));
  bind_spec<SupportSpec>(m, "SupportSpec",
                         "Springs from a wire to ground (towers, registration arms): thesis "
                         "S_j, eq. A.42. Default placement: the interior span boundaries.",
                         PANTOSIM_MEMBER(SupportSpec, wire),
                         PANTOSIM_MEMBER(SupportSpec, stiffness),
                         PANTOSIM_MEMBER(SupportSpec, placement));
  bind_spec<DropperSpec>(
      m, "DropperSpec", "Springs between two wires (droppers): thesis K_j, eq. A.40.",
      PANTOSIM_MEMBER(DropperSpec, upper_wire), PANTOSIM_MEMBER(DropperSpec, lower_wire),
      PANTOSIM_MEMBER(DropperSpec, stiffness), PANTOSIM_MEMBER(DropperSpec, placement),
      PANTOSIM_MEMBER(DropperSpec, slack), PANTOSIM_MEMBER(DropperSpec, compression_stiffness),
      PANTOSIM_MEMBER(DropperSpec, axial_stiffness), PANTOSIM_MEMBER(DropperSpec, linear_density));
  bind_spec<PointMassSpec>(m, "PointMassSpec", "Point masses on a wire (clamps, steady arms).",
                           PANTOSIM_MEMBER(PointMassSpec, wire),
                           PANTOSIM_MEMBER(PointMassSpec, mass),
                           PANTOSIM_MEMBER(PointMassSpec, placement));
  bind_spec<SteadyArmSpec>(
      m, "SteadyArmSpec",
      "Steady arms holding a contact wire at the supports (FE): a hinged arm (stiffness from "
      "its geometry and pull-off force) or a vertical spring.",
      PANTOSIM_MEMBER(SteadyArmSpec, wire), PANTOSIM_MEMBER(SteadyArmSpec, placement),
      PANTOSIM_MEMBER(SteadyArmSpec, model), PANTOSIM_MEMBER(SteadyArmSpec, registration),
      PANTOSIM_MEMBER(SteadyArmSpec, length), PANTOSIM_MEMBER(SteadyArmSpec, mass),
      PANTOSIM_MEMBER(SteadyArmSpec, inertia), PANTOSIM_MEMBER(SteadyArmSpec, pull_off),
      PANTOSIM_MEMBER(SteadyArmSpec, stiffness));
  bind_spec<StaggerSpec>(m, "StaggerSpec",
                         "Lateral position of a wire (zig-zag) at its registrations, linear "
                         "between.",
                         PANTOSIM_MEMBER(StaggerSpec, wire), PANTOSIM_MEMBER(StaggerSpec, offsets),
                         PANTOSIM_MEMBER(StaggerSpec, positions));
  bind_spec<IrregularitySpec>(
      m, "IrregularitySpec",
      "A deviation of a wire's surface height: a measured profile and/or a seeded random one "
      "with an RMS over a wavelength band.",
      PANTOSIM_MEMBER(IrregularitySpec, wire), PANTOSIM_MEMBER(IrregularitySpec, positions),
      PANTOSIM_MEMBER(IrregularitySpec, offsets), PANTOSIM_MEMBER(IrregularitySpec, rms),
      PANTOSIM_MEMBER(IrregularitySpec, min_wavelength),
      PANTOSIM_MEMBER(IrregularitySpec, max_wavelength), PANTOSIM_MEMBER(IrregularitySpec, seed));
  bind_spec<WearSpec>(m, "WearSpec",
                      "Wear of a wire (FE): the remaining fraction of its cross-section along it.",
                      PANTOSIM_MEMBER(WearSpec, wire), PANTOSIM_MEMBER(WearSpec, positions),
                      PANTOSIM_MEMBER(WearSpec, remaining));
  bind_spec<StitchSpec>(
      m, "StitchSpec", "Layout helper (FE): a stitch wire around each chosen support.",
      PANTOSIM_MEMBER(StitchSpec, wire), PANTOSIM_MEMBER(StitchSpec, placement),
      PANTOSIM_MEMBER(StitchSpec, length), PANTOSIM_MEMBER(StitchSpec, tension),
      PANTOSIM_MEMBER(StitchSpec, linear_density), PANTOSIM_MEMBER(StitchSpec, bending_stiffness));
  bind_spec<OverlapSpec>(
      m, "OverlapSpec", "Layout helper (FE): an overlap of two tension sections.",
      PANTOSIM_MEMBER(OverlapSpec, first_span), PANTOSIM_MEMBER(OverlapSpec, spans),
      PANTOSIM_MEMBER(OverlapSpec, rise), PANTOSIM_MEMBER(OverlapSpec, anchor_rise),
      PANTOSIM_MEMBER(OverlapSpec, anchor_distance));
}

}  // namespace pantosim::python
