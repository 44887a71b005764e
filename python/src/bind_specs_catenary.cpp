/// \file
/// The catenary spec structs (case-file tables: modal, fe, spans and the catenary itself), for
/// bind_specs() (bind_specs.cpp).

#include "spec_binding.hpp"

namespace pantosim::python {

void bind_catenary_specs(py::module_& m) {
  bind_spec<ModalSpec>(
      m, "ModalSpec",
      "How the Fourier-Lagrange modal model is discretised and which modes are "
      "kept.",
      PANTOSIM_MEMBER(ModalSpec, sine_terms), PANTOSIM_MEMBER(ModalSpec, num_modes),
      PANTOSIM_MEMBER(ModalSpec, cutoff_frequency), PANTOSIM_MEMBER(ModalSpec, damping_ratio),
      PANTOSIM_MEMBER(ModalSpec, tolerance), PANTOSIM_MEMBER(ModalSpec, unconverged_on_purpose));
  bind_spec<FeSpec>(
      m, "FeSpec",
      "How the finite-element model is meshed, loaded and damped (method \"fe\", "
      "docs/fe-model.md); its time integration is RunConfig.integrator.",
      PANTOSIM_MEMBER(FeSpec, element_length), PANTOSIM_MEMBER(FeSpec, mass_matrix),
      PANTOSIM_MEMBER(FeSpec, rayleigh_mass), PANTOSIM_MEMBER(FeSpec, rayleigh_stiffness),
      PANTOSIM_MEMBER(FeSpec, damping_ratio), PANTOSIM_MEMBER(FeSpec, damping_frequencies),
      PANTOSIM_MEMBER(FeSpec, gravity), PANTOSIM_MEMBER(FeSpec, presag),
      PANTOSIM_MEMBER(FeSpec, line_ends), PANTOSIM_MEMBER(FeSpec, moving_window_ahead),
      PANTOSIM_MEMBER(FeSpec, moving_window_behind),
      PANTOSIM_MEMBER(FeSpec, moving_window_absorbing));
  bind_spec<SpanSpec>(m, "SpanSpec",
                      "The spans from x = 0: either count x length, or a list of lengths.",
                      PANTOSIM_MEMBER(SpanSpec, count), PANTOSIM_MEMBER(SpanSpec, length),
                      PANTOSIM_MEMBER(SpanSpec, lengths));
  bind_spec<CatenarySpec>(
      m, "CatenarySpec",
      "The editable description of an overhead line ([catenary] of a case "
      "file); build_catenary() checks and compiles it.",
      PANTOSIM_MEMBER(CatenarySpec, name), PANTOSIM_MEMBER(CatenarySpec, method),
      PANTOSIM_MEMBER(CatenarySpec, shared_methods), PANTOSIM_MEMBER(CatenarySpec, spans),
      PANTOSIM_MEMBER(CatenarySpec, wires), PANTOSIM_MEMBER(CatenarySpec, contact_wire),
      PANTOSIM_MEMBER(CatenarySpec, supports), PANTOSIM_MEMBER(CatenarySpec, droppers),
      PANTOSIM_MEMBER(CatenarySpec, point_masses), PANTOSIM_MEMBER(CatenarySpec, steady_arms),
      PANTOSIM_MEMBER(CatenarySpec, stagger), PANTOSIM_MEMBER(CatenarySpec, irregularities),
      PANTOSIM_MEMBER(CatenarySpec, wear), PANTOSIM_MEMBER(CatenarySpec, stitch_wires),
      PANTOSIM_MEMBER(CatenarySpec, overlaps), PANTOSIM_MEMBER(CatenarySpec, modal),
      PANTOSIM_MEMBER(CatenarySpec, fe));
}

}  // namespace pantosim::python
