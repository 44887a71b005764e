/// \file
/// The pantograph spec structs (case-file tables), for bind_specs() (bind_specs.cpp).

#include "spec_binding.hpp"

namespace pantosim::python {

void bind_pantograph_specs(py::module_& m) {
  // Pantographs.
  bind_spec<PantographStageSpec>(
      m, "PantographStageSpec",
      "One mass of the pantograph chain and the link to the stage below (the base for the "
      "first stage); relative travel is y_this - y_below.",
      PANTOSIM_MEMBER(PantographStageSpec, name), PANTOSIM_MEMBER(PantographStageSpec, mass),
      PANTOSIM_MEMBER(PantographStageSpec, stiffness),
      PANTOSIM_MEMBER(PantographStageSpec, damping),
      PANTOSIM_MEMBER(PantographStageSpec, one_way_damping),
      PANTOSIM_MEMBER(PantographStageSpec, stop_min),
      PANTOSIM_MEMBER(PantographStageSpec, stop_max),
      PANTOSIM_MEMBER(PantographStageSpec, friction),
      PANTOSIM_MEMBER(PantographStageSpec, friction_velocity),
      PANTOSIM_MEMBER(PantographStageSpec, spring_travels),
      PANTOSIM_MEMBER(PantographStageSpec, spring_forces));
  bind_spec_list<PantographStageSpec>(m, "PantographStageSpecList", "PantographStageSpec");
  bind_spec<AerodynamicSpec>(
      m, "AerodynamicSpec",
      "The aerodynamic uplift added to the static uplift: none, quadratic "
      "F0 + c1 v + c2 v^2, or a table of (speed, force).",
      PANTOSIM_MEMBER(AerodynamicSpec, law), PANTOSIM_MEMBER(AerodynamicSpec, c1),
      PANTOSIM_MEMBER(AerodynamicSpec, c2), PANTOSIM_MEMBER(AerodynamicSpec, speeds),
      PANTOSIM_MEMBER(AerodynamicSpec, forces));
  bind_spec<StripSpec>(m, "StripSpec", "One collector strip on the head.",
                       PANTOSIM_MEMBER(StripSpec, name), PANTOSIM_MEMBER(StripSpec, offset),
                       PANTOSIM_MEMBER(StripSpec, contact_stiffness),
                       PANTOSIM_MEMBER(StripSpec, mass_share));
  bind_spec_list<StripSpec>(m, "StripSpecList", "StripSpec");
  bind_spec<HeadSpec>(m, "HeadSpec", "The head's motion: level, or pitching (rigid).",
                      PANTOSIM_MEMBER(HeadSpec, pitch), PANTOSIM_MEMBER(HeadSpec, pitch_inertia),
                      PANTOSIM_MEMBER(HeadSpec, pitch_stiffness),
                      PANTOSIM_MEMBER(HeadSpec, pitch_damping),
                      PANTOSIM_MEMBER(HeadSpec, working_width));
  bind_spec<ControlSpec>(
      m, "ControlSpec", "An actuator and its controller (an active pantograph).",
      PANTOSIM_MEMBER(ControlSpec, controller), PANTOSIM_MEMBER(ControlSpec, actuator),
      PANTOSIM_MEMBER(ControlSpec, rate), PANTOSIM_MEMBER(ControlSpec, delay),
      PANTOSIM_MEMBER(ControlSpec, time_constant), PANTOSIM_MEMBER(ControlSpec, max_force),
      PANTOSIM_MEMBER(ControlSpec, sensor_cutoff), PANTOSIM_MEMBER(ControlSpec, target_force),
      PANTOSIM_MEMBER(ControlSpec, kp), PANTOSIM_MEMBER(ControlSpec, ki),
      PANTOSIM_MEMBER(ControlSpec, kd), PANTOSIM_MEMBER(ControlSpec, skyhook_damping));
  bind_spec<PantographSpec>(
      m, "PantographSpec",
      "A lumped-mass pantograph: stages from the base to the head, its "
      "strips, uplift (static and aerodynamic), head, controller and its "
      "place behind the leading position.",
      PANTOSIM_MEMBER(PantographSpec, name), PANTOSIM_MEMBER(PantographSpec, static_uplift),
      PANTOSIM_MEMBER(PantographSpec, contact_stiffness),
      PANTOSIM_MEMBER(PantographSpec, stop_stiffness), PANTOSIM_MEMBER(PantographSpec, offset),
      PANTOSIM_MEMBER(PantographSpec, direction), PANTOSIM_MEMBER(PantographSpec, aerodynamic),
      PANTOSIM_MEMBER(PantographSpec, aerodynamic_trailing),
      PANTOSIM_MEMBER(PantographSpec, aerodynamic_shares), PANTOSIM_MEMBER(PantographSpec, stages),
      PANTOSIM_MEMBER(PantographSpec, strips), PANTOSIM_MEMBER(PantographSpec, head),
      PANTOSIM_MEMBER(PantographSpec, control));
  bind_spec_list<PantographSpec>(m, "PantographSpecList", "PantographSpec");
  m.def("thesis_prototype_1", &thesis_prototype_1,
        "Thesis Table 4.2: Prototype #1 (an August Stemmann pantograph).");
  m.def("thesis_prototype_2", &thesis_prototype_2,
        "Thesis Table 4.3: Prototype #2 (a Faiveley pantograph).");
}

}  // namespace pantosim::python
