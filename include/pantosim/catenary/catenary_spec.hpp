#pragma once
/// \file
/// CatenarySpec: the editable description of an overhead line, as a case file states it.
/// build_catenary() checks it and compiles it into a CatenaryModel.
///
/// All quantities are SI inside (m, kg, N, s). The case-file key of each field, with its unit
/// suffix, is given by visit_fields() below; the same names appear in error messages.

#include <string>
#include <vector>

namespace pantosim {

/// Where a family of point elements (supports, droppers, point masses) sits along the line.
/// Exactly one of the four ways is used; positions are measured from x = 0.
struct Placement {
  bool span_boundaries = false;       ///< at every interior span boundary (towers)
  int per_span = 0;                   ///< n per span, uniform: offset (i + 1/2) * span / n
  std::vector<double> span_offsets;   ///< m, the same offsets from the start of every span
  std::vector<double> positions;      ///< m, absolute positions in [0, L]
};

/// One wire: pinned at x = 0 and x = L, constant tension, uniform density (thesis A.2).
struct WireSpec {
  std::string name;                   ///< unique name, referred to by point elements
  double tension = 0.0;               ///< N, > 0
  double linear_density = 0.0;        ///< kg/m, > 0 (dropper mass smeared in, as the thesis)
  double bending_stiffness = 0.0;     ///< N m^2, >= 0 (EI)
};

/// Springs from a wire to ground (towers, registration arms): thesis S_j, eq. A.42.
struct SupportSpec {
  std::string wire;                   ///< wire the springs hold
  double stiffness = 0.0;             ///< N/m per support, > 0
  Placement placement = at_span_boundaries();  ///< default: the interior span boundaries

  static Placement at_span_boundaries() {
    Placement p;
    p.span_boundaries = true;
    return p;
  }
};

/// Springs between two wires (droppers): thesis K_j, eq. A.40.
struct DropperSpec {
  std::string upper_wire;             ///< wire at the top of the dropper
  std::string lower_wire;             ///< wire at the bottom of the dropper
  double stiffness = 0.0;             ///< N/m per dropper, > 0
  Placement placement;                ///< where the droppers hang
};

/// Point masses on a wire (clamps, steady arms); they make the mass matrix non-diagonal.
struct PointMassSpec {
  std::string wire;                   ///< wire carrying the masses
  double mass = 0.0;                  ///< kg per point, > 0
  Placement placement;                ///< where the masses sit
};

/// How the Fourier-Lagrange modal model is discretised and which modes are kept.
struct ModalSpec {
  int sine_terms = 20;                ///< M, sine terms per wire, 1..400 (thesis: 20)
  int num_modes = 20;                 ///< modes kept, lowest first; 0 = every physical mode
  double cutoff_frequency = 0.0;      ///< Hz; > 0 keeps only physical modes below it
  double damping_ratio = 0.02;        ///< zeta of every kept mode, in [0, 1)
};

/// The spans from x = 0: either count x length, or a list of lengths (not both).
struct SpanSpec {
  int count = 0;                      ///< number of equal spans, with `length`
  double length = 0.0;                ///< m, length of each of the `count` spans
  std::vector<double> lengths;        ///< m, the spans one by one
};

/// The whole line: wires over a common length, point elements, and the modal discretisation.
struct CatenarySpec {
  std::string name;                   ///< free text, shown in reports
  std::string method = "modal";       ///< discretisation; "modal" is the thesis method
  SpanSpec spans;                     ///< spans from x = 0; their sum is the length L
  std::vector<WireSpec> wires;        ///< from the top wire down, at least one
  std::string contact_wire;           ///< wire the pantographs touch; empty = the last wire
  std::vector<SupportSpec> supports;  ///< support families
  std::vector<DropperSpec> droppers;  ///< dropper families
  std::vector<PointMassSpec> point_masses;  ///< point-mass families
  ModalSpec modal;                    ///< discretisation and kept modes
};

/// Visit every case-file field of a spec with its key. V provides
///   field(key, member, description [, scale])   for numbers, integers, text, flags, lists
///   table(key, member)                           for a nested struct (read with visit_fields)
///   tables(key, member)                          for an array of structs
/// `scale` converts the file's unit to SI: SI value = file value * scale.
template <class V> void visit_fields(V& v, Placement& p) {
  v.field("at_span_boundaries", p.span_boundaries, "true: one at each interior span boundary");
  v.field("per_span", p.per_span, "number per span, uniformly spaced: offset (i+1/2) span/n");
  v.field("span_offsets_m", p.span_offsets, "offsets from the start of every span, m");
  v.field("positions_m", p.positions, "absolute positions from x = 0, m");
}

template <class V> void visit_fields(V& v, SpanSpec& s) {
  v.field("count", s.count, "number of equal spans (with length_m)");
  v.field("length_m", s.length, "length of each equal span, m");
  v.field("lengths_m", s.lengths, "span lengths one by one from x = 0, m");
}

template <class V> void visit_fields(V& v, WireSpec& w) {
  v.field("name", w.name, "unique wire name");
  v.field("tension_n", w.tension, "tension, N");
  v.field("linear_density_kg_m", w.linear_density, "mass per length, kg/m");
  v.field("bending_stiffness_n_m2", w.bending_stiffness, "bending stiffness EI, N m^2");
}

template <class V> void visit_fields(V& v, SupportSpec& s) {
  v.field("wire", s.wire, "name of the wire held");
  v.field("stiffness_n_m", s.stiffness, "stiffness of each support, N/m");
  visit_fields(v, s.placement);
}

template <class V> void visit_fields(V& v, DropperSpec& d) {
  v.field("upper_wire", d.upper_wire, "name of the wire at the dropper's top");
  v.field("lower_wire", d.lower_wire, "name of the wire at the dropper's bottom");
  v.field("stiffness_n_m", d.stiffness, "stiffness of each dropper, N/m");
  visit_fields(v, d.placement);
}

template <class V> void visit_fields(V& v, PointMassSpec& m) {
  v.field("wire", m.wire, "name of the wire carrying the masses");
  v.field("mass_kg", m.mass, "mass of each point, kg");
  visit_fields(v, m.placement);
}

template <class V> void visit_fields(V& v, ModalSpec& m) {
  v.field("sine_terms", m.sine_terms, "sine terms per wire (thesis: 20)");
  v.field("num_modes", m.num_modes, "modes kept, lowest first; 0 = all physical modes");
  v.field("cutoff_hz", m.cutoff_frequency, "keep physical modes below this frequency, Hz; 0 = no cut-off");
  v.field("damping_ratio", m.damping_ratio, "modal damping ratio of every kept mode");
}

template <class V> void visit_fields(V& v, CatenarySpec& c) {
  v.field("name", c.name, "free text shown in reports");
  v.field("method", c.method, "discretisation: \"modal\"");
  v.field("contact_wire", c.contact_wire, "wire the pantographs touch (default: the last wire)");
  v.table("spans", c.spans);
  v.tables("wires", c.wires);
  v.tables("supports", c.supports);
  v.tables("droppers", c.droppers);
  v.tables("point_masses", c.point_masses);
  v.table("modal", c.modal);
}

}  // namespace pantosim
