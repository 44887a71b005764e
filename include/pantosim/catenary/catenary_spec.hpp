#pragma once
/// \file
/// CatenarySpec: the editable description of an overhead line, as a case file states it.
/// build_catenary() checks it and compiles it into a CatenaryModel.
///
/// All quantities are SI inside (m, kg, N, s). The case-file key of each field, with its unit
/// suffix, is given by visit_fields() below; the same names appear in error messages.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace pantosim {

/// Which catenary methods read a case-file key. visit_fields() tags the keys of one method with
/// fe_only() or modal_only(); a key of the other method written in a case is an error naming
/// the key and `catenary.method` (check_method_keys(), case.hpp), unless the catenary lists
/// both methods in `shared_methods`. Untagged keys are read by every method.
enum class KeyMethod { all, modal, fe };

/// A field's description with the one method that reads it. Converts to its text, so a
/// visitor that takes `std::string_view description` reads it unchanged.
struct MethodDoc {
  std::string_view text;  ///< the description, as for any field
  KeyMethod method;       ///< the method that reads the key
  constexpr operator std::string_view() const { return text; }
};

/// Description of a key read by the finite-element method only.
constexpr MethodDoc fe_only(std::string_view text) { return {text, KeyMethod::fe}; }
/// Description of a key read by the modal method only.
constexpr MethodDoc modal_only(std::string_view text) { return {text, KeyMethod::modal}; }
/// The method that reads a field: `all` for a plain description.
constexpr KeyMethod key_method(std::string_view /*description*/) { return KeyMethod::all; }
constexpr KeyMethod key_method(const MethodDoc& doc) { return doc.method; }
/// "modal", "fe" or "" (all).
constexpr std::string_view key_method_name(KeyMethod m) {
  return m == KeyMethod::modal ? "modal" : m == KeyMethod::fe ? "fe" : "";
}

/// Where a family of point elements (supports, droppers, point masses) sits along the line.
/// Exactly one of the four ways is used; positions are measured from x = 0.
struct Placement {
  bool span_boundaries = false;      ///< at every interior span boundary (towers)
  int per_span = 0;                  ///< n per span, uniform: offset (i + 1/2) * span / n
  std::vector<double> span_offsets;  ///< m, the same offsets from the start of every span
  std::vector<double> positions;     ///< m, absolute positions in [0, L]
};

/// One wire: pinned at x = 0 and x = L, constant tension, uniform density (thesis A.2).
/// The finite-element method ("fe") also lets a wire span only part of the line, anchored
/// (pinned) at its own ends, and places it in height (docs/fe-model.md).
struct WireSpec {
  std::string name;                ///< unique name, referred to by point elements
  double tension = 0.0;            ///< N, > 0
  double linear_density = 0.0;     ///< kg/m, > 0 (dropper mass smeared in, as the thesis)
  double bending_stiffness = 0.0;  ///< N m^2, >= 0 (EI)
  double start = std::numeric_limits<double>::quiet_NaN();  ///< m, FE: first end; NaN = x = 0
  double end = std::numeric_limits<double>::quiet_NaN();    ///< m, FE: last end; NaN = x = L
  double height = 0.0;   ///< m, FE: design height of the ends and supports
  bool contact = false;  ///< FE: pantographs touch this wire too (tension sections)
  /// FE: a design line that is not level: design heights (m) at positions (m), linear between
  /// and constant beyond (overlaps, raised anchors). Empty = level at `height`.
  std::vector<double> profile_positions{};
  std::vector<double> profile_heights{};
  /// FE: how each end is held: "anchored" (pinned), "free" (a rail end), "absorbing" (a
  /// dashpot matched to the wire's impedance sqrt(T rho): a quiet end) or "" (an end at the
  /// line's ends follows catenary.fe.line_ends, any other end is anchored).
  std::string start_condition{};
  std::string end_condition{};
  /// FE: name of a wire the end is tied to (a stitch wire's ends on the messenger); "" = none.
  std::string start_attached_to{};
  std::string end_attached_to{};
};

