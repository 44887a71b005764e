#pragma once
// Small inline models for the physics tests (habit: tests build tiny models inline). The thesis
// data are those of Table 4.1; the case files in cases/thesis/ are tested separately.

#include "pantosim/catenary/catenary_spec.hpp"
#include "pantosim/pantograph/pantograph_spec.hpp"

namespace pantosim::test {

/// One wire over `num_spans` spans of `span` metres, no point elements.
inline CatenarySpec single_wire(double tension, double density, double bending, double length,
                                int sine_terms) {
  CatenarySpec c;
  c.spans.lengths = {length};
  c.wires = {{"wire", tension, density, bending}};
  c.modal.sine_terms = sine_terms;
  c.modal.num_modes = 0;
  c.modal.cutoff_frequency = 0.0;  // every physical mode, whatever the library default
  c.modal.damping_ratio = 0.0;
  return c;
}

/// The thesis baseline copper catenary (Table 4.1): 3 x 76.2 m, towers on the messenger,
/// six uniformly spaced droppers per span, 20 sine terms, 20 modes.
inline CatenarySpec thesis_baseline() {
  CatenarySpec c;
  c.name = "thesis baseline";
  c.spans.count = 3;
  c.spans.length = 76.2;
  c.wires = {{"messenger", 24000.0, 1.786, 861.2}, {"contact", 28000.0, 2.378, 2584.0}};
  SupportSpec s;
  s.wire = "messenger";
  s.stiffness = 17.51e6;
  c.supports = {s};
  DropperSpec d;
  d.upper_wire = "messenger";
  d.lower_wire = "contact";
  d.stiffness = 43.775e6;
  d.placement.per_span = 6;
  c.droppers = {d};
  // The thesis's discretisation, stated (the ModalSpec defaults are for new cases).
  c.modal.sine_terms = 20;
  c.modal.num_modes = 20;
  c.modal.cutoff_frequency = 0.0;
  return c;
}

/// A one-mass pantograph: head of mass m on a spring k (and damper c) to the base.
inline PantographSpec one_mass(double m, double k, double c, double contact, double uplift) {
  PantographSpec p;
  p.name = "one mass";
  p.static_uplift = uplift;
  p.contact_stiffness = contact;
  PantographStageSpec head;
  head.name = "head";
  head.mass = m;
  head.stiffness = k;
  head.damping = c;
  p.stages = {head};
  return p;
}

/// One 55 m FE span with the 2015 benchmark's wires and nine slack-capable droppers (0.5 m
/// elements, light Rayleigh damping): a pantograph pushing hard slackens the droppers near it.
inline CatenarySpec slack_dropper_span(const char* mass_matrix = "lumped") {
  CatenarySpec c;
  c.method = "fe";
  c.contact_wire = "contact";
  c.spans.lengths = {55.0};
  WireSpec m{"messenger", 16000.0, 1.08, 131.7};
  m.height = 1.2;
  c.wires = {m, {"contact", 22000.0, 1.35, 195.0}};
  DropperSpec dr;
  dr.upper_wire = "messenger";
  dr.lower_wire = "contact";
  dr.axial_stiffness = 200e3;
  dr.slack = true;
  dr.linear_density = 0.117;
  dr.placement.span_offsets = {4.5, 10.25, 16.0, 21.75, 27.5, 33.25, 39.0, 44.75, 50.5};
  c.droppers = {dr};
  c.fe.element_length = 0.5;
  c.fe.rayleigh_mass = 0.0125;
  c.fe.rayleigh_stiffness = 1e-4;
  c.fe.mass_matrix = mass_matrix;
  return c;
}

}  // namespace pantosim::test