/// Springs from a wire to ground (towers, registration arms): thesis S_j, eq. A.42.
struct SupportSpec {
  std::string wire;                            ///< wire the springs hold
  double stiffness = 0.0;                      ///< N/m per support, > 0
  Placement placement = at_span_boundaries();  ///< default: the interior span boundaries

  static Placement at_span_boundaries() {
    Placement p;
    p.span_boundaries = true;
    return p;
  }
};

/// Springs between two wires (droppers): thesis K_j, eq. A.40. The FE method also models
/// them as bars that go slack, with their own mass and a stiffness from EA and their length.
struct DropperSpec {
  std::string upper_wire;              ///< wire at the top of the dropper
  std::string lower_wire;              ///< wire at the bottom of the dropper
  double stiffness = 0.0;              ///< N/m per dropper, > 0 (FE: or give axial_stiffness)
  Placement placement;                 ///< where the droppers hang
  bool slack = false;                  ///< FE: true = stiff in tension only, slack in compression
  double compression_stiffness = 0.0;  ///< N/m, FE: stiffness while slack, 0 <= it <= stiffness
  double axial_stiffness = 0.0;        ///< N, FE: EA; > 0 gives stiffness EA / (found length)
  double linear_density = 0.0;         ///< kg/m, FE: dropper mass, lumped half to each end
};

/// Point masses on a wire (clamps, steady arms); they make the mass matrix non-diagonal.
struct PointMassSpec {
  std::string wire;     ///< wire carrying the masses
  double mass = 0.0;    ///< kg per point, > 0
  Placement placement;  ///< where the masses sit
};

// Size caps: the largest line build_catenary(), compute_modes() and build_fe_model() take,
// so that an oversized case is refused with a message rather than running out of memory
// or time. The fuzz build defines FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION (the libFuzzer
// convention; fuzz/CMakeLists.txt) and lowers them, so that every input the fuzzer makes is
// checked within its timeout under the sanitizers: the same checks on smaller sizes
// (docs/robustness.md, "Fuzzing").
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
inline constexpr int kMaxModalUnknowns = 128;
inline constexpr int kMaxChosenModalUnknowns = 128;
inline constexpr int kMaxSpans = 200;
inline constexpr long kMaxPointElements = 1000;
inline constexpr long kMaxFeNodes = 8000;
inline constexpr int kMaxProfileHarmonics = 2000;
inline constexpr long kMaxProfileSamples = 100'000;
inline constexpr double kMaxProfileTerms = 2e6;
#else
/// Most sine-term unknowns (wires x sine terms per wire) that compute_modes() takes: the dense
/// eigenproblem costs O(n^3) time and about 5 n^2 doubles (0.7 GB at the cap; time in
/// bench/README.md, "Modal discretisation").
inline constexpr int kMaxModalUnknowns = 4096;
/// Most unknowns the automatic choice of sine terms (sine_terms = 0) doubles up to; beyond it
/// the run warns with the estimated error instead (a larger M must be asked for explicitly).
inline constexpr int kMaxChosenModalUnknowns = 2048;
/// Most spans of a line (catenary.spans.count, or the entries of lengths_m).
inline constexpr int kMaxSpans = 10000;
/// Most point elements (supports, droppers, point masses) once placed along the line.
inline constexpr long kMaxPointElements = 1'000'000;
/// Most FE nodes, counted as stations along the line x wires (about 1 kB each in memory).
inline constexpr long kMaxFeNodes = 8'000'000;
/// Random irregularity (IrregularitySpec): most harmonics L / wavelength, most table samples
/// (1/64 of the shortest wavelength apart), and most terms (samples x harmonics, one sine
/// each) summed to tabulate it.
inline constexpr int kMaxProfileHarmonics = 125'000;
inline constexpr long kMaxProfileSamples = 8'000'000;
inline constexpr double kMaxProfileTerms = 2e9;
#endif
/// Steady arms (registration arms) holding a contact wire at the supports (FE). Model "arm": a
/// hinged arm of length l, mass m (or inertia I about the hinge) pulled horizontally by the
/// wire's pull-off force H: vertical stiffness H / (l cos^3 a) and mass I / (l cos a)^2 at the
/// wire, with tan a = (V + m g / 2) / H from the static reaction V (docs/fe-model.md,
/// "Registrations"). Model "spring": a vertical spring of given stiffness and a point mass.
struct SteadyArmSpec {
  std::string wire{};                          ///< wire held; "" = the contact wire
  Placement placement = at_span_boundaries();  ///< default: the interior span boundaries
  std::string model = "arm";                   ///< "arm" or "spring"
  /// Model "arm": "held" = form-finding holds the wire at its design height here and the arm
  /// carries the reaction; "free" = the arm hangs as its own weight and the wire's put it.
  std::string registration = "held";
  double length = 1.0;     ///< m, > 0, hinge to wire clamp (model "arm")
  double mass = 0.0;       ///< kg, >= 0: the arm (model "arm"), or a point mass ("spring")
  double inertia = 0.0;    ///< kg m^2 about the hinge; 0 = a uniform bar, m l^2 / 3
  double pull_off = 0.0;   ///< N, horizontal pull of the wire on the arm; 0 = from the stagger
  double stiffness = 0.0;  ///< N/m, model "spring": the vertical stiffness (> 0)

  static Placement at_span_boundaries() {
    Placement p;
    p.span_boundaries = true;
    return p;
  }
};

/// Lateral position of a wire (stagger, zig-zag) at its registrations, linear between. The
/// vertical dynamics do not depend on it; it gives the contact point across each strip.
struct StaggerSpec {
  std::string wire{};               ///< wire; "" = the contact wire
  std::vector<double> offsets{};    ///< m, lateral offsets at successive points, repeated
  std::vector<double> positions{};  ///< m, the points; empty = every span boundary, 0 to L
};

/// A deviation of a wire's surface height from its static position: measured (positions and
/// offsets, or a CSV file read by the case reader) and/or random (a seeded sum of sines with a
/// flat spectrum over a wavelength band, scaled to the RMS asked over the line). The
/// pantograph meets the wire's static height plus this offset; several entries add up.
struct IrregularitySpec {
  std::string wire{};               ///< wire; "" = the contact wire
  std::vector<double> positions{};  ///< m, measured profile: positions, increasing
  std::vector<double> offsets{};    ///< m, measured profile: height deviation (+ up) there
  double rms = 0.0;                 ///< m, random part: RMS over the line; 0 = none
  double min_wavelength = 1.0;      ///< m, random part: shortest wavelength
  double max_wavelength = 50.0;     ///< m, random part: longest wavelength
  int seed = 1;                     ///< random part: the same seed gives the same profile
};

/// Wear of a wire (FE): the remaining fraction r of its cross-section along it (linear between
/// the points, constant beyond); the local mass per length scales with r and the bending
/// stiffness with r^2 (a section worn in proportion). The tension is unchanged.
struct WearSpec {
  std::string wire{};               ///< wire; "" = the contact wire
  std::vector<double> positions{};  ///< m, increasing
  std::vector<double> remaining{};  ///< fraction of the new cross-section, in (0, 1]
};

/// Layout helper (FE): a stitch wire around each chosen support, hung from `wire` at both its
/// ends; the droppers of `wire` inside its extent hang from it instead. The stitch wires
/// become wires of their own, named "<wire> stitch <k>" (k = 1, 2, ... along the line).
struct StitchSpec {
  std::string wire{};                          ///< the wire they hang from (the messenger)
  Placement placement = at_span_boundaries();  ///< centres: default the interior supports
  double length = 18.0;                        ///< m, > 0
  double tension = 3500.0;                     ///< N, > 0
  double linear_density = 0.0;                 ///< kg/m, > 0
  double bending_stiffness = 0.0;              ///< N m^2, >= 0

  static Placement at_span_boundaries() {
    Placement p;
    p.span_boundaries = true;
    return p;
  }
};

/// Layout helper (FE): an overlap of two tension sections over `spans` spans (1 to 3)
/// starting at span `first_span` (numbered from 1). The section running before it continues
/// over the overlap and rises to its anchor; the next section starts from its own anchor and
/// comes down. Each wire of the line is copied per section; copies are named "<wire> #2",
/// "<wire> #3", ... (the first section keeps the names) and every contact-wire copy is touched.
struct OverlapSpec {
  int first_span = 0;            ///< first span of the overlap, 1..number of spans
  int spans = 3;                 ///< spans of the overlap, 1..3
  double rise = 0.2;             ///< m, height of the out-of-running system at the overlap's end
  double anchor_rise = 0.5;      ///< m, height of the out-of-running system at its anchor
  double anchor_distance = 0.0;  ///< m, from the overlap's end to the anchor; 0 = one span
};

/// How the Fourier-Lagrange modal model is discretised and which modes are kept.
struct ModalSpec {
  // Defaults for new cases: M chosen from the line until the kept frequencies converge (the
  // convergence study of docs/validation/thesis.md shows how far the thesis's M = 20 is from
  // it); the thesis cases state M = 20, 20 modes and unconverged_on_purpose = true.
  int sine_terms = 0;              ///< M, sine terms per wire, W M <= kMaxModalUnknowns; 0 = chosen
  int num_modes = 0;               ///< modes kept, lowest first; 0 = every physical mode
  double cutoff_frequency = 20.0;  ///< Hz; > 0 keeps only physical modes below it
  double damping_ratio = 0.02;     ///< zeta of every kept mode, in [0, 1)
  double tolerance = 0.005;        ///< largest relative frequency error accepted, (0, 1)
  bool unconverged_on_purpose = false;  ///< true: an explicit M off by more gives no warning
};

/// How the finite-element model is meshed, loaded and damped (docs/fe-model.md); its time
/// integration is the run's (RunConfig::integrator, `[run.integrator]`).
struct FeSpec {
  double element_length = 0.25;        ///< m, > 0, longest beam element (0.25 m: 20 Hz content)
  std::string mass_matrix = "lumped";  ///< "lumped" (diagonal, HRZ) or "consistent" (Hermite)
  double rayleigh_mass = 0.0;          ///< 1/s, >= 0, Rayleigh C = a M + b K: the a
  double rayleigh_stiffness = 0.0;     ///< s, >= 0, Rayleigh C = a M + b K: the b
  /// Damping ratio zeta at the two damping_frequencies, in [0, 1); NaN = not given. Gives the
  /// Rayleigh a and b instead of rayleigh_mass and rayleigh_stiffness (rayleigh_from_ratio()).
  double damping_ratio = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> damping_frequencies;  ///< Hz, f1 < f2, where zeta(f) = damping_ratio
  double gravity = 9.81;                    ///< m/s^2, >= 0
  double presag = 0.0;                      ///< m, contact-wire pre-sag at mid-span (parabolic)
  /// How the wires' ends at x = 0 and x = L are held unless a wire says otherwise: "anchored"
  /// (pinned) or "absorbing" (dashpots matched to each wire: the line continues without
  /// reflection).
  std::string line_ends = "anchored";
  /// Moving window (docs/fe-model.md, "Moving window"): when moving_window_ahead (or _behind)
  /// is > 0, a run integrates only the line from moving_window_behind behind its rearmost
  /// contact point to moving_window_ahead ahead of its foremost; the rest stays at static
  /// equilibrium. Each cut has an absorbing layer moving_window_absorbing long inside the
  /// margin (dampers to ground rising to the wire's impedance), and the window moves on by half
  /// a layer whenever a margin would fall short. 0 and 0: the whole line (the default).
  double moving_window_ahead = 0.0;        ///< m, >= 0: clear line kept ahead of the pantographs
  double moving_window_behind = 0.0;       ///< m, >= 0: clear line kept behind them
  double moving_window_absorbing = 100.0;  ///< m, >= 1: absorbing layer at each cut end

  /// True when a run on this line uses a moving window (either margin > 0).
  bool uses_moving_window() const {
    return moving_window_ahead > 0.0 || moving_window_behind > 0.0;
  }
};

/// The spans from x = 0: either count x length, or a list of lengths (not both).
struct SpanSpec {
  int count = 0;                ///< number of equal spans, with `length`
  double length = 0.0;          ///< m, length of each of the `count` spans
  std::vector<double> lengths;  ///< m, the spans one by one
};

/// The whole line: wires over a common length, point elements, and the modal discretisation.
struct CatenarySpec {
  std::string name;              ///< free text, shown in reports
  std::string method = "modal";  ///< "modal" (thesis) or "fe" (finite elements)
  /// Methods whose keys this catenary carries on purpose (written for both); keys of a listed
  /// method other than `method` are then ignored. Empty = only `method`'s keys may be written.
  std::vector<std::string> shared_methods;
  SpanSpec spans;                           ///< spans from x = 0; their sum is the length L
  std::vector<WireSpec> wires;              ///< from the top wire down, at least one
  std::string contact_wire;                 ///< wire the pantographs touch; empty = the last wire
  std::vector<SupportSpec> supports;        ///< support families
  std::vector<DropperSpec> droppers;        ///< dropper families
  std::vector<PointMassSpec> point_masses;  ///< point-mass families
  std::vector<SteadyArmSpec> steady_arms;   ///< FE: registrations of the contact wires
  std::vector<StaggerSpec> stagger;         ///< lateral positions of wires
  std::vector<IrregularitySpec> irregularities;  ///< surface deviations of wires
  std::vector<WearSpec> wear;                    ///< FE: worn sections of wires
  std::vector<StitchSpec> stitch_wires;          ///< FE layout helper: stitch wires
  std::vector<OverlapSpec> overlaps;             ///< FE layout helper: overlaps
  ModalSpec modal;                               ///< discretisation and kept modes
  FeSpec fe;                                     ///< finite-element discretisation (method "fe")
};

/// Visit every case-file field of a spec with its key. V provides
///   field(key, member, description [, scale])   for numbers, integers, text, flags, lists
///   table(key, member)                           for a nested struct (read with visit_fields)
///   tables(key, member)                          for an array of structs
/// `scale` converts the file's unit to SI: SI value = file value * scale.
template <class V>
void visit_fields(V& v, Placement& p) {
  v.field("at_span_boundaries", p.span_boundaries, "true: one at each interior span boundary");
  v.field("per_span", p.per_span, "number per span, uniformly spaced: offset (i+1/2) span/n");
  v.field("span_offsets_m", p.span_offsets, "offsets from the start of every span, m");
  v.field("positions_m", p.positions, "absolute positions from x = 0, m");
}

template <class V>
void visit_fields(V& v, SpanSpec& s) {
  v.field("count", s.count, "number of equal spans (with length_m)");
  v.field("length_m", s.length, "length of each equal span, m");
  v.field("lengths_m", s.lengths, "span lengths one by one from x = 0, m");
}

template <class V>
void visit_fields(V& v, WireSpec& w) {
  v.field("name", w.name, "unique wire name");
  v.field("tension_n", w.tension, "tension, N");
  v.field("linear_density_kg_m", w.linear_density, "mass per length, kg/m");
  v.field("bending_stiffness_n_m2", w.bending_stiffness, "bending stiffness EI, N m^2");
  v.field("start_m", w.start, fe_only("position of the wire's first (anchored) end, m; nan = 0"));
  v.field("end_m", w.end, fe_only("position of the wire's last (anchored) end, m; nan = line end"));
  v.field("height_m", w.height, fe_only("design height of the wire's ends and supports, m"));
  v.field("contact", w.contact, fe_only("pantographs also touch this wire (tension sections)"));
  v.field("profile_positions_m", w.profile_positions,
          fe_only("positions of the design-height profile, m"));
  v.field("profile_heights_m", w.profile_heights, fe_only("design heights at those positions, m"));
  v.field("start_condition", w.start_condition,
          fe_only("first end: \"anchored\", \"free\" or \"absorbing\" (\"\" = default)"));
  v.field("end_condition", w.end_condition,
          fe_only("last end: \"anchored\", \"free\" or \"absorbing\" (\"\" = default)"));
  v.field("start_attached_to", w.start_attached_to, fe_only("wire the first end is tied to"));
  v.field("end_attached_to", w.end_attached_to, fe_only("wire the last end is tied to"));
}

template <class V>
void visit_fields(V& v, SupportSpec& s) {
  v.field("wire", s.wire, "name of the wire held");
  v.field("stiffness_n_m", s.stiffness, "stiffness of each support, N/m");
  visit_fields(v, s.placement);
}

template <class V>
void visit_fields(V& v, DropperSpec& d) {
  v.field("upper_wire", d.upper_wire, "name of the wire at the dropper's top");
  v.field("lower_wire", d.lower_wire, "name of the wire at the dropper's bottom");
  v.field("stiffness_n_m", d.stiffness, "stiffness of each dropper, N/m");
  visit_fields(v, d.placement);
  v.field("slack", d.slack, fe_only("true = tension only, slack in compression"));
  v.field("compression_stiffness_n_m", d.compression_stiffness,
          fe_only("stiffness while slack, N/m"));
  v.field("axial_stiffness_n", d.axial_stiffness, fe_only("EA, N; stiffness = EA / found length"));
  v.field("linear_density_kg_m", d.linear_density, fe_only("dropper mass per length, kg/m"));
}

template <class V>
void visit_fields(V& v, PointMassSpec& m) {
  v.field("wire", m.wire, "name of the wire carrying the masses");
  v.field("mass_kg", m.mass, "mass of each point, kg");
  visit_fields(v, m.placement);
}

template <class V>
void visit_fields(V& v, SteadyArmSpec& a) {
  v.field("wire", a.wire, fe_only("wire held (default: the contact wire)"));
  visit_fields(v, a.placement);
  v.field("model", a.model, fe_only("\"arm\" (hinged arm) or \"spring\" (vertical spring)"));
  v.field("registration", a.registration,
          fe_only("arm: \"held\" (wire held at design height) or \"free\""));
  v.field("length_m", a.length, fe_only("arm length, hinge to clamp, m"));
  v.field("mass_kg", a.mass, fe_only("arm mass (spring: point mass), kg"));
  v.field("inertia_kg_m2", a.inertia, fe_only("arm inertia about the hinge, kg m^2 (0 = m l^2/3)"));
  v.field("pull_off_n", a.pull_off, fe_only("horizontal pull-off force, N (0 = from the stagger)"));
  v.field("stiffness_n_m", a.stiffness, fe_only("spring: vertical stiffness, N/m"));
}

template <class V>
void visit_fields(V& v, StaggerSpec& s) {
  v.field("wire", s.wire, "wire (default: the contact wire)");
  v.field("offsets_m", s.offsets, "lateral offsets at successive points, repeated, m");
  v.field("positions_m", s.positions, "the points, m (default: every span boundary)");
}

template <class V>
void visit_fields(V& v, IrregularitySpec& r) {
  v.field("wire", r.wire, "wire (default: the contact wire)");
  v.field("positions_m", r.positions, "measured profile: positions, m");
  v.field("offsets_m", r.offsets, "measured profile: height deviations, m");
  v.field("rms_m", r.rms, "random profile: RMS over the line, m");
  v.field("min_wavelength_m", r.min_wavelength, "random profile: shortest wavelength, m");
  v.field("max_wavelength_m", r.max_wavelength, "random profile: longest wavelength, m");
  v.field("seed", r.seed, "random profile: seed");
}

template <class V>
void visit_fields(V& v, WearSpec& w) {
  v.field("wire", w.wire, fe_only("wire (default: the contact wire)"));
  v.field("positions_m", w.positions, fe_only("positions, m"));
  v.field("remaining", w.remaining, fe_only("remaining fraction of the cross-section"));
}

template <class V>
void visit_fields(V& v, StitchSpec& s) {
  v.field("wire", s.wire, fe_only("wire the stitch wires hang from (the messenger)"));
  visit_fields(v, s.placement);
  v.field("length_m", s.length, fe_only("stitch wire length, m"));
  v.field("tension_n", s.tension, fe_only("stitch wire tension, N"));
  v.field("linear_density_kg_m", s.linear_density, fe_only("stitch wire mass per length, kg/m"));
  v.field("bending_stiffness_n_m2", s.bending_stiffness, fe_only("stitch wire EI, N m^2"));
}

template <class V>
void visit_fields(V& v, OverlapSpec& o) {
  v.field("first_span", o.first_span, fe_only("first span of the overlap (from 1)"));
  v.field("spans", o.spans, fe_only("spans of the overlap, 1..3"));
  v.field("rise_m", o.rise, fe_only("out-of-running height at the overlap's end, m"));
  v.field("anchor_rise_m", o.anchor_rise, fe_only("out-of-running height at the anchor, m"));
  v.field("anchor_distance_m", o.anchor_distance,
          fe_only("overlap end to anchor, m (0 = one span)"));
}

template <class V>
void visit_fields(V& v, ModalSpec& m) {
  v.field("sine_terms", m.sine_terms,
          modal_only("sine terms per wire (thesis: 20); 0 = chosen until converged"));
  v.field("num_modes", m.num_modes, modal_only("modes kept, lowest first; 0 = all physical modes"));
  v.field("cutoff_hz", m.cutoff_frequency,
          modal_only("keep physical modes below this frequency, Hz; 0 = no cut-off"));
  v.field("damping_ratio", m.damping_ratio, modal_only("modal damping ratio of every kept mode"));
  v.field("tolerance", m.tolerance,
          modal_only("largest relative error of the kept frequencies accepted"));
  v.field("unconverged_on_purpose", m.unconverged_on_purpose,
          modal_only("true: an explicit sine_terms left unconverged gives no warning"));
}

template <class V>
void visit_fields(V& v, FeSpec& f) {
  v.field("element_length_m", f.element_length, fe_only("longest beam element, m"));
  v.field("mass_matrix", f.mass_matrix, fe_only("\"lumped\" or \"consistent\""));
  v.field("rayleigh_alpha_1_s", f.rayleigh_mass, fe_only("Rayleigh damping C = a M + b K: a, 1/s"));
  v.field("rayleigh_beta_s", f.rayleigh_stiffness, fe_only("Rayleigh damping C = a M + b K: b, s"));
  v.field("damping_ratio", f.damping_ratio,
          fe_only("damping ratio at both damping_frequencies_hz (gives a and b)"));
  v.field("damping_frequencies_hz", f.damping_frequencies,
          fe_only("the two frequencies where zeta = damping_ratio, Hz"));
  v.field("gravity_m_s2", f.gravity, fe_only("gravity, m/s^2"));
  v.field("presag_m", f.presag, fe_only("contact-wire pre-sag at mid-span, m"));
  v.field("line_ends", f.line_ends,
          fe_only("wire ends at x = 0 and L: \"anchored\" or \"absorbing\""));
  v.field("moving_window_ahead_m", f.moving_window_ahead,
          fe_only("moving window: line kept ahead of the pantographs, m; 0 = whole line"));
  v.field("moving_window_behind_m", f.moving_window_behind,
          fe_only("moving window: line kept behind the pantographs, m"));
  v.field("moving_window_absorbing_m", f.moving_window_absorbing,
          fe_only("moving window: absorbing layer at each cut end, m"));
}

template <class V>
void visit_fields(V& v, CatenarySpec& c) {
  v.field("name", c.name, "free text shown in reports");
  v.field("method", c.method, "discretisation: \"modal\" or \"fe\"");
  v.field("shared_methods", c.shared_methods,
          "methods whose keys the catenary carries on purpose, e.g. [\"modal\", \"fe\"]");
  v.field("contact_wire", c.contact_wire, "wire the pantographs touch (default: the last wire)");
  v.table("spans", c.spans);
  v.tables("wires", c.wires);
  v.tables("supports", c.supports);
  v.tables("droppers", c.droppers);
  v.tables("point_masses", c.point_masses);
  v.tables("steady_arms", c.steady_arms);
  v.tables("stagger", c.stagger);
  v.tables("irregularities", c.irregularities);
  v.tables("wear", c.wear);
  v.tables("stitch_wires", c.stitch_wires);
  v.tables("overlaps", c.overlaps);
  v.table("modal", c.modal);
  v.table("fe", c.fe);
}

}  // namespace pantosim
